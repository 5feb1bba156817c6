#version 330 core
// Test harness: evaluates the student's shadow_coord() and shadow_lit() at
// the points in u_points, one point per pixel of a 1-pixel-high float target (up to 64 points).
#include "shadow.glsl"
uniform vec3 u_points[64];
out vec4 frag_color;
void main() {
    vec3 p = u_points[int(gl_FragCoord.x)];
    frag_color = vec4(shadow_coord(p), shadow_lit(p));
}
