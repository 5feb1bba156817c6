#version 330 core
// Lab 04: shading with one or several shadow maps, and the aliasing measure.
//
// Compiled once per view (LAB04_MODE) and with or without blending
// (LAB04_BLEND), not switched by uniforms: a software renderer runs every
// side of a branch, so each variant holds only what its view computes.
#include "colormap.glsl"
#include "lighting.glsl"
#include "cascade_blend.glsl"

#ifndef LAB04_MODE
#define LAB04_MODE 0 // 0 final, 1 aliasing heat, 2 aliasing grey (log2 scale), 3 cascade colours, 4 texel grid, 5 mask, 6 lit without shadows, 7 blend grey
#endif
#ifndef LAB04_BLEND
#define LAB04_BLEND 0 // 1: cascade_blend() over u_blend_band of each slice; 0: switch maps at the splits
#endif

in vec3 v_world_pos;
in vec3 v_normal;
out vec4 frag_color;

uniform vec3 u_color;
uniform int u_count;           // maps in use (1..4)
uniform mat4 u_light_vp[4];    // world -> clip of each map
uniform float u_split_far[4];  // view distance where each map ends
uniform sampler2DArray u_maps; // one layer per map: one look-up whichever map a fragment uses
uniform float u_map_size;      // texels per side of each map
uniform float u_bias;
uniform vec3 u_view_dir;
uniform float u_near;          // where the first slice begins
uniform float u_blend_band;    // the fraction of each slice cascade_blend() fades over

int map_index() {
    float d = dot(v_world_pos - u_eye, u_view_dir);
    for (int i = 0; i < 3; i++)
        if (i + 1 < u_count && d > u_split_far[i]) continue; else return i;
    return u_count - 1;
}

// The shadow test in map i; s is the fragment's map coordinate there.
float lit_in(int i, out vec3 s) {
    vec4 c = u_light_vp[i] * vec4(v_world_pos, 1.0);
    s = c.xyz / c.w * 0.5 + 0.5;
    bool inside = all(greaterThanEqual(s, vec3(0.0))) && all(lessThanEqual(s, vec3(1.0)));
    return !inside || s.z <= texture(u_maps, vec3(s.xy, float(i))).r + u_bias ? 1.0 : 0.0;
}

vec3 cascade_tint(int i) {
    return i == 0 ? vec3(1.0, 0.45, 0.4) : i == 1 ? vec3(0.45, 1.0, 0.45) : i == 2 ? vec3(0.45, 0.6, 1.0) : vec3(1.0, 0.95, 0.4);
}

void main() {
    vec3 n = normalize(v_normal);
    int i = map_index();
    vec2 pick = vec2(float(i), 0.0);  // the map read and the next one's weight
#if LAB04_BLEND
    pick = cascade_blend(dot(v_world_pos - u_eye, u_view_dir), u_near, u_split_far, u_count, u_blend_band);
    i = clamp(int(pick.x + 0.5), 0, u_count - 1);
#endif
    // The next map, never one past the last (its weight is then wasted).
    int j = min(i + 1, u_count - 1);
    float w = clamp(pick.y, 0.0, 1.0);
    vec3 s, s_next;
    float lit = lit_in(i, s);
#if LAB04_BLEND
    if (w > 0.0) lit = mix(lit, lit_in(j, s_next), w);
#endif
#if LAB04_MODE == 1 || LAB04_MODE == 2 || LAB04_MODE == 4
    // Screen size of one texel: 1 / smallest singular value of the Jacobian
    // of the texel coordinates with respect to the pixel coordinates.
    vec2 t = s.xy * u_map_size;
    vec2 dx = dFdx(t), dy = dFdy(t);
    float a = dot(dx, dx), b = dot(dx, dy), d = dot(dy, dy);
    float tr = a + d, det = a * d - b * b;
    float smin2 = 0.5 * (tr - sqrt(max(tr * tr - 4.0 * det, 0.0)));
    float pixels_per_texel = 1.0 / sqrt(max(smin2, 1e-12));
    float l = log2(pixels_per_texel);
#endif
#if LAB04_MODE == 1
    frag_color = vec4(cmap_heat((l + 2.0) / 8.0), 1.0);  // 1/4 .. 64 pixels
#elif LAB04_MODE == 2
    frag_color = vec4(vec3(clamp((l + 8.0) / 16.0, 0.0, 1.0)), 1.0);
#elif LAB04_MODE == 3
    vec3 tint = mix(cascade_tint(i), cascade_tint(j), w);
    frag_color = vec4(shade(v_world_pos, n, u_color * tint, lit), 1.0);
#elif LAB04_MODE == 4
    vec2 g = abs(fract(t) - 0.5);
    float line = step(0.42, max(g.x, g.y));
    frag_color = vec4(mix(shade(v_world_pos, n, u_color, lit), vec3(0.05, 0.05, 0.1), line * 0.8), 1.0);
#elif LAB04_MODE == 5
    frag_color = vec4(vec3(lit), 1.0);
#elif LAB04_MODE == 6
    frag_color = vec4(shade(v_world_pos, n, u_color, 1.0), 1.0);
#elif LAB04_MODE == 7
    frag_color = vec4(vec3(clamp((pick.x + pick.y + 1.0) / 5.0, 0.0, 1.0)), 1.0);
#else
    frag_color = vec4(shade(v_world_pos, n, u_color, lit), 1.0);
#endif
}
