#version 330 core
// Lab 01: the light's depth pass (pass 1). Only depth is written.
layout(location = 0) in vec3 a_position;
uniform mat4 u_model;
uniform mat4 u_view_proj;
void main() { gl_Position = u_view_proj * u_model * vec4(a_position, 1.0); }
