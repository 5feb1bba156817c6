#version 330 core
// Test harness: the student's filter u_method (0 hard, 1 hardware 2x2,
// 2 grid, 3 Poisson, 4 PCSS) at ground points u_start + i * u_step (pixel i),
// through the lab's light matrix.
#include "pcf.glsl"
uniform vec3 u_start;
uniform vec3 u_step;
uniform mat4 u_light_view_proj;
uniform int u_method;
out vec4 frag_color;
void main() {
    vec3 p = u_start + u_step * floor(gl_FragCoord.x);
    vec4 c = u_light_view_proj * vec4(p, 1.0);
    vec3 s = c.xyz / c.w * 0.5 + 0.5;
    float lit = u_method == 1 ? pcf_hardware(s)
              : u_method == 2 ? pcf_grid(s)
              : u_method == 3 ? pcf_poisson(s, gl_FragCoord.xy)
              : u_method == 4 ? pcss(s) : pcf_hard(s);
    frag_color = vec4(lit);
}
