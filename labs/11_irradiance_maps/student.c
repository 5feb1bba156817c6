/* Lab 11 — Irradiance environment maps: your C code. README: "What you
 * implement". */
#include "student.h"

#include <math.h>
#include <string.h>

#include "shadelab/env.h"

void cube_texels(const img_t faces[6], sh_texels_t *t) {
    /* TODO(lab): for every texel of every face, the unit direction through
     * its centre and its radiance times its solid angle (README, Texels).
     * Mind which way the rows run. For now every texel is empty. */
    (void)faces;
    for (int k = 0; k < t->count; k++) t->x[k] = t->y[k] = t->z[k] = t->r[k] = t->g[k] = t->b[k] = 0.0f;
}

void irradiance_at(const sh_texels_t *t, const vec3 n, vec3 e) {
    /* TODO(lab): the sum over the texels of L dw times the clamped cosine
     * (README, Brute force). For now: no light. */
    (void)t, (void)n;
    e[0] = e[1] = e[2] = 0.0f;
}

void project_sh(const sh_texels_t *t, int bands, sh_rgb_t *out) {
    /* TODO(lab): each coefficient as a sum over the texels (README, Nine
     * numbers). For now all zero. */
    (void)t;
    memset(out, 0, sizeof *out);
    out->bands = bands;
}

void irradiance_sh9(const sh_rgb_t *l, const vec3 n, vec3 e) {
    /* TODO(lab): Ramamoorthi & Hanrahan's quadratic form (README, Nine
     * numbers). For now: no light. */
    (void)l, (void)n;
    e[0] = e[1] = e[2] = 0.0f;
}

void phong_at(const sh_texels_t *t, const vec3 r, float s, vec3 out) {
    /* TODO(lab): the normalised Phong lobe about r over the texels (README,
     * Glossy). For now: no light. */
    (void)t, (void)r, (void)s;
    out[0] = out[1] = out[2] = 0.0f;
}

float cosine_band(int l) {
    /* TODO(lab, going further): A_l for any band, from the integral of the
     * clamped cosine against Legendre's polynomial P_l (README, Going
     * further). */
    (void)l;
    return 0.0f;
}
