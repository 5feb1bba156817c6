#version 330 core
// Test harness: the student's receiver_plane_bias() on a plane seen through
// a camera (the judge knows the plane and both matrices). Each pixel finds
// where its ray meets the plane, projects that point as the lab does, and
// writes rgb = the shadow coordinate (s, t, d), a = the bias.
#include "bias.glsl"
uniform mat4 u_inv_view_proj;
uniform mat4 u_light_view_proj;
uniform vec4 u_plane;
uniform vec2 u_size;
uniform int u_edge_on;
out vec4 frag_color;
void main() {
    vec2 px = gl_FragCoord.xy;
    // Edge-on: all rows see the same line of the plane, so dFdy is exactly 0.
    if (u_edge_on != 0) px.y = 0.5 * u_size.y;
    vec2 ndc = px / u_size * 2.0 - 1.0;
    vec4 a = u_inv_view_proj * vec4(ndc, -1.0, 1.0), b = u_inv_view_proj * vec4(ndc, 1.0, 1.0);
    vec3 o = a.xyz / a.w, d = b.xyz / b.w - o;
    vec3 p = o + d * ((u_plane.w - dot(u_plane.xyz, o)) / dot(u_plane.xyz, d));
    vec4 c = u_light_view_proj * vec4(p, 1.0);
    vec3 s = c.xyz / c.w * 0.5 + 0.5;
    frag_color = vec4(s, receiver_plane_bias(s));
}
