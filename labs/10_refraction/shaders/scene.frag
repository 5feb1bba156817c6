#version 330 core
// Lab 10: the ground and the chart as the scene shows them (the glass's
// surroundings cube holds the same, ray-cast: surround.frag).
#include "env_display.glsl"
#include "surroundings.glsl"
in vec3 v_world_pos;
in vec3 v_normal;
out vec4 frag_color;
void main() {
    vec3 p = v_world_pos;
    bool ground = normalize(v_normal).y > 0.5;
    vec3 albedo = ground ? ground_albedo(p.xz) : chart_albedo(p.xy);
    vec3 n = ground ? vec3(0.0, 1.0, 0.0) : vec3(0.0, 0.0, 1.0);
    frag_color = vec4(env_display(surface_light(albedo, n)), 1.0);
}
