#version 330 core
// Lab 08: the matte objects, lit by a fixed key light and a soft fill, shown
// as the environment is (env_display.glsl).
#include "env_display.glsl"
in vec3 v_world_pos;
in vec3 v_normal;
out vec4 frag_color;
uniform vec3 u_color;
void main() {
    vec3 n = normalize(v_normal), l = normalize(vec3(0.4, 0.8, 0.45));
    float lambert = max(dot(n, l), 0.0), fill = 0.5 + 0.5 * n.y;
    frag_color = vec4(env_display(u_color * (1.2 * lambert + 0.35 * fill)), 1.0);
}
