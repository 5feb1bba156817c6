#version 330 core
// Test harness: the student's cascade_blend() at the view depth of pixel i
// (texel i of u_inputs, exact floats, so the judge knows what was asked),
// with the slices and band of configuration texel u_n + i (one of up to 8).
// One texture holds both: the common probe binds one reliably.
#include "cascade_blend.glsl"
uniform sampler2D u_inputs;
uniform int u_n;
uniform float u_near[8];
uniform vec4 u_split_far[8];
uniform int u_count[8];
uniform float u_band[8];
out vec4 frag_color;
void main() {
    int x = int(gl_FragCoord.x);
    float d = texelFetch(u_inputs, ivec2(x, 0), 0).r;
    int c = clamp(int(texelFetch(u_inputs, ivec2(u_n + x, 0), 0).r + 0.5), 0, 7);
    vec4 s = u_split_far[c];
    float split_far[4] = float[4](s.x, s.y, s.z, s.w);
    float asked = d;
    vec2 b = cascade_blend(d, u_near[c], split_far, u_count[c], u_band[c]);
    frag_color = vec4(b, asked, float(c));
}
