#version 330 core
// Lab 03: shading from a point light with a cube shadow map, and the views
// that show what the lookup does.
#include "cube_shadow.glsl"
#include "colormap.glsl"

in vec3 v_world_pos;
in vec3 v_normal;
out vec4 frag_color;

uniform vec3 u_color;
uniform vec3 u_eye;
// The view, a constant: one program per view, since a software renderer
// runs every side of a branch (each view pays only for what it shows).
#ifndef LAB03_MODE
#define LAB03_MODE 0 // 0 final, 1 shadow mask, 2 face of the lookup, 3 stored distance, 4 lit without shadows
#endif
uniform float u_shown_range; // distance view: world units shown as 0..1 of the heat map

// The face GL's cube-map sampling picks for direction d (major axis).
int cube_face(vec3 d) {
    vec3 a = abs(d);
    if (a.x >= a.y && a.x >= a.z) return d.x > 0.0 ? 0 : 1;
    if (a.y >= a.z) return d.y > 0.0 ? 2 : 3;
    return d.z > 0.0 ? 4 : 5;
}

const vec3 face_colors[6] = vec3[6](vec3(0.90, 0.25, 0.20), vec3(0.45, 0.12, 0.10), vec3(0.30, 0.80, 0.30),
                                    vec3(0.12, 0.38, 0.14), vec3(0.25, 0.45, 0.95), vec3(0.12, 0.20, 0.45));

void main() {
    vec3 n = normalize(v_normal);
    vec3 to_light = u_light_pos - v_world_pos;
#if LAB03_MODE == 1
    frag_color = vec4(vec3(cube_shadow_lit(v_world_pos)), 1.0);
#elif LAB03_MODE == 2
    float shade = 0.55 + 0.45 * max(dot(n, normalize(to_light)), 0.0);
    frag_color = vec4(face_colors[cube_face(-to_light)] * shade, 1.0);
#elif LAB03_MODE == 3
    frag_color = vec4(cmap_heat(texture(u_cube_map, -to_light).r * u_far / u_shown_range), 1.0);
#else
    float lit = LAB03_MODE == 4 ? 1.0 : cube_shadow_lit(v_world_pos);
    // A warm bulb: diffuse with inverse-square falloff, some ambient.
    float dist = length(to_light);
    vec3 l = to_light / dist;
    vec3 h = normalize(l + normalize(u_eye - v_world_pos));
    float falloff = 6.0 / (1.0 + dist * dist);
    vec3 bulb = vec3(1.0, 0.85, 0.65) * falloff;
    vec3 c = u_color * 0.12 + (u_color * max(dot(n, l), 0.0) + 0.25 * pow(max(dot(n, h), 0.0), 40.0)) * bulb * lit;
    c = c / (1.0 + c);
    frag_color = vec4(pow(c, vec3(1.0 / 2.2)), 1.0);
#endif
}
