#version 330 core
// Lab 11 graded probe: one function of your irradiance.glsl per pixel, on
// that pixel's input (texel i of u_in).
#include "irradiance_kit.glsl"
#include "irradiance.glsl"
out vec4 frag_color;
uniform sampler2D u_in;
uniform int u_mode; // cases.h
void main() {
    vec4 a = texelFetch(u_in, ivec2(int(gl_FragCoord.x), 0), 0);
    vec4 r = vec4(0.0);
    if (u_mode == 0) r = vec4(irradiance_sh9(u_sh, a.xyz), 0.0);
    else r = vec4(glossy_level(a.x), 0.0, 0.0, 0.0);
    frag_color = r;
}
