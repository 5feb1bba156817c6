/* sh (lab 11's answers, library shadelab_sh): the lat-long texels' exact
 * solid angles, the projection and the irradiance through both forms, the
 * clamped cosine's bands, against REFERENCE's oracle values. */
#include <math.h>
#include <string.h>

#include <criterion/criterion.h>

#include "shadelab/env.h"
#include "shadelab/sh.h"

static const double PI_D = 3.14159265358979323846;

static void constant_latlong(img_t *img, int w, int h, float value) {
    cr_assert(img_alloc(img, w, h, 3));
    for (int i = 0; i < w * h * 3; i++) img->data[i] = value;
}

Test(sh_ref, latlong_texels_cover_the_sphere) {
    img_t img;
    constant_latlong(&img, 64, 32, 1.0f);
    sh_texels_t t;
    cr_assert(sh_texels_alloc(&t, 64 * 32));
    sh_texels_from_latlong(&img, &t);
    double total = 0;
    for (int k = 0; k < t.count; k++) {
        total += t.r[k];
        cr_expect(fabsf(t.x[k] * t.x[k] + t.y[k] * t.y[k] + t.z[k] * t.z[k] - 1.0f) < 1e-5f);
    }
    cr_expect(fabs(total - 4 * PI_D) < 1e-4, "the rows' solid angles add up to %f, not 4 pi", total);
    sh_rgb_t l;
    sh_project(&t, 3, &l);
    cr_expect(fabsf(l.c[0][1] - 3.544908f) < 1e-3f, "L = 1: L00 = %f, want 2 sqrt(pi)", l.c[0][1]);
    vec3 e;
    sh_irradiance9(&l, (vec3){0, 1, 0}, e);
    cr_expect(fabsf(e[0] - (float)PI_D) < 2e-3f, "L = 1: E = %f, want pi", e[0]);
    sh_texels_free(&t);
    img_free(&img);
}

/* A delta light's coefficients through both forms of the irradiance:
 * REFERENCE's curve E9(cos) = 1/4 + cos/2 + 5/32 (3 cos^2 - 1). */
Test(sh_ref, both_forms_give_the_delta_curve) {
    sh_rgb_t l = {.bands = 3}, e;
    float y[9];
    vec3 s = {0, 0, 1};
    sh_basis(s, 3, y);
    for (int k = 0; k < 9; k++) l.c[k][0] = l.c[k][1] = l.c[k][2] = y[k];
    sh_irradiance_coeffs(&l, &e);
    for (int i = 0; i <= 36; i++) {
        float t = (float)i * 3.14159265f / 36.0f, c = cosf(t);
        vec3 n = {sinf(t), 0, c}, quad, bands;
        sh_irradiance9(&l, n, quad);
        sh_eval(&e, n, bands);
        double want = 0.25 + c / 2.0 + 5.0 / 32.0 * (3.0 * c * c - 1.0);
        cr_expect(fabs(quad[0] - want) < 1e-4 && fabs(bands[0] - want) < 1e-4,
                  "at %d degrees: quadratic form %f, band form %f, want %f", i * 5, quad[0], bands[0], want);
    }
    static const double a[5] = {3.14159265, 2.09439510, 0.78539816, 0.0, -0.13089969};
    for (int band = 0; band < 5; band++)
        cr_expect(fabs(sh_cosine_band(band) - a[band]) < 1e-6, "A_%d = %f", band, sh_cosine_band(band));
}

/* The brute force and the Phong prefilter on a constant cube: pi and 1. */
Test(sh_ref, brute_force_and_phong_on_a_constant_cube) {
    img_t faces[6];
    for (int f = 0; f < 6; f++) {
        cr_assert(img_alloc(&faces[f], 32, 32, 3));
        for (int i = 0; i < 32 * 32 * 3; i++) faces[f].data[i] = 1.0f;
    }
    sh_texels_t t;
    cr_assert(sh_texels_alloc(&t, 6 * 32 * 32));
    sh_texels_from_faces(faces, &t);
    vec3 e, g;
    sh_irradiance_at(&t, (vec3){0.6f, 0.0f, 0.8f}, e);
    sh_phong_at(&t, (vec3){0.0f, 0.6f, -0.8f}, 16.0f, g);
    cr_expect(fabsf(e[2] - (float)PI_D) < 3e-3f, "E = %f, want pi", e[2]);
    cr_expect(fabsf(g[1] - 1.0f) < 1e-2f, "the lobe integrates to %f, want 1", g[1]);
    sh_texels_free(&t);
    for (int f = 0; f < 6; f++) img_free(&faces[f]);
}

/* A function made of the basis, sampled into a lat-long map: its own
 * coefficients come back from the projection, every band to 4, and the
 * band form of its irradiance is A_l times them. */
Test(sh_ref, known_function_projects_to_its_coefficients) {
    enum { W = 512, H = 256 };
    sh_rgb_t f = {.bands = 5};
    for (int k = 0; k < SH_MAX_COEFFS; k++)
        for (int c = 0; c < 3; c++) f.c[k][c] = k == 0 ? 2.0f + (float)c : 0.3f * sinf(1.7f * (float)k + (float)c);
    img_t img;
    cr_assert(img_alloc(&img, W, H, 3));
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            vec3 d;
            env_latlong_to_dir((vec2){((float)x + 0.5f) / W, ((float)y + 0.5f) / H}, d);
            sh_eval(&f, d, img_px(&img, x, y));
        }
    sh_texels_t t;
    cr_assert(sh_texels_alloc(&t, W * H));
    sh_texels_from_latlong(&img, &t);
    sh_rgb_t l, e;
    sh_project(&t, 5, &l);
    for (int k = 0; k < SH_MAX_COEFFS; k++)
        for (int c = 0; c < 3; c++)
            cr_expect(fabsf(l.c[k][c] - f.c[k][c]) < 2e-3f, "coefficient %d, channel %d: %f, want %f", k, c, l.c[k][c],
                      f.c[k][c]);
    sh_irradiance_coeffs(&l, &e);
    cr_expect(fabsf(e.c[0][0] - (float)PI_D * l.c[0][0]) < 1e-5f && fabsf(e.c[12][1]) < 1e-6f &&
                  fabsf(e.c[20][2] + (float)(PI_D / 24.0) * l.c[20][2]) < 1e-5f,
              "E_lm = A_l L_lm: A_0 = pi, A_3 = 0, A_4 = -pi/24");
    sh_texels_free(&t);
    img_free(&img);
}
