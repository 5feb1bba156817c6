#version 330 core
// Lab 09 graded probe: one function of your reflect.glsl per pixel, on the
// two inputs of that pixel (texels 2i and 2i + 1 of u_in).
#include "reflect.glsl"
out vec4 frag_color;
uniform sampler2D u_in;
uniform int u_mode; // cases.h
uniform mat3 u_matrix;
uniform vec3 u_box_min, u_box_max, u_probe, u_centre, u_half;
void main() {
    int i = int(gl_FragCoord.x);
    vec3 a = texelFetch(u_in, ivec2(2 * i, 0), 0).xyz, b = texelFetch(u_in, ivec2(2 * i + 1, 0), 0).xyz;
    vec3 r = vec3(0.0);
    if (u_mode == 0) r = mirror_direction(a, b);
    else if (u_mode == 1) r = mirror_direction_builtin(a, b);
    else if (u_mode == 2) r = world_normal(u_matrix, a);
    else if (u_mode == 3) r = view_vector(a, b);
    else if (u_mode == 4) r = box_project(a, b, u_box_min, u_box_max, u_probe);
    else if (u_mode == 5) r = box_project_oriented(a, b, u_matrix, u_centre, u_half, u_probe);
    frag_color = vec4(r, 1.0);
}
