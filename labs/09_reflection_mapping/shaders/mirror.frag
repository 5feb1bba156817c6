#version 330 core
// Lab 09: the mirror's pixels. The reflection vector (per pixel, or the
// interpolated per-vertex one), box-projected for the box source, looks up
// the cube map; u_output picks what is written (the final colour, or what
// the debug views and the graded tests read).
#include "reflect.glsl"
#include "env_map.glsl"
#include "env_display.glsl"
#include "colormap.glsl"
in vec3 v_world_pos;
in vec3 v_normal;
in vec3 v_vertex_reflection;
out vec4 frag_color;
uniform vec3 u_eye;
uniform samplerCube u_cube; // the source's cube map (radiance)
uniform float u_lod;        // mip level looked up; < 0: the hardware's choice
uniform bool u_per_vertex;  // the interpolated per-vertex r instead of r per pixel
uniform bool u_builtin;
uniform int u_box;          // 0 plain look-up, 1 box_project(), 2 box_project_oriented()
uniform vec3 u_box_min, u_box_max, u_probe;
uniform mat3 u_box_axes;
uniform int u_output; // 0 display, 1 radiance, 2 r, 3 r as colour, 4 face id, 5 vertex vs pixel, 6 position,
                      // 7 normal, 8 view vector
uniform float u_gain; // vertex vs pixel: heat = angle / (5 degrees) x gain

void main() {
    vec3 n = normalize(v_normal), v = view_vector(u_eye, v_world_pos);
    vec3 r_pixel = u_builtin ? mirror_direction_builtin(v, n) : mirror_direction(v, n);
    vec3 r = u_per_vertex ? v_vertex_reflection : r_pixel;
    vec3 lookup = r;
    if (u_box == 1) lookup = box_project(v_world_pos, r, u_box_min, u_box_max, u_probe);
    if (u_box == 2) {
        vec3 centre = 0.5 * (u_box_min + u_box_max), half_size = 0.5 * (u_box_max - u_box_min);
        lookup = box_project_oriented(v_world_pos, r, u_box_axes, u_box_axes * centre, half_size, u_probe);
    }
    vec3 radiance = u_lod < 0.0 ? texture(u_cube, lookup).rgb : textureLod(u_cube, lookup, u_lod).rgb;
    vec3 c;
    if (u_output == 1) c = radiance;
    else if (u_output == 2) c = r;
    else if (u_output == 3) c = r * 0.5 + 0.5;
    else if (u_output == 4) {
        vec2 st;
        c = cmap_face(env_cube_face(lookup, st));
    } else if (u_output == 5) {
        float angle = degrees(acos(clamp(dot(normalize(v_vertex_reflection), normalize(r_pixel)), -1.0, 1.0)));
        c = cmap_heat(angle / 5.0 * u_gain);
    } else if (u_output == 6) c = v_world_pos;
    else if (u_output == 7) c = n;
    else if (u_output == 8) c = v;
    else c = env_display(radiance);
    frag_color = vec4(c, 1.0);
}
