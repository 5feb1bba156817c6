#version 330 core
// Lab 11: the objects. Your irradiance.glsl gives their light: diffuse()
// for the matte ones, glossy() for the glossy ones; the kit adds the
// directional light of the comparison and writes what u_output asks for
// (the debug views and the graded tests read the rest). Compiled once per
// method (LAB11_METHOD) and kind (OBJ_KIND: 0 matte, 1 glossy, 2 the debug
// outputs): lab.c's objects_program().
#include "irradiance_kit.glsl"
#include "irradiance.glsl"
#include "env_display.glsl"
#include "colormap.glsl"
in vec3 v_world_pos;
in vec3 v_normal;
out vec4 frag_color;
uniform vec3 u_eye;
uniform vec3 u_color;       // albedo (matte) or tint (glossy)
uniform float u_roughness;
uniform int u_lighting;     // 0 environment, 1 directional, 2 both
uniform vec3 u_light_dir;   // towards the light (unit)
uniform vec3 u_light_e;     // its irradiance on a surface facing it
uniform int u_output;       // lab.h's OUTPUT_*
uniform float u_range;      // object_error: the scale's end (irradiance units)

void main() {
    vec3 n = normalize(v_normal), v = normalize(u_eye - v_world_pos);
    vec3 c = vec3(0.0);
#if OBJ_KIND < 2
    if (u_lighting != 1) c += OBJ_KIND == 1 ? glossy(u_color, n, v, u_roughness) : diffuse(u_color, n);
    if (u_lighting != 0) c += u_color / PI * u_light_e * max(dot(n, u_light_dir), 0.0);
    if (u_output == 0) c = env_display(c);
#else
    const vec3 luma = vec3(0.2126, 0.7152, 0.0722);
    if (u_output == 2) c = n * 0.5 + 0.5;
    else if (u_output == 3) c = env_display(irradiance(n) / PI);
    else if (u_output == 4) { // the SH reconstruction the views compare: SH9, or the sh method's bands
        vec3 e = u_method == METHOD_SH ? irradiance_bands(n) : irradiance_sh9(u_sh, n);
        c = cmap_diverging(0.5 + 0.5 * dot(e - texture(u_irradiance, n).rgb, luma) / u_range);
    }
    else if (u_output == 5) c = irradiance(n);
    else c = n;
#endif
    frag_color = vec4(c, 1.0);
}
