/* Lab 11 — Irradiance environment maps: the reference solution's C. */
#include "student.h"

#include <math.h>
#include <string.h>

#include "shadelab/env.h"

static const float PI = 3.14159265358979f;

void cube_texels(const img_t faces[6], sh_texels_t *t) {
    int n = faces[0].width, k = 0;
    for (int f = 0; f < 6; f++)
        for (int row = 0; row < n; row++)
            for (int col = 0; col < n; col++, k++) {
                /* Row 0 is the top of the face, t = 1. */
                vec2 st = {((float)col + 0.5f) / (float)n, 1.0f - ((float)row + 0.5f) / (float)n};
                vec3 d;
                env_cube_dir(f, st, d);
                float dw = (float)env_texel_solid_angle(n, col, row);
                const float *l = img_px(&faces[f], col, row); /* RGB, or RGBA as tex_read gives */
                int green = faces[f].channels > 1 ? 1 : 0, blue = faces[f].channels > 2 ? 2 : 0;
                t->x[k] = d[0], t->y[k] = d[1], t->z[k] = d[2];
                t->r[k] = l[0] * dw, t->g[k] = l[green] * dw, t->b[k] = l[blue] * dw;
            }
}

/* The clamped cosine, without a branch. */
static inline float clamped(float c) { return c > 0.0f ? c : 0.0f; }

void irradiance_at(const sh_texels_t *t, const vec3 n, vec3 e) {
    /* Eight partial sums per channel over the separate arrays: a loop the
     * compiler runs on eight texels at once. (It may not reorder one
     * floating-point sum into eight by itself, without -ffast-math: the
     * lanes are written out.) */
    enum { LANES = 8 };
    float r[LANES] = {0}, g[LANES] = {0}, b[LANES] = {0};
    const float nx = n[0], ny = n[1], nz = n[2];
    int k = 0;
    for (; k + LANES <= t->count; k += LANES)
        for (int j = 0; j < LANES; j++) {
            float c = clamped(nx * t->x[k + j] + ny * t->y[k + j] + nz * t->z[k + j]);
            r[j] += c * t->r[k + j], g[j] += c * t->g[k + j], b[j] += c * t->b[k + j];
        }
    for (; k < t->count; k++) { /* the last few */
        float c = clamped(nx * t->x[k] + ny * t->y[k] + nz * t->z[k]);
        r[0] += c * t->r[k], g[0] += c * t->g[k], b[0] += c * t->b[k];
    }
    e[0] = e[1] = e[2] = 0.0f;
    for (int j = 0; j < LANES; j++) e[0] += r[j], e[1] += g[j], e[2] += b[j];
}

void project_sh(const sh_texels_t *t, int bands, sh_rgb_t *out) {
    memset(out, 0, sizeof *out);
    bands = bands < 1 ? 1 : bands > SH_MAX_BANDS ? SH_MAX_BANDS : bands;
    out->bands = bands;
    double sum[SH_MAX_COEFFS][3] = {{0}};
    for (int k = 0; k < t->count; k++) {
        float y[SH_MAX_COEFFS];
        sh_basis((vec3){t->x[k], t->y[k], t->z[k]}, bands, y);
        for (int i = 0; i < bands * bands; i++)
            sum[i][0] += y[i] * t->r[k], sum[i][1] += y[i] * t->g[k], sum[i][2] += y[i] * t->b[k];
    }
    for (int i = 0; i < bands * bands; i++)
        for (int c = 0; c < 3; c++) out->c[i][c] = (float)sum[i][c];
}

void irradiance_sh9(const sh_rgb_t *l, const vec3 n, vec3 e) {
    const float c1 = 0.429043f, c2 = 0.511664f, c3 = 0.743125f, c4 = 0.886227f, c5 = 0.247708f;
    const float x = n[0], y = n[1], z = n[2];
    for (int c = 0; c < 3; c++) {
        const float L00 = l->c[0][c], L1m1 = l->c[1][c], L10 = l->c[2][c], L11 = l->c[3][c], L2m2 = l->c[4][c],
                    L2m1 = l->c[5][c], L20 = l->c[6][c], L21 = l->c[7][c], L22 = l->c[8][c];
        e[c] = c1 * L22 * (x * x - y * y) + c3 * L20 * z * z + c4 * L00 - c5 * L20 +
               2.0f * c1 * (L2m2 * x * y + L21 * x * z + L2m1 * y * z) + 2.0f * c2 * (L11 * x + L1m1 * y + L10 * z);
    }
}

/* c^s for c in [0, 1]: by squaring when s is a whole number (the lab's
 * exponents are powers of 4), which vectorises, else by powf. */
static float lobe(float c, float s, int whole) {
    if (whole < 0) return c > 0.0f ? powf(c, s) : 0.0f;
    float result = 1.0f, square = c;
    for (int bits = whole; bits; bits >>= 1, square *= square)
        if (bits & 1) result *= square;
    return result;
}

void phong_at(const sh_texels_t *t, const vec3 r, float s, vec3 out) {
    int whole = s == floorf(s) && s <= 65536.0f ? (int)s : -1;
    float sr = 0.0f, sg = 0.0f, sb = 0.0f;
    for (int k = 0; k < t->count; k++) {
        float c = r[0] * t->x[k] + r[1] * t->y[k] + r[2] * t->z[k], w = c > 0.0f ? lobe(c, s, whole) : 0.0f;
        sr += w * t->r[k], sg += w * t->g[k], sb += w * t->b[k];
    }
    float norm = (s + 1.0f) / (2.0f * PI);
    out[0] = norm * sr, out[1] = norm * sg, out[2] = norm * sb;
}

float cosine_band(int l) {
    /* A_l = 2 pi times the integral of P_l(z) z over [0, 1]: 2 pi / 3 for
     * l = 1, zero for the other odd bands, and for even l
     * 2 pi (-1)^(l/2 - 1) / ((l + 2)(l - 1)) * l! / (2^l ((l/2)!)^2). */
    if (l == 1) return 2.0f * PI / 3.0f;
    if (l < 0 || l % 2) return 0.0f;
    double binomial = 1.0; /* l! / (2^l ((l/2)!)^2): the central binomial coefficient over 2^l */
    for (int k = 1; k <= l / 2; k++) binomial *= (double)(l / 2 + k) / (4.0 * k);
    double sign = (l / 2) % 2 ? 1.0 : -1.0;
    return (float)(2.0 * PI * sign / ((l + 2.0) * (l - 1.0)) * binomial);
}
