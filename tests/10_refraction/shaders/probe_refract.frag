#version 330 core
// Lab 10 graded probe: one function of your refract.glsl per pixel, on the
// two inputs of that pixel (texels 2i and 2i + 1 of u_in).
#include "glass_kit.glsl"
#include "refract.glsl"
out vec4 frag_color;
uniform sampler2D u_in;
uniform int u_mode; // cases.h
void main() {
    int i = int(gl_FragCoord.x);
    vec4 a = texelFetch(u_in, ivec2(2 * i, 0), 0), b = texelFetch(u_in, ivec2(2 * i + 1, 0), 0);
    vec4 r = vec4(0.0);
    if (u_mode == 0) r = vec4(refract_dir(a.xyz, b.xyz, a.w), 0.0);
    else if (u_mode == 1) r = vec4(fresnel_exact(a.x, a.y, a.z), fresnel_schlick(a.x, a.y, a.z), 0.0, 0.0);
    else {
        crossing c = cross_surface(a.xyz, b.xyz, a.w, int(b.w));
        if (u_mode == 2) r = vec4(c.refracted, c.reflectance);
        else if (u_mode == 3) r = vec4(c.reflected, c.transmittance);
        else r = vec4(c.entering ? 1.0 : 0.0, c.tir ? 1.0 : 0.0, 0.0, 0.0);
    }
    frag_color = r;
}
