#version 330 core
// Lab 03: the vertex stage of the layered depth pass (passes = layered).
// No camera here: which face a triangle goes to, and with which matrix, is
// the geometry shader's business (cube_layers.geom), so each vertex leaves
// in world space, in g_world_pos and, the same point, in gl_Position (w = 1).
layout(location = 0) in vec3 a_position;
uniform mat4 u_model;
out vec3 g_world_pos;
void main() {
    vec4 world = u_model * vec4(a_position, 1.0);
    g_world_pos = world.xyz;
    gl_Position = world;
}
