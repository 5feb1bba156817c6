#version 330 core
#include "colormap.glsl"
// dbg_draw_difference(): |a - b| (largest channel) times a gain, as heat.
in vec2 v_uv;
out vec4 frag_color;
uniform sampler2D u_a;
uniform sampler2D u_b;
uniform float u_gain;
void main() {
    vec3 d = abs(texture(u_a, v_uv).rgb - texture(u_b, v_uv).rgb);
    frag_color = vec4(cmap_heat(max(d.r, max(d.g, d.b)) * u_gain), 1.0);
}
