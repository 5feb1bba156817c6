#version 330 core
// One face of a cube map from a 2D environment: the direction through each
// texel (v_uv is (s, t) on face u_face) looks up the source in its layout.
// The mappings come from env_map.glsl along the search path: in lab 08 the
// student's, in the labs after it the kit's.
#include "env_map.glsl"
in vec2 v_uv;
out vec4 frag_color;
uniform int u_face;
uniform int u_layout;       // env_layout_t: 1 lat-long, 2 mirror ball, 3 angular
uniform sampler2D u_source; // the image as tex_create makes it: its top row at t = 1
void main() {
    vec3 d = env_cube_dir(u_face, v_uv);
    vec2 uv = u_layout == 2 ? env_dir_to_ball(d) : u_layout == 3 ? env_dir_to_angular(d) : env_dir_to_latlong(d);
    frag_color = vec4(texture(u_source, vec2(uv.x, 1.0 - uv.y)).rgb, 1.0);
}
