#version 330 core
// Lab 03 — going further: the six faces of the cube in ONE depth pass
// (reference solution).
layout(triangles) in;
layout(triangle_strip, max_vertices = 18) out; // at most six triangles: one per face

// Face k's projection * view: cube_face_proj() * cube_face_view(k, ...).
uniform mat4 u_face_view_proj[6];

in vec3 g_world_pos[]; // the triangle's corners, world space

out vec3 v_world_pos; // for cube_depth.frag's stored_distance()

void main() {
    for (int face = 0; face < 6; face++) {
        for (int i = 0; i < 3; i++) {
            gl_Layer = face;
            v_world_pos = g_world_pos[i];
            gl_Position = u_face_view_proj[face] * vec4(g_world_pos[i], 1.0);
            EmitVertex();
        }
        EndPrimitive();
    }
}
