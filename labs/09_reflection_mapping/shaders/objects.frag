#version 330 core
// Lab 09: the courtyard and the ordinary objects: albedo times a faint
// checker, lit by a key light and a sky fill (lab09_shade() in world.c is
// its CPU twin, for the ray-traced reference). u_tonemap 3 keeps the
// radiance (the cube maps rendered from the scene).
#include "env_display.glsl"
in vec3 v_world_pos;
in vec3 v_normal;
out vec4 frag_color;
uniform vec3 u_color;
void main() {
    vec3 p = v_world_pos, n = normalize(v_normal), l = normalize(vec3(0.4, 0.8, 0.45));
    int cell = int(floor(2.0 * p.x + 0.25)) + int(floor(2.0 * p.y + 0.25)) + int(floor(2.0 * p.z + 0.25));
    float checker = (cell & 1) != 0 ? 0.78 : 1.0;
    float lambert = max(dot(n, l), 0.0), fill = 0.5 + 0.5 * n.y;
    frag_color = vec4(env_display(u_color * checker * (0.85 * lambert + 0.3 * fill)), 1.0);
}
