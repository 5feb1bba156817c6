#version 330 core
// Lab 01: shading of the eye pass, and the debug views that look at the
// shadow test. The shadow test itself is in shadow.glsl (student code).
#include "shadow.glsl"
#include "colormap.glsl"
#include "lighting.glsl"

in vec3 v_world_pos;
in vec3 v_normal;
out vec4 frag_color;

uniform vec3 u_color;
uniform int u_mode;           // 0 final, 1 unshadowed (light's camera), 2 shadow mask, 3 depth difference
uniform float u_diff_range;   // depth difference shown as -range..range

void main() {
    vec3 n = normalize(v_normal);
    if (u_mode == 2) {
        frag_color = vec4(vec3(shadow_lit(v_world_pos)), 1.0);
        return;
    }
    if (u_mode == 3) {
        vec3 s = shadow_coord(v_world_pos);
        float diff = s.z - texture(u_shadow_map, s.xy).r;
        frag_color = vec4(cmap_diverging(0.5 + 0.5 * diff / u_diff_range), 1.0);
        return;
    }
    float lit = u_mode == 0 ? shadow_lit(v_world_pos) : 1.0;
    frag_color = vec4(shade(v_world_pos, n, u_color, lit), 1.0);
}
