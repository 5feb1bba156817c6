#version 330 core
// Test harness: the student's stored_distance() at u_points[i] = pixel i.
#include "cube_shadow.glsl"
uniform vec3 u_points[16];
out vec4 frag_color;
void main() { frag_color = vec4(stored_distance(u_points[int(gl_FragCoord.x)])); }
