#version 330 core
// Lab 08: the debug views, one full-screen pass each (u_mode). The view
// direction of each pixel comes from the camera; the mappings from your
// env_map.glsl.
#include "env_map.glsl"
#include "env_display.glsl"
#include "colormap.glsl"

in vec2 v_uv;
out vec4 frag_color;

uniform int u_mode;           // 1 cube cross, 2 face id, 3 direction, 4 lat-long, 5 mirror ball, 6 difference
uniform mat4 u_inv_view_proj; // the camera's
uniform samplerCube u_cube;   // your cube map
uniform sampler2D u_latlong;  // the lat-long map (top row at t = 1)
uniform float u_lod;          // mip level of the cube shown
uniform float u_gain;         // difference view: error x gain
uniform vec2 u_size;          // the target in pixels

vec3 view_dir() {
    vec2 ndc = v_uv * 2.0 - 1.0;
    vec4 a = u_inv_view_proj * vec4(ndc, -1.0, 1.0), b = u_inv_view_proj * vec4(ndc, 0.0, 1.0);
    return normalize(b.xyz / b.w - a.xyz / a.w);
}

vec3 latlong_at(vec2 uv) { return textureLod(u_latlong, vec2(uv.x, 1.0 - uv.y), 0.0).rgb; }

// A rectangle of aspect `aspect` (width / height) centred in the target:
// the position in it in [0, 1]^2 (y down), or outside it (< 0 or > 1).
vec2 letterbox(float aspect) {
    vec2 px = vec2(v_uv.x, 1.0 - v_uv.y) * u_size;
    vec2 box = u_size.x / u_size.y > aspect ? vec2(u_size.y * aspect, u_size.y) : vec2(u_size.x, u_size.x / aspect);
    return (px - 0.5 * (u_size - box)) / box;
}

// The direction through position (a, b) (a right, b down, in [0, 1]^2)
// of the cross cell of `face`, seen from inside (env.h's crosses; the
// kit's convention, not an exercise).
vec3 cross_cell_dir(int face, vec2 ab) {
    vec2 p = 2.0 * ab - 1.0;
    if (face == 0) return vec3(1.0, -p.y, p.x);
    if (face == 1) return vec3(-1.0, -p.y, -p.x);
    if (face == 2) return vec3(p.x, 1.0, -p.y);
    if (face == 3) return vec3(p.x, -1.0, p.y);
    if (face == 4) return vec3(-p.x, -p.y, 1.0);
    return vec3(p.x, -p.y, -1.0);
}

void main() {
    vec3 background = vec3(0.12, 0.13, 0.16);
    if (u_mode == 1) { // the cube cross
        vec2 q = letterbox(4.0 / 3.0);
        vec2 cell = floor(q * vec2(4.0, 3.0)), ab = fract(q * vec2(4.0, 3.0));
        int face = -1;
        if (cell.y == 1.0) face = cell.x == 0.0 ? 1 : cell.x == 1.0 ? 5 : cell.x == 2.0 ? 0 : cell.x == 3.0 ? 4 : -1;
        if (cell.x == 1.0 && cell.y == 0.0) face = 2;
        if (cell.x == 1.0 && cell.y == 2.0) face = 3;
        if (face < 0 || any(lessThan(q, vec2(0.0))) || any(greaterThan(q, vec2(1.0)))) {
            frag_color = vec4(background, 1.0);
            return;
        }
        vec3 c = env_display(textureLod(u_cube, cross_cell_dir(face, ab), u_lod).rgb);
        vec2 border = min(ab, 1.0 - ab) * u_size.y / 3.0;
        if (min(border.x, border.y) < 1.0) c = vec3(1.0);
        frag_color = vec4(c, 1.0);
        return;
    }
    if (u_mode == 4 || u_mode == 5) { // the lat-long map, the mirror ball
        vec2 q = letterbox(u_mode == 4 ? 2.0 : 1.0);
        if (any(lessThan(q, vec2(0.0))) || any(greaterThan(q, vec2(1.0)))) {
            frag_color = vec4(background, 1.0);
            return;
        }
        if (u_mode == 4) {
            frag_color = vec4(env_display(latlong_at(q)), 1.0);
            return;
        }
        vec3 d = env_ball_to_dir(q);
        if (dot(d, d) == 0.0) {
            frag_color = vec4(background, 1.0);
            return;
        }
        vec3 c = env_display(latlong_at(env_dir_to_latlong(d)));
        // Rings of equal angle from +z, every 30 degrees: how the ball's
        // rim squeezes the back hemisphere.
        float angle = degrees(acos(clamp(normalize(d).z, -1.0, 1.0))) / 30.0;
        float width = fwidth(angle);
        if (abs(angle - round(angle)) < width) c = mix(c, vec3(1.0, 0.85, 0.2), 0.8);
        frag_color = vec4(c, 1.0);
        return;
    }
    vec3 d = view_dir();
    if (u_mode == 3) {
        frag_color = vec4(d * 0.5 + 0.5, 1.0);
        return;
    }
    if (u_mode == 2) { // face id, with the lines where two components tie
        vec2 st;
        int face = env_cube_face(d, st);
        vec3 c = cmap_face(face);
        c *= 0.75 + 0.25 * step(0.5, fract(st.x * 4.0)) * step(0.5, fract(st.y * 4.0)); // the (s, t) grid
        vec3 a = abs(d);
        float m = max(a.x, max(a.y, a.z));
        float second = a.x == m ? max(a.y, a.z) : a.y == m ? max(a.x, a.z) : max(a.x, a.y);
        float tie = (m - second) / fwidth(m - second);
        if (tie < 1.5) c = vec3(1.0);
        frag_color = vec4(c, 1.0);
        return;
    }
    // 6: the difference between your cube and your lat-long look-up.
    vec3 a = textureLod(u_cube, d, 0.0).rgb, b = latlong_at(env_dir_to_latlong(d));
    float e = length(a - b) / max(length(b), 1e-3);
    frag_color = vec4(cmap_heat(e * u_gain), 1.0);
}
