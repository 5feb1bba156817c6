#version 330 core
// Lab 03 — going further: the six faces of the cube in ONE depth pass.
//
// The lab draws the scene once into the whole cube map, attached as a
// layered framebuffer (layer k = face k, GL's order +X, -X, +Y, -Y, +Z, -Z),
// when passes = layered (key L). Between cube_layers.vert and
// cube_depth.frag this shader gets each triangle of the scene in world
// space and must hand it to every face that should see it, as the six
// passes would have drawn it there.
layout(triangles) in;
layout(triangle_strip, max_vertices = 18) out; // at most six triangles: one per face

// Face k's projection * view: cube_face_proj() * cube_face_view(k, ...),
// built by the lab from your student.c.
uniform mat4 u_face_view_proj[6];

in vec3 g_world_pos[]; // the triangle's corners, world space (also in gl_in[i].gl_Position, w = 1)

// What cube_depth.frag reads: the fragment's world position, which it hands
// to your stored_distance().
out vec3 v_world_pos;

// For each face: every vertex of the triangle carries that face's layer in
// gl_Layer, its clip position for that face in gl_Position and its world
// position in v_world_pos; each face's copy is a triangle of its own. The
// outputs are undefined after each EmitVertex(): write all of them for
// every vertex.
void main() {
    // TODO(lab): emit the triangle once per face. Emitting nothing leaves
    // the cube at the far distance everywhere (everything lit).
}
