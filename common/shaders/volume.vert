#version 330 core
// Shadow-volume vertices in world space, homogeneous: w = 1 for points,
// w = 0 for points at infinity (a 3-component attribute reads as w = 1).
layout(location = 0) in vec4 a_position;
uniform mat4 u_view_proj;
void main() { gl_Position = u_view_proj * a_position; }
