#version 330 core
// Lab 05: shading with the chosen filter, and the views of the lit fraction.
#include "pcf.glsl"
#include "colormap.glsl"
#include "lighting.glsl"

in vec3 v_world_pos;
in vec3 v_normal;
out vec4 frag_color;

uniform vec3 u_color;
// The view and the filter are constants: one program per pair, since a
// software renderer runs every side of a branch (a uniform choosing the
// filter would cost all five filters in every fragment).
#ifndef LAB05_MODE
#define LAB05_MODE 0   // 0 final, 1 lit fraction as heat, 2 lit fraction as grey, 3 lit without shadows
#endif
#ifndef LAB05_METHOD
#define LAB05_METHOD 0 // 0 hard, 1 hardware 2x2, 2 grid, 3 Poisson, 4 PCSS
#endif
uniform mat4 u_light_view_proj;

float lit_fraction(vec3 s) {
    if (any(lessThan(s, vec3(0.0))) || any(greaterThan(s, vec3(1.0)))) return 1.0;
#if LAB05_METHOD == 1
    return pcf_hardware(s);
#elif LAB05_METHOD == 2
    return pcf_grid(s);
#elif LAB05_METHOD == 3
    return pcf_poisson(s, gl_FragCoord.xy);
#elif LAB05_METHOD == 4
    return pcss(s);
#else
    return pcf_hard(s);
#endif
}

void main() {
    vec4 c = u_light_view_proj * vec4(v_world_pos, 1.0);
#if LAB05_MODE == 3
    float lit = 1.0;
#else
    float lit = clamp(lit_fraction(c.xyz / c.w * 0.5 + 0.5), 0.0, 1.0);
#endif
#if LAB05_MODE == 1
    frag_color = vec4(cmap_heat(lit), 1.0);
#elif LAB05_MODE == 2
    frag_color = vec4(vec3(lit), 1.0);
#else
    frag_color = vec4(shade(v_world_pos, normalize(v_normal), u_color, lit), 1.0);
#endif
}
