#version 330 core
// Test lab: the error is in the included file.
#include "broken_part.glsl"
out vec4 frag_color;
void main() { frag_color = part(); }
