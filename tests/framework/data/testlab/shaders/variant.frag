#version 330 core
// Test lab: a program per LEVEL (app_variant); LEVEL 3 does not compile.
out vec4 frag_color;
#ifndef LEVEL
#define LEVEL 0
#endif
#if LEVEL == 3
this is not GLSL
#endif
void main() { frag_color = vec4(float(LEVEL) / 2.0, 0.0, 0.0, 1.0); }
