#version 330 core
// Test harness: the student's shadow_bias() and shadow_lookup_point() for
// case i = pixel i: rgb = lookup point, a = bias.
#include "bias.glsl"
uniform vec3 u_n[16];
uniform vec3 u_l[16];
uniform vec3 u_p[16];
out vec4 frag_color;
void main() {
    int i = int(gl_FragCoord.x);
    frag_color = vec4(shadow_lookup_point(u_p[i], u_n[i], u_l[i]), shadow_bias(u_n[i], u_l[i]));
}
