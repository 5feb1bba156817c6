#version 330 core
// Lab 10: the glass's pixels. Your shading (shaders/refract.glsl) gives the
// final colour: one interface, or two through the back surface, each
// channel with its own index under dispersion; u_output picks what is
// written instead (what the debug views and the graded tests read), from
// your cross_surface() at the front and, with two interfaces, the back.
#include "glass_kit.glsl"
#include "refract.glsl"
#include "env_display.glsl"
#include "colormap.glsl"
in vec3 v_world_pos;
in vec3 v_normal;
out vec4 frag_color;
uniform vec3 u_eye;
uniform float u_ior;       // n_d
uniform vec3 u_ior_rgb;    // your dispersion_indices()
uniform int u_fresnel;     // FRESNEL_*
uniform vec3 u_sigma;      // absorption per unit length (going further)
uniform int u_channel;     // 0 all, 1..3 one channel as grey
uniform int u_output;      // lab.h's OUTPUT_*
uniform float u_gain;      // heat scales x gain

// Compiled once per combination of GLASS_DEBUG (the debug outputs, else
// the shading), GLASS_TWO and GLASS_DISPERSION (lab.c's glass_program()):
// a software rasteriser runs every branch a uniform would pick between.
void main() {
    vec3 p = v_world_pos, n = normalize(v_normal), i = normalize(p - u_eye);
    vec3 c;
#if !GLASS_DEBUG
#if GLASS_DISPERSION
    c = shade_dispersed(p, i, n, u_ior_rgb, u_fresnel, GLASS_TWO != 0, u_sigma);
#elif GLASS_TWO
    c = shade_two(p, i, n, u_ior, u_fresnel, u_sigma);
#else
    c = shade_single(i, n, u_ior, u_fresnel);
#endif
    if (u_output == 0) {
        c = env_display(c);
        if (u_channel > 0) c = vec3(c[u_channel - 1]);
    }
#else
    // The path as the debug views show it: the front crossing, and with two
    // interfaces the back surface and the crossing there.
    crossing a = cross_surface(i, n, u_ior, u_fresnel), b;
    vec3 exit_point = p, exit_normal = n, out_dir = a.tir ? a.reflected : a.refracted;
    bool back = false;
    b.tir = false;
#if GLASS_TWO
    if (!a.tir) {
        back = back_surface(p, a.refracted, exit_point, exit_normal);
        if (back) {
            b = cross_surface(a.refracted, exit_normal, u_ior, u_fresnel);
            out_dir = b.tir ? b.reflected : b.refracted;
        }
    }
#endif
    float deviation = degrees(acos(clamp(dot(i, normalize(out_dir)), -1.0, 1.0)));
    float n1 = a.entering ? 1.0 : u_ior, n2 = a.entering ? u_ior : 1.0, cos_i = abs(dot(i, n));
    if (u_output == 2) c = a.refracted;
    else if (u_output == 3) c = a.tir ? vec3(0.0) : a.refracted * 0.5 + 0.5;
    else if (u_output == 4) c = vec3(a.tir ? 1.0 : 0.0, b.tir ? 1.0 : 0.0, back ? 1.0 : 0.0);
    else if (u_output == 5) c = a.tir ? vec3(0.9, 0.1, 0.1) : b.tir ? vec3(1.0, 0.85, 0.1) : vec3(0.12, 0.16, 0.22);
    else if (u_output == 6) c = vec3(a.reflectance, a.transmittance, 0.0);
    else if (u_output == 7) c = cmap_heat(a.reflectance);
    else if (u_output == 8) {
        float d = fresnel_schlick(cos_i, n1, n2) - fresnel_exact(cos_i, n1, n2);
        c = cmap_diverging(0.5 + 0.5 * d / 0.1 * u_gain);
    } else if (u_output == 9) c = cmap_heat(deviation / 60.0 * u_gain);
    else if (u_output == 10) c = p;
    else if (u_output == 11) c = n;
    else if (u_output == 12) c = exit_point;
    else if (u_output == 13) c = out_dir;
    else c = vec3(deviation);
#endif
    frag_color = vec4(c, 1.0);
}
