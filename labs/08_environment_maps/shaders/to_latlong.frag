#version 330 core
// Lab 08: an --env map given as a mirror ball or an angular map, made into
// a lat-long map with your mappings (v_uv is (u, 1 - v) of the lat-long).
#include "env_map.glsl"
in vec2 v_uv;
out vec4 frag_color;
uniform int u_layout;       // 2 mirror ball, 3 angular
uniform sampler2D u_source; // top row at t = 1
void main() {
    vec3 d = env_latlong_to_dir(vec2(v_uv.x, 1.0 - v_uv.y));
    vec2 uv = u_layout == 2 ? env_dir_to_ball(d) : env_dir_to_angular(d);
    frag_color = vec4(texture(u_source, vec2(uv.x, 1.0 - uv.y)).rgb, 1.0);
}
