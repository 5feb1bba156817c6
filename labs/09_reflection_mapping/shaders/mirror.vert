#version 330 core
// Lab 09: the mirror's vertices. The normal goes to world space through
// your world_normal(); in per-vertex mode the reflection vector is computed
// here, at the vertices, and interpolated (the slide's "Reflection mapping
// in GLSL").
#include "reflect.glsl"
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_model;
uniform mat3 u_normal_matrix; // your normal_matrix(u_model)
uniform mat4 u_view_proj;
uniform vec3 u_eye;
uniform bool u_builtin; // mirror_direction_builtin() instead of mirror_direction()
out vec3 v_world_pos;
out vec3 v_normal;
out vec3 v_vertex_reflection; // r at the vertex, interpolated (per-vertex mode)
void main() {
    vec4 world = u_model * vec4(a_position, 1.0);
    v_world_pos = world.xyz;
    v_normal = world_normal(u_normal_matrix, a_normal);
    vec3 v = view_vector(u_eye, world.xyz);
    v_vertex_reflection = u_builtin ? mirror_direction_builtin(v, v_normal) : mirror_direction(v, v_normal);
    gl_Position = u_view_proj * world;
}
