/* sh — the real spherical-harmonic basis to band 4, evaluation, rotation by
 * quadrature and windowing (sh.h). Lab 11's answers (projection,
 * irradiance, the convolutions) are not here: they are shadelab_sh. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "shadelab/sh.h"

static const double PI_D = 3.14159265358979323846;

void sh_basis_d(const double d[3], int bands, double *y) {
    /* The constants are sqrt((2l + 1)/(4 pi) (l - |m|)!/(l + |m|)!) times
     * the factors that make the polynomials below Legendre's (real form,
     * no Condon-Shortley sign: R&H's). */
    const double x = d[0], yy = d[1], z = d[2], x2 = x * x, y2 = yy * yy, z2 = z * z;
    if (bands < 1) return;
    y[0] = 0.5 * sqrt(1.0 / PI_D);
    if (bands < 2) return;
    const double c1 = sqrt(3.0 / (4.0 * PI_D));
    y[1] = c1 * yy, y[2] = c1 * z, y[3] = c1 * x;
    if (bands < 3) return;
    const double c2 = 0.5 * sqrt(15.0 / PI_D);
    y[4] = c2 * x * yy;
    y[5] = c2 * yy * z;
    y[6] = 0.25 * sqrt(5.0 / PI_D) * (3.0 * z2 - 1.0);
    y[7] = c2 * x * z;
    y[8] = 0.25 * sqrt(15.0 / PI_D) * (x2 - y2);
    if (bands < 4) return;
    const double c33 = 0.25 * sqrt(35.0 / (2.0 * PI_D)), c32 = 0.5 * sqrt(105.0 / PI_D),
                 c31 = 0.25 * sqrt(21.0 / (2.0 * PI_D));
    y[9] = c33 * yy * (3.0 * x2 - y2);
    y[10] = c32 * x * yy * z;
    y[11] = c31 * yy * (5.0 * z2 - 1.0);
    y[12] = 0.25 * sqrt(7.0 / PI_D) * z * (5.0 * z2 - 3.0);
    y[13] = c31 * x * (5.0 * z2 - 1.0);
    y[14] = 0.25 * sqrt(105.0 / PI_D) * z * (x2 - y2);
    y[15] = c33 * x * (x2 - 3.0 * y2);
    if (bands < 5) return;
    const double c44 = 0.75 * sqrt(35.0 / PI_D), c43 = 0.75 * sqrt(35.0 / (2.0 * PI_D)), c42 = 0.75 * sqrt(5.0 / PI_D),
                 c41 = 0.75 * sqrt(5.0 / (2.0 * PI_D));
    y[16] = c44 * x * yy * (x2 - y2);
    y[17] = c43 * yy * z * (3.0 * x2 - y2);
    y[18] = c42 * x * yy * (7.0 * z2 - 1.0);
    y[19] = c41 * yy * z * (7.0 * z2 - 3.0);
    y[20] = (3.0 / 16.0) * sqrt(1.0 / PI_D) * (35.0 * z2 * z2 - 30.0 * z2 + 3.0);
    y[21] = c41 * x * z * (7.0 * z2 - 3.0);
    y[22] = 0.5 * c42 * (x2 - y2) * (7.0 * z2 - 1.0);
    y[23] = c43 * x * z * (x2 - 3.0 * y2);
    y[24] = 0.25 * c44 * (x2 * (x2 - 3.0 * y2) - y2 * (3.0 * x2 - y2));
}

void sh_basis(const vec3 d, int bands, float *y) {
    double dd[3] = {d[0], d[1], d[2]}, yd[SH_MAX_COEFFS];
    if (bands < 1) return;
    if (bands > SH_MAX_BANDS) bands = SH_MAX_BANDS;
    sh_basis_d(dd, bands, yd);
    for (int k = 0; k < bands * bands; k++) y[k] = (float)yd[k];
}

void sh_eval(const sh_rgb_t *f, const vec3 d, vec3 out) {
    int bands = f->bands < 1 ? 1 : f->bands > SH_MAX_BANDS ? SH_MAX_BANDS : f->bands;
    float y[SH_MAX_COEFFS];
    sh_basis(d, bands, y);
    out[0] = out[1] = out[2] = 0.0f;
    for (int k = 0; k < bands * bands; k++)
        for (int c = 0; c < 3; c++) out[c] += f->c[k][c] * y[k];
}

/* Gauss-Legendre in z = cos(theta), 5 nodes (exact to degree 9), times 10
 * equally spaced azimuths (exact for every frequency below 10): the
 * product of two band-4 functions has degree 8 in z where its azimuthal
 * frequency is 0, and frequencies up to 8 elsewhere. */
void sh_quadrature_node(int k, vec3 d, float *weight) {
    static const double z[5] = {-0.906179845938664, -0.538469310105683, 0.0, 0.538469310105683, 0.906179845938664};
    static const double w[5] = {0.236926885056189, 0.478628670499366, 0.568888888888889, 0.478628670499366,
                                0.236926885056189};
    int i = k / 10, j = k % 10;
    double phi = 2.0 * PI_D * (j + 0.5) / 10.0, s = sqrt(1.0 - z[i] * z[i]);
    d[0] = (float)(s * cos(phi)), d[1] = (float)(s * sin(phi)), d[2] = (float)z[i];
    *weight = (float)(w[i] * 2.0 * PI_D / 10.0);
}

void sh_rotate(const sh_rgb_t *in, const mat3 rot, sh_rgb_t *out) {
    sh_rgb_t f = *in, r;
    memset(&r, 0, sizeof r);
    r.bands = f.bands < 1 ? 1 : f.bands > SH_MAX_BANDS ? SH_MAX_BANDS : f.bands;
    int n = r.bands * r.bands;
    for (int k = 0; k < SH_QUADRATURE; k++) {
        vec3 d, back;
        float w, y[SH_MAX_COEFFS];
        sh_quadrature_node(k, d, &w);
        /* rot^T d (cglm's mat3 is column-major: rot[column][row]) */
        back[0] = rot[0][0] * d[0] + rot[0][1] * d[1] + rot[0][2] * d[2];
        back[1] = rot[1][0] * d[0] + rot[1][1] * d[1] + rot[1][2] * d[2];
        back[2] = rot[2][0] * d[0] + rot[2][1] * d[1] + rot[2][2] * d[2];
        vec3 value;
        sh_eval(&f, back, value);
        sh_basis(d, r.bands, y);
        for (int i = 0; i < n; i++)
            for (int c = 0; c < 3; c++) r.c[i][c] += w * value[c] * y[i];
    }
    *out = r;
}

void sh_window_hann(sh_rgb_t *f, int width) {
    if (width < 1) width = 1;
    for (int l = 0; l < SH_MAX_BANDS; l++) {
        float s = l < width ? 0.5f * (1.0f + cosf((float)PI_D * (float)l / (float)width)) : 0.0f;
        for (int m = -l; m <= l; m++)
            for (int c = 0; c < 3; c++) f->c[SH_INDEX(l, m)][c] *= s;
    }
}

bool sh_texels_alloc(sh_texels_t *t, int count) {
    memset(t, 0, sizeof *t);
    if (count <= 0) return false;
    float **arrays[6] = {&t->x, &t->y, &t->z, &t->r, &t->g, &t->b};
    for (int k = 0; k < 6; k++) {
        *arrays[k] = calloc((size_t)count, sizeof(float));
        if (!*arrays[k]) {
            sh_texels_free(t);
            return false;
        }
    }
    t->count = count;
    return true;
}

void sh_texels_free(sh_texels_t *t) {
    free(t->x), free(t->y), free(t->z), free(t->r), free(t->g), free(t->b);
    memset(t, 0, sizeof *t);
}
