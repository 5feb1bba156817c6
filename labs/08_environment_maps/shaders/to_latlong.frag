#version 330 core
// Lab 08: an --env map given as a mirror ball, an angular map or a cube
// cross, made into a lat-long map with your mappings (v_uv is (u, 1 - v)
// of the lat-long): your env_latlong_to_dir, then env_dir_to_ball (or the
// given env_dir_to_angular), or your env_cube_face with the crosses' cells
// as env.h lays them out.
#include "env_map.glsl"
in vec2 v_uv;
out vec4 frag_color;
uniform int u_layout;       // env_layout_t: 2 mirror ball, 3 angular, 4 horizontal cross, 5 vertical cross
uniform sampler2D u_source; // top row at t = 1

// The position of d in its face's cell of a cross, (a, b) in [0, 1]^2 (a
// right, b down), and the cell (column, row).
vec2 cross_uv(vec3 d) {
    vec2 st;
    int face = env_cube_face(d, st);
    vec3 c = d / max(abs(d.x), max(abs(d.y), abs(d.z)));
    bool vertical = u_layout == 5;
    vec2 p, cell;
    if (face == 0) p = vec2(c.z, -c.y), cell = vec2(2.0, 1.0);
    else if (face == 1) p = vec2(-c.z, -c.y), cell = vec2(0.0, 1.0);
    else if (face == 2) p = vec2(c.x, -c.z), cell = vec2(1.0, 0.0);
    else if (face == 3) p = vec2(c.x, c.z), cell = vec2(1.0, 2.0);
    else if (face == 4) p = vertical ? vec2(c.x, c.y) : vec2(-c.x, -c.y), cell = vertical ? vec2(1.0, 3.0) : vec2(3.0, 1.0);
    else p = vec2(c.x, -c.y), cell = vec2(1.0, 1.0);
    vec2 grid = vertical ? vec2(3.0, 4.0) : vec2(4.0, 3.0);
    // Within the cell only: its neighbours in the image are not all its
    // neighbours on the sphere.
    float texel = grid.x / float(textureSize(u_source, 0).x);
    vec2 ab = clamp(0.5 * (p + 1.0), 0.5 * texel, 1.0 - 0.5 * texel);
    return (cell + ab) / grid;
}

void main() {
    vec3 d = env_latlong_to_dir(vec2(v_uv.x, 1.0 - v_uv.y));
    vec2 uv = u_layout == 2 ? env_dir_to_ball(d) : u_layout == 3 ? env_dir_to_angular(d) : cross_uv(d);
    frag_color = vec4(texture(u_source, vec2(uv.x, 1.0 - uv.y)).rgb, 1.0);
}
