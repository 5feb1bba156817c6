#version 330 core
// Lab 11: the objects. Your irradiance.glsl gives their light: diffuse()
// for the matte ones, glossy() for the glossy ones; the kit adds the
// directional light of the comparison and writes what u_output asks for
// (the debug views and the graded tests read the rest).
#include "irradiance_kit.glsl"
#include "irradiance.glsl"
#include "env_display.glsl"
#include "colormap.glsl"
in vec3 v_world_pos;
in vec3 v_normal;
out vec4 frag_color;
uniform vec3 u_eye;
uniform vec3 u_color;       // albedo (matte) or tint (glossy)
uniform int u_glossy_object;
uniform float u_roughness;
uniform int u_lighting;     // 0 environment, 1 directional, 2 both
uniform vec3 u_light_dir;   // towards the light (unit)
uniform vec3 u_light_e;     // its irradiance on a surface facing it
uniform int u_output;       // lab.h's OUTPUT_*
uniform float u_range;      // object_error: the scale's end (irradiance units)

void main() {
    vec3 n = normalize(v_normal), v = normalize(u_eye - v_world_pos);
    vec3 c = vec3(0.0);
    if (u_lighting != 1) c += u_glossy_object != 0 ? glossy(u_color, n, v, u_roughness) : diffuse(u_color, n);
    if (u_lighting != 0) c += u_color / PI * u_light_e * max(dot(n, u_light_dir), 0.0);
    if (u_output == 0) c = env_display(c);
    else if (u_output == 2) c = n * 0.5 + 0.5;
    else if (u_output == 3) c = env_display(irradiance(n) / PI);
    else if (u_output == 4) c = cmap_diverging(0.5 + 0.5 * (irradiance_sh9(u_sh, n) - texture(u_irradiance, n).rgb).g / u_range);
    else if (u_output == 5) c = irradiance(n);
    else if (u_output == 6) c = n;
    frag_color = vec4(c, 1.0);
}
