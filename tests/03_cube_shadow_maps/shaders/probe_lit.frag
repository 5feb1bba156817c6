#version 330 core
// Test harness: the student's cube_shadow_lit() at u_points[i] = pixel i,
// against the cube map and uniforms the producer sets.
#include "cube_shadow.glsl"
uniform vec3 u_points[32];
out vec4 frag_color;
void main() { frag_color = vec4(cube_shadow_lit(u_points[int(gl_FragCoord.x)])); }
