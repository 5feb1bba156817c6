#version 330 core
// 2D overlay in pixels, origin at the top left of the target.
layout(location = 0) in vec2 a_position;
layout(location = 1) in vec4 a_color;
uniform vec2 u_target_size;
out vec4 v_color;
void main() {
    v_color = a_color;
    vec2 ndc = a_position / u_target_size * 2.0 - 1.0;
    gl_Position = vec4(ndc.x, -ndc.y, 0.0, 1.0);
}
