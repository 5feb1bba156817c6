#version 330 core
// Lab 08's GLSL probe: one input per pixel (u_in, RGBA32F, nearest), the
// function of the student's env_map.glsl that u_mode names (cases.h).
#include "env_map.glsl"
uniform sampler2D u_in;
uniform int u_mode;
out vec4 frag_color;
void main() {
    vec4 a = texelFetch(u_in, ivec2(gl_FragCoord.x, 0), 0);
    vec2 st;
    if (u_mode == 0) frag_color = vec4(env_dir_to_latlong(a.xyz), 0.0, 0.0);
    else if (u_mode == 1) frag_color = vec4(env_latlong_to_dir(a.xy), 0.0);
    else if (u_mode == 2) frag_color = vec4(env_dir_to_ball(a.xyz), 0.0, 0.0);
    else if (u_mode == 3) frag_color = vec4(env_ball_to_dir(a.xy), 0.0);
    else if (u_mode == 4) frag_color = vec4(0.0, 0.0, float(env_cube_face(a.xyz, st)), 0.0), frag_color.xy = st;
    else frag_color = vec4(env_cube_dir(int(a.z), a.xy), 0.0);
}
