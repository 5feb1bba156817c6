#version 330 core
#include "colormap.glsl"
// The texture viewer of dbg_draw_texture(); modes match dbg_tex_mode_t.
in vec2 v_uv;
out vec4 frag_color;
uniform sampler2D u_tex;
uniform samplerCube u_cube;
uniform sampler2DArray u_array;
uniform int u_kind;       // 0 2D, 1 cube (u_face), 2 array (u_face is the layer)
uniform int u_face;
uniform int u_mode;
uniform int u_channel;
uniform vec2 u_range;     // min, max
uniform vec2 u_near_far;
uniform bool u_ortho;

vec3 cube_dir(int face, vec2 uv) {
    // (s, t) of the face -> direction, inverting the GL face table.
    vec2 c = uv * 2.0 - 1.0;
    float sc = c.x, tc = -c.y; // image rows go down, t goes up the face
    if (face == 0) return vec3(1.0, -tc, -sc);
    if (face == 1) return vec3(-1.0, -tc, sc);
    if (face == 2) return vec3(sc, 1.0, tc);
    if (face == 3) return vec3(sc, -1.0, -tc);
    if (face == 4) return vec3(sc, -tc, 1.0);
    return vec3(-sc, -tc, -1.0);
}

void main() {
    vec4 t = u_kind == 1   ? texture(u_cube, cube_dir(u_face, v_uv))
             : u_kind == 2 ? texture(u_array, vec3(v_uv, float(u_face)))
                           : texture(u_tex, v_uv);
    float v = t[u_channel];
    float span = max(u_range.y - u_range.x, 1e-20);
    if (u_mode == 0) frag_color = vec4(t.rgb, 1.0);
    else if (u_mode == 1) frag_color = vec4(vec3(v), 1.0);
    else if (u_mode == 2) {
        float n = u_near_far.x, f = u_near_far.y, lin = t.r;
        if (!u_ortho) {
            float z = 2.0 * n * f / (f + n - (2.0 * t.r - 1.0) * (f - n));
            lin = (z - n) / (f - n);
        }
        frag_color = vec4(vec3(pow(clamp(lin, 0.0, 1.0), 0.6)), 1.0);
    } else if (u_mode == 3) frag_color = vec4(cmap_heat((v - u_range.x) / span), 1.0);
    else frag_color = vec4(cmap_diverging((v - u_range.x) / span), 1.0);
}
