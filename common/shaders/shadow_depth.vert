#version 330 core
// The depth pass into a shadow map: only depth is written.
layout(location = 0) in vec3 a_position;
uniform mat4 u_model;
uniform mat4 u_view_proj;
void main() { gl_Position = u_view_proj * u_model * vec4(a_position, 1.0); }
