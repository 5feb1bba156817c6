/* Lab 11 — graded tests, from the definitions: the cube's texel directions
 * from the OpenGL table and their exact solid angles, the irradiance
 * integral summed in double precision, closed-form SH coefficients of
 * functions built from the basis, Ramamoorthi & Hanrahan's constants as
 * A_l times the basis, the 3/32 bound on the five shipped maps, the
 * normalised Phong lobe, and analytic sphere normals and mirror directions
 * for the rendered objects. The student's C and GLSL come back from the
 * producer as data. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <criterion/criterion.h>

#include "cases.h"
#include "judge.h"
#include "oracle.h"
#include "shadelab/env.h"
#include "shadelab/log.h"
#include "shadelab/rt.h"
#include "shadelab/sh.h"
#include "world.h"

static const double PI_D = 3.14159265358979323846;
/* objects.frag's outputs (lab.h, which the judge does not include). */
enum { OUT_RADIANCE = 1, OUT_NORMAL = 6 };

/* ---- small helpers ----------------------------------------------------------------- */

static unsigned rng;
static double rnd(void) {
    rng = rng * 1664525u + 1013904223u;
    return (double)(rng >> 8) / 16777216.0;
}
static double dot3(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
static void normalize3(double a[3]) {
    double l = sqrt(dot3(a, a));
    for (int k = 0; k < 3; k++) a[k] /= l;
}
static void random_unit(double d[3]) {
    double z = 2 * rnd() - 1, phi = 2 * PI_D * rnd(), r = sqrt(1 - z * z);
    d[0] = r * cos(phi), d[1] = r * sin(phi), d[2] = z;
}

/* ---- the cube, from the OpenGL table ----------------------------------------------- */

/* The direction (not unit) through (s, t) of face f (GL order), from the
 * spec's table of major axes: sc = 2s - 1, tc = 2t - 1. */
static void gl_face_dir(int f, double s, double t, double d[3]) {
    double sc = 2 * s - 1, tc = 2 * t - 1;
    static const int axes[6][3][2] = {
        /* each component: (which of 1, sc, tc; sign) */
        {{0, 1}, {2, -1}, {1, -1}}, {{0, -1}, {2, -1}, {1, 1}}, {{1, 1}, {0, 1}, {2, 1}},
        {{1, 1}, {0, -1}, {2, -1}}, {{1, 1}, {2, -1}, {0, 1}},  {{1, -1}, {2, -1}, {0, -1}},
    };
    double v[3] = {1, sc, tc};
    for (int k = 0; k < 3; k++) d[k] = axes[f][k][1] * v[axes[f][k][0]];
}

/* The exact solid angle of texel (x, y) of an n x n face. */
static double corner(double a, double b) { return atan2(a * b, sqrt(1 + a * a + b * b)); }
static double texel_solid_angle(int n, int x, int y) {
    double a0 = 2.0 * x / n - 1, a1 = 2.0 * (x + 1) / n - 1, b0 = 2.0 * y / n - 1, b1 = 2.0 * (y + 1) / n - 1;
    return corner(a1, b1) - corner(a0, b1) - corner(a1, b0) + corner(a0, b0);
}

/* The judge's texels of a cube whose radiance is value(d) (or the faces'
 * when faces is not NULL), exact: unit direction of each texel centre,
 * radiance times exact solid angle. Rows from t = 1 down. */
typedef void (*radiance_fn)(const double d[3], const void *user, double l[3]);
typedef struct texels_t {
    int count;
    double (*d)[3], (*l)[3];
} texels_t;
static void make_texels(int n, const float *faces, radiance_fn value, const void *user, texels_t *t) {
    t->count = 6 * n * n;
    t->d = calloc((size_t)t->count, sizeof *t->d), t->l = calloc((size_t)t->count, sizeof *t->l);
    cr_assert(t->d && t->l);
    int k = 0;
    for (int f = 0; f < 6; f++)
        for (int y = 0; y < n; y++)
            for (int x = 0; x < n; x++, k++) {
                gl_face_dir(f, (x + 0.5) / n, 1 - (y + 0.5) / n, t->d[k]);
                normalize3(t->d[k]);
                double l[3], dw = texel_solid_angle(n, x, y);
                if (faces)
                    for (int c = 0; c < 3; c++) l[c] = faces[(size_t)k * 3 + (size_t)c];
                else
                    value(t->d[k], user, l);
                for (int c = 0; c < 3; c++) t->l[k][c] = l[c] * dw;
            }
}
static void free_texels(texels_t *t) { free(t->d), free(t->l); }

static void constant_one(const double d[3], const void *user, double l[3]) {
    (void)d, (void)user;
    l[0] = l[1] = l[2] = 1.0;
}

/* The texels as the producer takes them. */
static void add_texels(wire_t *in, const texels_t *t) {
    texel_record_t *r = calloc((size_t)t->count, sizeof *r);
    cr_assert(r);
    for (int k = 0; k < t->count; k++)
        for (int c = 0; c < 3; c++) r[k].d[c] = (float)t->d[k][c], r[k].l[c] = (float)t->l[k][c];
    wire_add(in, "texels", WIRE_BYTES, r, sizeof *r * (size_t)t->count);
    free(r);
}

/* The irradiance and the Phong lobe by their definitions. */
static void oracle_irradiance(const texels_t *t, const double n[3], double e[3]) {
    e[0] = e[1] = e[2] = 0;
    for (int k = 0; k < t->count; k++) {
        double c = fmax(dot3(n, t->d[k]), 0);
        for (int ch = 0; ch < 3; ch++) e[ch] += c * t->l[k][ch];
    }
}
static void oracle_phong(const texels_t *t, const double r[3], double s, double out[3]) {
    out[0] = out[1] = out[2] = 0;
    for (int k = 0; k < t->count; k++) {
        double c = dot3(r, t->d[k]), w = c > 0 ? pow(c, s) : 0; /* the lobe ends at r . w = 0, also for s = 0 */
        for (int ch = 0; ch < 3; ch++) out[ch] += (s + 1) / (2 * PI_D) * w * t->l[k][ch];
    }
}

/* R&H's irradiance from nine coefficients, as A_l times the basis. */
static void oracle_e9(const double l[9][3], const double n[3], double e[3]) {
    double y[9];
    sh_basis_d(n, 3, y);
    static const double a[9] = {PI_D,     2 * PI_D / 3, 2 * PI_D / 3, 2 * PI_D / 3, PI_D / 4,
                                PI_D / 4, PI_D / 4,     PI_D / 4,     PI_D / 4};
    e[0] = e[1] = e[2] = 0;
    for (int k = 0; k < 9; k++)
        for (int c = 0; c < 3; c++) e[c] += a[k] * l[k][c] * y[k];
}

/* Runs a C case on `in` (freed) into *out. */
static void produce(const char *name, wire_t *in, double seconds, wire_t *out) {
    judge_produce_limited(name, in, seconds, out);
    wire_free(in);
}

static void get_vec3s(wire_t *out, int n, float (*dst)[3]) {
    judge_get(out, "results", dst, sizeof(float[3]) * (size_t)n);
    wire_free(out);
}

/* ---- texels ------------------------------------------------------------------------ */

/* Faces of random radiance at size n: cube_texels() against the table's
 * directions and the exact solid angles. */
static void check_texels(int n) {
    rng = 11u + (unsigned)n;
    float *faces = malloc(sizeof(float) * 18 * (size_t)n * (size_t)n);
    cr_assert(faces);
    for (int i = 0; i < 18 * n * n; i++) faces[i] = (float)(0.2 + rnd());
    wire_t in = {0}, out;
    wire_add(&in, "faces", WIRE_BYTES, faces, sizeof(float) * 18 * (size_t)n * (size_t)n);
    wire_add(&in, "size", WIRE_BYTES, &n, sizeof n);
    produce("texels", &in, JUDGE_CPU_SECONDS, &out);
    const texel_record_t *got;
    int count;
    judge_get_array(&out, "texels", sizeof *got, &got, &count);
    cr_assert_eq(count, 6 * n * n, "cube_texels() on 6 faces of %d x %d must give %d texels, not %d", n, n, 6 * n * n,
                 count);
    texels_t want;
    make_texels(n, faces, NULL, NULL, &want);
    double total = 0;
    for (int k = 0; k < count; k++) {
        int f = k / (n * n), y = (k / n) % n, x = k % n;
        double err = 0;
        for (int c = 0; c < 3; c++)
            err = isfinite(got[k].d[c]) ? fmax(err, fabs(got[k].d[c] - want.d[k][c])) : INFINITY;
        cr_assert(err < 1e-5,
                  "%dx%d faces: texel %d (face %d, row %d, column %d) has direction (%.5f, %.5f, %.5f); its centre "
                  "looks along (%.5f, %.5f, %.5f). Rows run from t = 1 down; the centre is at + 0.5; the face's axes "
                  "are the cube-map table's (README, Texels)",
                  n, n, k, f, y, x, got[k].d[0], got[k].d[1], got[k].d[2], want.d[k][0], want.d[k][1], want.d[k][2]);
        for (int c = 0; c < 3; c++) {
            double w = want.l[k][c], g = got[k].l[c];
            cr_assert(isfinite(g) && fabs(g - w) <= 1e-4 * fabs(w) + 1e-9,
                      "%dx%d faces: texel %d (face %d, row %d, column %d), channel %d: L dw = %.7g, want %.7g "
                      "(radiance %.4f times the texel's exact solid angle %.7g; the solid angle is not the same for "
                      "every texel: README, Texels)",
                      n, n, k, f, y, x, c, g, w, faces[(size_t)k * 3 + (size_t)c],
                      want.l[k][c] / faces[(size_t)k * 3 + (size_t)c]);
        }
        total += got[k].l[0] / faces[(size_t)k * 3];
    }
    cr_expect(fabs(total - 4 * PI_D) < 1e-4, "the solid angles add up to %.6f, not 4 pi", total);
    free_texels(&want);
    wire_free(&out);
    free(faces);
}

Test(texels, directions_and_solid_angles) {
    check_texels(1);
    check_texels(8);
    check_texels(32);
}

/* ---- brute force ------------------------------------------------------------------- */

#define NORMALS 200
static void random_normals(float (*n)[3], int count, unsigned seed) {
    rng = seed;
    for (int k = 0; k < count; k++) {
        double d[3];
        random_unit(d);
        for (int c = 0; c < 3; c++) n[k][c] = (float)d[c];
    }
    n[0][0] = 0, n[0][1] = 1, n[0][2] = 0; /* straight up, and along a face's corner */
    n[1][0] = n[1][1] = n[1][2] = 0.57735027f;
}

/* irradiance_at() on the texels t at n normals against the sum in double. */
static void irradiance_of(const texels_t *t, const float (*normals)[3], int n, float (*e)[3]) {
    wire_t in = {0}, out;
    add_texels(&in, t);
    wire_add(&in, "normals", WIRE_BYTES, normals, sizeof(float[3]) * (size_t)n);
    produce("irradiance", &in, 4.0, &out);
    get_vec3s(&out, n, e);
}

Test(brute, constant_environment_gives_pi) {
    texels_t t;
    make_texels(32, NULL, constant_one, NULL, &t);
    static float normals[NORMALS][3], e[NORMALS][3];
    random_normals(normals, NORMALS, 5u);
    irradiance_of(&t, (const float(*)[3])normals, NORMALS, e);
    for (int k = 0; k < NORMALS; k++)
        for (int c = 0; c < 3; c++)
            cr_assert(fabs(e[k][c] - PI_D) < 1e-3 * PI_D,
                      "L = 1 everywhere: E(n) = %.5f at n = (%.3f, %.3f, %.3f), want pi = 3.14159 (relative error "
                      "%.2g > 1e-3). The sum of L dw max(0, n . w) over every texel (README, Brute force)",
                      e[k][c], normals[k][0], normals[k][1], normals[k][2], fabs(e[k][c] / PI_D - 1));
    free_texels(&t);
}

/* A bright 2 x 2 patch on one face, dark elsewhere: a nearly point-like
 * light, whose irradiance is its power times the clamped cosine. */
static void patch_light(int n, double strength, texels_t *t, double dir[3]) {
    float *faces = calloc(18 * (size_t)n * (size_t)n, sizeof(float));
    cr_assert(faces);
    int f = 0, x0 = n / 2 - 3, y0 = n / 2 + 1; /* off the face's centre */
    for (int y = y0; y < y0 + 2; y++)
        for (int x = x0; x < x0 + 2; x++)
            for (int c = 0; c < 3; c++) faces[((size_t)(f * n + y) * n + x) * 3 + c] = (float)(strength * (c + 1));
    make_texels(n, faces, NULL, NULL, t);
    gl_face_dir(f, (x0 + 1.0) / n, 1 - (y0 + 1.0) / n, dir);
    normalize3(dir);
    free(faces);
}

Test(brute, point_light_gives_clamped_cosine) {
    texels_t t;
    double s[3];
    patch_light(32, 500.0, &t, s);
    static float normals[NORMALS][3], e[NORMALS][3];
    random_normals(normals, NORMALS, 9u);
    for (int k = 2; k < 6; k++) /* towards the light, and away from it */
        for (int c = 0; c < 3; c++) normals[k][c] = (float)(k % 2 ? -s[c] : s[c]);
    irradiance_of(&t, (const float(*)[3])normals, NORMALS, e);
    double power = 0;
    for (int k = 0; k < t.count; k++) power += t.l[k][0];
    for (int k = 0; k < NORMALS; k++) {
        double n[3] = {normals[k][0], normals[k][1], normals[k][2]}, want[3];
        oracle_irradiance(&t, n, want);
        for (int c = 0; c < 3; c++)
            cr_assert(fabs(e[k][c] - want[c]) < 1e-4 * power * (c + 1) + 1e-6,
                      "a small bright patch of power %.4f (channel %d) in direction (%.3f, %.3f, %.3f): at n = (%.3f, "
                      "%.3f, %.3f), n . s = %.3f, E = %.5f, want %.5f (its power times the clamped cosine)",
                      power * (c + 1), c, s[0], s[1], s[2], n[0], n[1], n[2], dot3(n, s), e[k][c], want[c]);
    }
    free_texels(&t);
}

/* ---- spherical harmonics ------------------------------------------------------------- */

/* A function given by its coefficients (sh_rgb_t, double evaluation). */
typedef struct known_t {
    int bands;
    double c[SH_MAX_COEFFS][3];
} known_t;
static void known_value(const double d[3], const void *user, double l[3]) {
    const known_t *f = user;
    double y[SH_MAX_COEFFS];
    sh_basis_d(d, f->bands, y);
    l[0] = l[1] = l[2] = 0;
    for (int k = 0; k < f->bands * f->bands; k++)
        for (int c = 0; c < 3; c++) l[c] += f->c[k][c] * y[k];
}

static void project(const texels_t *t, int bands, float coeffs[SH_MAX_COEFFS][3], int *bands_out) {
    wire_t in = {0}, out;
    add_texels(&in, t);
    wire_add(&in, "bands", WIRE_BYTES, &bands, sizeof bands);
    produce("project", &in, 4.0, &out);
    judge_get(&out, "coeffs", coeffs, sizeof(float[SH_MAX_COEFFS][3]));
    judge_get(&out, "bands", bands_out, sizeof *bands_out);
    wire_free(&out);
}

Test(sh, projection_of_known_functions) {
    /* L = 1: only L00 = 2 sqrt(pi). */
    texels_t t;
    make_texels(32, NULL, constant_one, NULL, &t);
    float c[SH_MAX_COEFFS][3];
    int bands;
    project(&t, 3, c, &bands);
    cr_assert_eq(bands, 3, "project_sh() must set out->bands to the bands asked for (3), not %d", bands);
    cr_assert(fabs(c[0][0] - 3.544908) < 1e-3, "L = 1: L00 = %.5f, want 2 sqrt(pi) = 3.544908 (README, Nine numbers)",
              c[0][0]);
    for (int k = 1; k < 9; k++)
        cr_assert(fabs(c[k][1]) < 1e-3, "L = 1 has no coefficient but L00; coefficient %d is %.5f", k, c[k][1]);
    free_texels(&t);
    /* Functions made of the basis: their own coefficients come back, at 3
     * bands and at 5, and nothing above the bands asked for. */
    for (int trial = 0; trial < 2; trial++) {
        known_t f = {.bands = trial ? 5 : 3};
        rng = 21u + (unsigned)trial;
        for (int k = 0; k < f.bands * f.bands; k++)
            for (int ch = 0; ch < 3; ch++) f.c[k][ch] = k == 0 ? 2.0 + ch : rnd() - 0.5;
        make_texels(64, NULL, known_value, &f, &t); /* fine enough that the sum is the integral to 1e-4 */
        project(&t, f.bands, c, &bands);
        for (int k = 0; k < f.bands * f.bands; k++)
            for (int ch = 0; ch < 3; ch++)
                cr_assert(fabs(c[k][ch] - f.c[k][ch]) < 1e-3,
                          "a function of %d bands with known coefficients: coefficient %d (l = %d), channel %d came "
                          "out %.5f, want %.5f. Each L_lm is the sum of L dw Y_lm(w) (README, Nine numbers)",
                          f.bands, k, (int)floor(sqrt(k)), ch, c[k][ch], f.c[k][ch]);
        if (f.bands == 3) {
            /* The same with bands 3 and 4 added: 3 bands asked for give the
             * same nine (the basis is orthonormal) and nothing above them. */
            free_texels(&t);
            known_t g = f;
            g.bands = 5;
            for (int k = 9; k < SH_MAX_COEFFS; k++)
                for (int ch = 0; ch < 3; ch++) g.c[k][ch] = rnd() - 0.5;
            make_texels(64, NULL, known_value, &g, &t);
            project(&t, 3, c, &bands);
            for (int k = 0; k < 9; k++)
                cr_assert(fabs(c[k][0] - f.c[k][0]) < 1e-3,
                          "bands 3 and 4 added to a known function change nothing in the first nine coefficients: "
                          "coefficient %d came out %.5f, want %.5f",
                          k, c[k][0], f.c[k][0]);
            for (int k = 9; k < SH_MAX_COEFFS; k++)
                cr_assert(c[k][0] == 0 && c[k][1] == 0 && c[k][2] == 0,
                          "project_sh() with 3 bands must leave coefficient %d zero (it is %.4f)", k, c[k][0]);
        }
        free_texels(&t);
    }
}

static void sh9_of(const float l[9][3], const float (*normals)[3], int n, float (*e)[3]) {
    wire_t in = {0}, out;
    wire_add(&in, "coeffs", WIRE_BYTES, l, sizeof(float[9][3]));
    wire_add(&in, "normals", WIRE_BYTES, normals, sizeof(float[3]) * (size_t)n);
    produce("sh9", &in, JUDGE_CPU_SECONDS, &out);
    get_vec3s(&out, n, e);
}

/* A unit-energy delta light in direction s: L_lm = Y_lm(s). */
static void delta_coeffs(const double s[3], float l[9][3]) {
    double y[9];
    sh_basis_d(s, 3, y);
    for (int k = 0; k < 9; k++) l[k][0] = l[k][1] = l[k][2] = (float)y[k];
}

/* Checks E9 from `got` at the normals for coefficient sets made by seed;
 * `where` names C or GLSL. */
static void check_e9(const char *where, const float l[9][3], const float (*normals)[3], const float (*got)[4],
                     const float (*got3)[3], int n) {
    double ld[9][3];
    for (int k = 0; k < 9; k++)
        for (int c = 0; c < 3; c++) ld[k][c] = l[k][c];
    for (int k = 0; k < n; k++) {
        double nd[3] = {normals[k][0], normals[k][1], normals[k][2]}, want[3];
        oracle_e9(ld, nd, want);
        for (int c = 0; c < 3; c++) {
            double g = got ? got[k][c] : got3[k][c];
            cr_assert(fabs(g - want[c]) < 2e-4 * (1 + fabs(want[c])),
                      "%s irradiance_sh9(): at n = (%.3f, %.3f, %.3f), channel %d, E = %.6f, want %.6f (the sum over "
                      "bands of A_l L_lm Y_lm(n), which the quadratic form writes out: README, Nine numbers)",
                      where, nd[0], nd[1], nd[2], c, g, want[c]);
        }
    }
}

Test(sh, quadratic_form) {
    static float normals[NORMALS][3], e[NORMALS][3];
    random_normals(normals, NORMALS, 31u);
    for (int trial = 0; trial < 6; trial++) {
        float l[9][3];
        rng = 40u + (unsigned)trial;
        for (int k = 0; k < 9; k++)
            for (int c = 0; c < 3; c++) l[k][c] = (float)(k == 0 ? 1.0 + rnd() : 2 * rnd() - 1);
        sh9_of((const float(*)[3])l, (const float(*)[3])normals, NORMALS, e);
        check_e9("C", (const float(*)[3])l, (const float(*)[3])normals, NULL, (const float(*)[3])e, NORMALS);
    }
    /* REFERENCE's values for a delta light at +z: 1.0625, 0.09375, 0.0625. */
    float l[9][3], n3[3][3] = {{0, 0, 1}, {1, 0, 0}, {0, 0, -1}}, e3[3][3];
    delta_coeffs((double[3]){0, 0, 1}, l);
    sh9_of((const float(*)[3])l, (const float(*)[3])n3, 3, e3);
    static const double want[3] = {1.0625, 0.09375, 0.0625};
    for (int k = 0; k < 3; k++)
        cr_assert(fabs(e3[k][0] - want[k]) < 1e-4,
                  "a unit delta light at +z (L_lm = Y_lm(+z)): E9 at %.0f degrees is %.5f, want %.5f (README, Nine "
                  "numbers)",
                  k * 90.0, e3[k][0], want[k]);
}

/* The GLSL functions through the probe: inputs a (vec4 each), `mode`. */
static void run_probe(int mode, const float (*inputs)[4], int n, const float l[9][3], float (*out)[4]) {
    wire_t in = {0}, res;
    wire_add(&in, "inputs", WIRE_BYTES, inputs, sizeof(float[4]) * (size_t)n);
    wire_add(&in, "mode", WIRE_BYTES, &mode, sizeof mode);
    wire_add(&in, "coeffs", WIRE_BYTES, l, sizeof(float[9][3]));
    produce("functions", &in, 6.0, &res); /* the lab opens first: its environment and shaders */
    judge_get(&res, "results", out, sizeof(float[4]) * (size_t)n);
    wire_free(&res);
}

Test(sh, glsl_quadratic_form) {
    static float inputs[NORMALS][4], out[NORMALS][4], normals[NORMALS][3];
    random_normals(normals, NORMALS, 33u);
    for (int k = 0; k < NORMALS; k++) memcpy(inputs[k], normals[k], sizeof normals[k]);
    float l[9][3];
    rng = 77u;
    for (int k = 0; k < 9; k++)
        for (int c = 0; c < 3; c++) l[k][c] = (float)(k == 0 ? 1.0 + rnd() : 2 * rnd() - 1);
    run_probe(PROBE_SH9, (const float(*)[4])inputs, NORMALS, (const float(*)[3])l, out);
    check_e9("GLSL", (const float(*)[3])l, (const float(*)[3])normals, (const float(*)[4])out, NULL, NORMALS);
}

/* Going further: A_l for any band, against 2 pi times the integral of
 * P_l(z) z over [0, 1] (Gauss-Legendre, exact for these polynomials). */
static double legendre(int l, double z) {
    double p0 = 1, p1 = z;
    if (l == 0) return 1;
    for (int k = 2; k <= l; k++) {
        double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
        p0 = p1, p1 = p2;
    }
    return p1;
}
static double oracle_band(int l) {
    static const double x[8] = {-0.960289856497536, -0.796666477413627, -0.525532409916329, -0.183434642495650,
                                0.183434642495650,  0.525532409916329,  0.796666477413627,  0.960289856497536};
    static const double w[8] = {0.101228536290376, 0.222381034453374, 0.313706645877887, 0.362683783378362,
                                0.362683783378362, 0.313706645877887, 0.222381034453374, 0.101228536290376};
    double sum = 0;
    for (int k = 0; k < 8; k++) {
        double z = 0.5 * (x[k] + 1);
        sum += 0.5 * w[k] * legendre(l, z) * z;
    }
    return 2 * PI_D * sum;
}

Test(sh, cosine_band_for_any_band) {
    int ls[13];
    for (int k = 0; k < 13; k++) ls[k] = k;
    wire_t in = {0}, out;
    wire_add(&in, "bands", WIRE_BYTES, ls, sizeof ls);
    produce("cosine", &in, JUDGE_CPU_SECONDS, &out);
    float got[13];
    judge_get(&out, "results", got, sizeof got);
    wire_free(&out);
    for (int l = 0; l < 13; l++)
        cr_assert(fabs(got[l] - oracle_band(l)) < 1e-5 * (1 + fabs(oracle_band(l))),
                  "cosine_band(%d) = %.7f, want %.7f (2 pi times the integral of P_l(z) z from 0 to 1: README, Going "
                  "further)",
                  l, got[l], oracle_band(l));
}

/* ---- the lab's pipeline on the shipped maps ------------------------------------------ */

/* The faces the lab starts from, as the judge makes them: the
 * environment through env_to_cube at 256, averaged down to n. */
static void env_faces(app_t *app, int n, float *faces) {
    env_image_t env = {0};
    cr_assert(env_load_for_lab(app, "env", 4096, &env), "%s", log_last_error());
    img_t big[6] = {{0}};
    cr_assert(env_to_cube(&env, 256, big));
    int k = 256 / n;
    for (int f = 0; f < 6; f++)
        for (int y = 0; y < n; y++)
            for (int x = 0; x < n; x++)
                for (int c = 0; c < 3; c++) {
                    double sum = 0;
                    for (int j = 0; j < k; j++)
                        for (int i = 0; i < k; i++) sum += img_px(&big[f], x * k + i, y * k + j)[c];
                    /* one box average, as the lab's 256 -> 64 (and 64 -> n) give */
                    faces[((size_t)(f * n + y) * n + x) * 3 + c] = (float)(sum / (k * k));
                }
    for (int f = 0; f < 6; f++) img_free(&big[f]);
    env_free(&env);
}

typedef struct pipeline_t {
    img_t map[6];
    float coeffs[SH_MAX_COEFFS][3];
} pipeline_t;

static void run_pipeline(app_t *app, pipeline_t *p) {
    wire_t in = {0}, out;
    judge_lab_request(app, &in);
    produce("pipeline", &in, 8.0, &out);
    for (int f = 0; f < 6; f++) {
        char name[8];
        snprintf(name, sizeof name, "face%d", f);
        judge_get_image(&out, name, 16, 16, &p->map[f]);
        cr_assert(p->map[f].channels >= 3, "the lab's process sent %s with %d channels, not RGB", name,
                  p->map[f].channels);
    }
    judge_get(&out, "coeffs", p->coeffs, sizeof p->coeffs);
    wire_free(&out);
}

static const char *const env_names[5] = {"courtyard", "sunrise", "interior", "studio", "night"};

/* Shipped map m through the lab's pipeline (input and map 16 x 16), and
 * the grader's own texels of the same environment at n x n. */
static void shipped(int m, int n, float *faces, pipeline_t *p, texels_t *t) {
    char set[32];
    snprintf(set, sizeof set, "env=%s", env_names[m]);
    const char *const sets[] = {set, "input=16", "map_size=16", NULL};
    app_t *app = judge_open(64, 64, NULL, sets);
    run_pipeline(app, p);
    env_faces(app, n, faces);
    make_texels(n, faces, NULL, NULL, t);
    app_close(app);
}

/* The brute-force map made by the lab with the student's code, against the
 * sum in double over the same input; neighbours across every face edge
 * close (the map is continuous). */
Test(pipeline, map_matches_brute_force_and_is_continuous) {
    for (int m = 0; m < 5; m += 2) {
        pipeline_t p;
        texels_t t;
        static float faces[6 * 16 * 16 * 3];
        shipped(m, 16, faces, &p, &t);
        double peak = 0;
        for (int f = 0; f < 6; f++)
            for (int y = 0; y < 16; y++)
                for (int x = 0; x < 16; x++) {
                    double d[3], want[3];
                    gl_face_dir(f, (x + 0.5) / 16, 1 - (y + 0.5) / 16, d);
                    normalize3(d);
                    oracle_irradiance(&t, d, want);
                    peak = fmax(peak, want[1]);
                    const float *g = img_px(&p.map[f], x, y);
                    for (int c = 0; c < 3; c++)
                        cr_assert(fabs(g[c] - want[c]) < 2e-3 * fmax(want[c], 1e-3) + 1e-5,
                                  "%s, the lab's irradiance map from your cube_texels() and irradiance_at(): face %d "
                                  "texel (%d, %d), channel %d, is %.5f; the sum over the 16 x 16 input gives %.5f",
                                  env_names[m], f, x, y, c, g[c], want[c]);
                }
        /* Across the edges of +X (face 0): its right column against +Z... any
         * two texels whose directions are within 1.5 texels are close. */
        for (int f = 0; f < 6; f++)
            for (int y = 0; y < 16; y++) {
                int x = y % 2 ? 0 : 15;
                double d[3];
                gl_face_dir(f, (x + 0.5) / 16, 1 - (y + 0.5) / 16, d);
                normalize3(d);
                double beyond[3] = {d[0], d[1], d[2]};
                /* a step of one texel across the edge: along the face's s axis */
                double s_axis[3], dd[3];
                gl_face_dir(f, 1.0, 0.5, s_axis), gl_face_dir(f, 0.0, 0.5, dd);
                for (int k = 0; k < 3; k++) beyond[k] += (x ? 1 : -1) * (s_axis[k] - dd[k]) / 16.0;
                normalize3(beyond);
                vec3 db = {(float)beyond[0], (float)beyond[1], (float)beyond[2]}, there;
                vec3 here = {img_px(&p.map[f], x, y)[0], img_px(&p.map[f], x, y)[1], img_px(&p.map[f], x, y)[2]};
                env_faces_lookup(p.map, db, there);
                /* The true change over that step, and what bilinear
                 * interpolation on the far face may add. */
                double e0[3], e1[3];
                oracle_irradiance(&t, d, e0), oracle_irradiance(&t, beyond, e1);
                cr_assert(fabs(here[1] - there[1]) < fabs(e0[1] - e1[1]) + 0.02 * peak,
                          "%s: the irradiance map jumps across the edge of face %d at row %d: %.4f against %.4f one "
                          "texel beyond, where the irradiance itself changes from %.4f to %.4f",
                          env_names[m], f, y, here[1], there[1], e0[1], e1[1]);
            }
        free_texels(&t);
        for (int f = 0; f < 6; f++) img_free(&p.map[f]);
    }
}

/* SH9 against the brute force on the five maps: the coefficients the lab
 * made with your code (its 64 x 64 faces) against the judge's projection,
 * and E9 within (3/32) * the integral of L of the true irradiance at every
 * texel of a 16 x 16 map. */
Test(pipeline, sh9_within_the_bound_on_real_maps) {
    for (int m = 0; m < 5; m++) {
        pipeline_t p;
        texels_t t;
        static float faces[6 * 64 * 64 * 3];
        shipped(m, 64, faces, &p, &t);
        double l[9][3] = {{0}}, power[3] = {0};
        for (int k = 0; k < t.count; k++) {
            double y[9];
            sh_basis_d(t.d[k], 3, y);
            for (int c = 0; c < 3; c++) {
                power[c] += t.l[k][c];
                for (int i = 0; i < 9; i++) l[i][c] += y[i] * t.l[k][c];
            }
        }
        for (int i = 0; i < 9; i++)
            for (int c = 0; c < 3; c++)
                cr_assert(fabs(p.coeffs[i][c] - l[i][c]) < 1e-3 * fabs(l[0][c]) + 1e-5,
                          "%s: the lab's coefficient %d (channel %d) from your cube_texels() and project_sh() is "
                          "%.5f; projecting the same 64 x 64 faces gives %.5f",
                          env_names[m], i, c, p.coeffs[i][c], l[i][c]);
        /* Your irradiance_sh9() of the lab's coefficients at every texel of
         * a 16 x 16 map, against the brute force over the 64 x 64 faces. */
        enum { MAP = 6 * 16 * 16 };
        static float normals[MAP][3], e9[MAP][3];
        for (int k = 0; k < MAP; k++) {
            double d[3];
            gl_face_dir(k / 256, ((k % 16) + 0.5) / 16, 1 - ((k / 16) % 16 + 0.5) / 16, d);
            normalize3(d);
            for (int c = 0; c < 3; c++) normals[k][c] = (float)d[c];
        }
        sh9_of((const float(*)[3])p.coeffs, (const float(*)[3])normals, MAP, e9);
        double worst = 0, sum = 0, peak = 0;
        for (int k = 0; k < MAP; k++) {
            double d[3] = {normals[k][0], normals[k][1], normals[k][2]}, e[3];
            oracle_irradiance(&t, d, e);
            for (int c = 0; c < 3; c++) {
                double err = isfinite(e9[k][c]) ? fabs(e9[k][c] - e[c]) : INFINITY;
                cr_assert(err <= 3.0 / 32.0 * power[c] + 2e-3 * fabs(l[0][c]),
                          "%s: E9 = %.5f from your irradiance_sh9() of the lab's coefficients at (%.3f, %.3f, %.3f), "
                          "channel %d, is %.5f from the brute force's %.5f: more than (3/32) * the integral of L = "
                          "%.5f, which no SH9 of this light can exceed",
                          env_names[m], e9[k][c], d[0], d[1], d[2], c, err, e[c], 3.0 / 32.0 * power[c]);
            }
            worst = fmax(worst, fabs(e9[k][1] - e[1])), sum += fabs(e9[k][1] - e[1]), peak = fmax(peak, e[1]);
        }
        int samples = MAP;
        cr_log_info("%s: SH9 against the brute force, green: mean %.2f%%, max %.2f%% of the peak", env_names[m],
                    100 * sum / samples / peak, 100 * worst / peak);
        free_texels(&t);
        for (int f = 0; f < 6; f++) img_free(&p.map[f]);
    }
}

/* ---- glossy ---------------------------------------------------------------------- */

static void phong_of(const texels_t *t, const float (*queries)[4], int n, float (*out)[3]) {
    wire_t in = {0}, res;
    add_texels(&in, t);
    wire_add(&in, "queries", WIRE_BYTES, queries, sizeof(float[4]) * (size_t)n);
    produce("phong", &in, 8.0, &res);
    get_vec3s(&res, n, out);
}

Test(glossy, lobe_is_normalised) {
    /* A constant environment stays constant through the lobe, at every
     * exponent the chain uses (the sharp ones over a finer cube). */
    static const float exponents[7] = {0, 1, 4, 16, 64, 256, 2.5f};
    for (int fine = 0; fine < 2; fine++) {
        texels_t t;
        make_texels(fine ? 64 : 32, NULL, constant_one, NULL, &t);
        enum { Q = 40 };
        float q[Q][4], out[Q][3];
        rng = 50u + (unsigned)fine;
        for (int k = 0; k < Q; k++) {
            double d[3];
            random_unit(d);
            for (int c = 0; c < 3; c++) q[k][c] = (float)d[c];
            q[k][3] = fine ? 256.0f : exponents[k % 7 == 5 ? 4 : k % 7];
        }
        phong_of(&t, (const float(*)[4])q, Q, out);
        for (int k = 0; k < Q; k++)
            for (int c = 0; c < 3; c++)
                cr_assert(fabs(out[k][c] - 1) < 0.01,
                          "L = 1 everywhere seen through the Phong lobe of exponent %g about (%.3f, %.3f, %.3f): %.5f, "
                          "want 1 (the lobe (s + 1) / (2 pi) max(0, r . w)^s integrates to 1: README, Glossy)",
                          q[k][3], q[k][0], q[k][1], q[k][2], out[k][c]);
        free_texels(&t);
    }
    /* A small bright patch: the lobe's shape, against the sum in double. */
    texels_t t;
    double s[3];
    patch_light(32, 200.0, &t, s);
    enum { P = 60 };
    float q[P][4], out[P][3];
    rng = 61u;
    for (int k = 0; k < P; k++) {
        double d[3];
        random_unit(d);
        for (int c = 0; c < 3; c++) d[c] = k < 30 ? s[c] + 0.3 * d[c] : d[c]; /* half near the light */
        normalize3(d);
        for (int c = 0; c < 3; c++) q[k][c] = (float)d[c];
        q[k][3] = exponents[k % 6];
    }
    phong_of(&t, (const float(*)[4])q, P, out);
    for (int k = 0; k < P; k++) {
        double r[3] = {q[k][0], q[k][1], q[k][2]}, want[3];
        oracle_phong(&t, r, q[k][3], want);
        for (int c = 0; c < 3; c++)
            cr_assert(fabs(out[k][c] - want[c]) < 1e-3 * fmax(want[c], 1.0),
                      "a small bright patch through the lobe of exponent %g about r with r . s = %.4f: %.5f, want %.5f "
                      "((s + 1) / (2 pi) times the sum of L dw max(0, r . w)^s)",
                      q[k][3], dot3(r, s), out[k][c], want[c]);
    }
    free_texels(&t);
}

static double oracle_level(double roughness) {
    double s = 2 / fmax(roughness * roughness, 1e-12) - 2;
    return fmin(fmax(5 - 0.5 * log2(fmax(s, 1e-12)), 0), 5);
}

Test(glossy, glsl_level_from_roughness) {
    enum { N = 101 };
    float in[N][4] = {{0}}, out[N][4], l[9][3] = {{0}};
    for (int k = 0; k < N; k++) in[k][0] = (float)k / (N - 1);
    run_probe(PROBE_GLOSSY_LEVEL, (const float(*)[4])in, N, (const float(*)[3])l, out);
    for (int k = 0; k < N; k++)
        cr_assert(fabs(out[k][0] - oracle_level(in[k][0])) < 2e-3,
                  "glossy_level(%.2f) = %.4f, want %.4f: the exponent 2 / r^2 - 2, and the level whose exponent is "
                  "4^(5 - k) (clamped to 0 .. 5: README, Glossy)",
                  in[k][0], out[k][0], oracle_level(in[k][0]));
}

/* ---- rendered ---------------------------------------------------------------------- */

#define RENDER_PX 128

static void look_at(const vec3 eye, const vec3 target, float fov, mat4 view_proj) {
    mat4 view, proj;
    glm_lookat((float *)eye, (float *)target, (vec3){0, 1, 0}, view);
    glm_perspective(glm_rad(fov), 1.0f, 0.05f, 50.0f, proj);
    glm_mat4_mul(proj, view, view_proj);
}

/* The objects as the producer renders them, seen from `eye` towards
 * `target`: `output`, looking up the cubes (CUBE_*), with the coefficients
 * l when not NULL. */
static void render_inputs(const char *const *sets, const vec3 eye, const vec3 target, int output, int irradiance,
                          int glossy, const float (*l)[3], int coeffs, wire_t *in) {
    app_t *app = judge_open(RENDER_PX, RENDER_PX, NULL, sets);
    judge_lab_request(app, in);
    mat4 vp;
    look_at(eye, target, 30.0f, vp);
    judge_add_view(in, vp, eye, RENDER_PX, RENDER_PX);
    wire_add(in, "output", WIRE_BYTES, &output, sizeof output);
    wire_add(in, "irradiance", WIRE_BYTES, &irradiance, sizeof irradiance);
    wire_add(in, "glossy", WIRE_BYTES, &glossy, sizeof glossy);
    if (l) wire_add(in, "coeffs", WIRE_BYTES, l, sizeof(float[3]) * (size_t)coeffs);
    app_close(app);
}

static void render_image(const wire_t *out, img_t *img) {
    judge_get_image(out, "image", RENDER_PX, RENDER_PX, img);
    cr_assert(img->channels == 4, "the lab's process sent an image of %d channels, not RGBA", img->channels);
}

static void render(const char *const *sets, const vec3 eye, const vec3 target, int output, int irradiance, int glossy,
                   const float (*l)[3], int coeffs, img_t *img) {
    wire_t in = {0}, out;
    render_inputs(sets, eye, target, output, irradiance, glossy, l, coeffs, &in);
    produce("objects", &in, 10.0, &out); /* frees in */
    render_image(&out, img);
    wire_free(&out);
}

/* render() for n settings that differ only in what the lab reads as it
 * draws (the producer keeps the lab open between them), in one run. */
static void render_series(const char *const *const *sets, int n, const vec3 eye, const vec3 target, int output,
                          int irradiance, int glossy, img_t *imgs) {
    wire_t in[4] = {{0}}, out[4];
    cr_assert(n <= 4);
    for (int k = 0; k < n; k++) render_inputs(sets[k], eye, target, output, irradiance, glossy, NULL, 0, &in[k]);
    judge_produce_series("objects", in, n, 10.0, out);
    for (int k = 0; k < n; k++) render_image(&out[k], &imgs[k]), wire_free(&in[k]), wire_free(&out[k]);
}

/* Sphere k of the row: where the ray through pixel (x, y) meets it (its
 * outward normal and the unit direction from the eye), false when it
 * misses or only grazes it (1.5 pixels from the outline). */
static bool sphere_pixel(int k, const vec3 eye, const vec3 target, int x, int y, double n[3], double v[3]) {
    mat4 vp, inv;
    look_at(eye, target, 30.0f, vp);
    glm_mat4_inv(vp, inv);
    vec3 far;
    rt_unproject(inv, x, y, 1.0f, RENDER_PX, RENDER_PX, far);
    double d[3], c[3] = {LAB11_SPHERE_GAP * (k - 0.5 * (LAB11_SPHERES - 1)), 0, 0}, oc[3];
    for (int i = 0; i < 3; i++) d[i] = far[i] - eye[i];
    normalize3(d);
    for (int i = 0; i < 3; i++) oc[i] = eye[i] - c[i];
    double R = LAB11_SPHERE_RADIUS, b = dot3(oc, d), disc = b * b - (dot3(oc, oc) - R * R);
    if (disc <= 0) return false;
    double t = -b - sqrt(disc), margin = sqrt(disc) / R; /* the sine of the angle to the outline, roughly */
    if (margin < 0.15) return false;
    for (int i = 0; i < 3; i++) n[i] = (eye[i] + t * d[i] - c[i]) / R, v[i] = d[i];
    return true;
}

/* Per-pixel check over sphere k: expect(n, v) the value, tol its tolerance;
 * at most 2% of the pixels may miss. */
typedef void (*pixel_fn)(const double n[3], const double v[3], const void *user, double want[3]);
static void check_sphere(const char *what, const img_t *img, int k, const vec3 eye, const vec3 target, pixel_fn expect,
                         const void *user, double tol, const char *hint) {
    int counted = 0, wrong = 0, wx = 0, wy = 0, ratio_n = 0;
    double worst = -1, wv[3] = {0}, gv[3] = {0}, ratio_sum = 0;
    for (int y = 0; y < RENDER_PX; y++)
        for (int x = 0; x < RENDER_PX; x++) {
            double n[3], v[3], want[3];
            if (!sphere_pixel(k, eye, target, x, y, n, v)) continue;
            expect(n, v, user, want);
            const float *g = img_px(img, x, y);
            double err = g[3] < 0.5f ? 1e9 : 0;
            for (int c = 0; c < 3; c++) err = fmax(err, isfinite(g[c]) ? fabs(g[c] - want[c]) : 1e9);
            counted++;
            if (want[1] > 0.02 && isfinite(g[1])) ratio_sum += g[1] / want[1], ratio_n++;
            if (err > tol) wrong++;
            if (err > worst) {
                worst = err, wx = x, wy = y;
                for (int c = 0; c < 3; c++) wv[c] = want[c], gv[c] = g[c];
            }
        }
    cr_assert(counted > 300, "test setup: the sphere covers %d pixels", counted);
    /* A whole factor of pi off is the usual slip between E and E / pi: say so. */
    double ratio = ratio_n > 0 ? ratio_sum / ratio_n : 0;
    const char *pi_note =
        fabs(ratio - PI_D) < 0.03 * PI_D ? " The rendered values are pi times the expected: E where E / pi belongs?"
        : fabs(ratio - 1 / PI_D) < 0.03 / PI_D
            ? " The rendered values are 1 / pi of the expected: E / pi where E belongs, or divided twice?"
            : "";
    cr_assert(wrong <= 0.02 * counted,
              "%s: %d of the sphere's %d pixels differ by more than %.3g; worst at (%d, %d): expected (%.4f, %.4f, "
              "%.4f), rendered (%.4f, %.4f, %.4f).%s %s",
              what, wrong, counted, tol, wx, wy, wv[0], wv[1], wv[2], gv[0], gv[1], gv[2], pi_note, hint);
}

static const vec3 white_eye = {-2.2f, 0.6f, 2.4f}, white_target = {-2.2f, 0.0f, 0.0f};
static const vec3 silver_eye = {1.1f, 0.6f, 2.4f}, silver_target = {1.1f, 0.0f, 0.0f};

/* The direction cube's colour times the albedo over pi: what a matte
 * surface shows when the irradiance map is the direction cube. */
static void expect_normal_colour(const double n[3], const double v[3], const void *user, double want[3]) {
    (void)v;
    const float *albedo = user;
    for (int c = 0; c < 3; c++) want[c] = albedo[c] * (0.5 + 0.5 * n[c]) / PI_D;
}

Test(render, irradiance_looked_up_by_normal) {
    const char *const sets[] = {"object=spheres", "method=map", "spin=0", "yaw=0", NULL};
    img_t img = {0};
    render(sets, white_eye, white_target, OUT_RADIANCE, CUBE_DIRECTION, CUBE_DIRECTION, NULL, 0, &img);
    check_sphere("the white sphere, method map, the direction cube as its irradiance map", &img, 0, white_eye,
                 white_target, expect_normal_colour, lab11_sphere_albedo[0], 0.004,
                 "irradiance() looks the map up by the world normal; diffuse() is albedo times E over pi (README, "
                 "Looking it up)");
    img_free(&img);
    /* Turned: a sphere looks the same, so the normal's colour must not turn either. */
    const char *const turned[] = {"object=spheres", "method=map", "spin=0", "yaw=70", NULL};
    render(turned, white_eye, white_target, OUT_RADIANCE, CUBE_DIRECTION, CUBE_DIRECTION, NULL, 0, &img);
    check_sphere("the white sphere turned 70 degrees", &img, 0, white_eye, white_target, expect_normal_colour,
                 lab11_sphere_albedo[0], 0.004,
                 "the irradiance depends on the world normal only: a turned object looks the map up at its turned "
                 "normals");
    img_free(&img);
}

typedef struct sh_expect_t {
    double l[9][3];
    const float *albedo;
} sh_expect_t;
static void expect_sh9(const double n[3], const double v[3], const void *user, double want[3]) {
    (void)v;
    const sh_expect_t *u = user;
    double e[3];
    oracle_e9(u->l, n, e);
    for (int c = 0; c < 3; c++) want[c] = u->albedo[c] * e[c] / PI_D;
}

Test(render, sh9_shading_matches) {
    const char *const sets[] = {"object=spheres", "method=sh9", "spin=0", NULL};
    float l[9][3];
    sh_expect_t u = {.albedo = lab11_sphere_albedo[0]};
    rng = 91u;
    for (int k = 0; k < 9; k++)
        for (int c = 0; c < 3; c++) l[k][c] = (float)(k == 0 ? 3.0 + rnd() : rnd() - 0.5), u.l[k][c] = l[k][c];
    img_t img = {0};
    render(sets, white_eye, white_target, OUT_RADIANCE, CUBE_DIRECTION, CUBE_DIRECTION, (const float(*)[3])l, 9, &img);
    check_sphere("the white sphere, method sh9, the judge's coefficients", &img, 0, white_eye, white_target, expect_sh9,
                 &u, 0.003,
                 "irradiance() with METHOD_SH9: your irradiance_sh9() of u_sh at the world normal; diffuse(): albedo "
                 "E / pi");
    img_free(&img);
}

/* The glossy silver sphere (the fourth) with the direction cube as its
 * chain: the tint times the mirror direction's colour. */
static void expect_mirror(const double n[3], const double v[3], const void *user, double want[3]) {
    const float *tint = user;
    double r[3], d = dot3(v, n);
    for (int c = 0; c < 3; c++) r[c] = v[c] - 2 * d * n[c];
    for (int c = 0; c < 3; c++) want[c] = tint[c] * (0.5 + 0.5 * r[c]);
}
static void expect_level(const double n[3], const double v[3], const void *user, double want[3]) {
    (void)n, (void)v;
    const double *level_tint = user; /* level, then the tint */
    for (int c = 0; c < 3; c++) want[c] = level_tint[1 + c] * level_tint[0] / 5.0;
}

Test(render, glossy_reflection_lookup) {
    const char *const sets[] = {"object=spheres", "roughness=0", "spin=0", NULL};
    img_t img = {0};
    render(sets, silver_eye, silver_target, OUT_RADIANCE, CUBE_DIRECTION, CUBE_DIRECTION, NULL, 0, &img);
    check_sphere("the silver sphere at roughness 0, the direction cube as its chain", &img, 3, silver_eye,
                 silver_target, expect_mirror, lab11_sphere_albedo[3], 0.01,
                 "glossy(): the tint times the chain at the mirror direction of v about n, reflect(-v, n) (README, "
                 "Glossy)");
    img_free(&img);
    static const double values[3] = {0.1, 0.3, 0.55};
    static const char *const s0[] = {"object=spheres", "roughness=0.1", "spin=0", NULL};
    static const char *const s1[] = {"object=spheres", "roughness=0.3", "spin=0", NULL};
    static const char *const s2[] = {"object=spheres", "roughness=0.55", "spin=0", NULL};
    const char *const *const rough_sets[3] = {s0, s1, s2};
    img_t rough[3];
    render_series(rough_sets, 3, silver_eye, silver_target, OUT_RADIANCE, CUBE_DIRECTION, CUBE_LEVELS, rough);
    for (int k = 0; k < 3; k++) {
        img = rough[k];
        double u[4] = {oracle_level(values[k]), lab11_sphere_albedo[3][0], lab11_sphere_albedo[3][1],
                       lab11_sphere_albedo[3][2]};
        char what[96];
        snprintf(what, sizeof what, "the silver sphere at %s, a chain whose level k is k / 5", rough_sets[k][1]);
        check_sphere(what, &img, 3, silver_eye, silver_target, expect_level, u, 0.004,
                     "glossy(): the chain looked up at glossy_level(roughness), between levels linearly (textureLod)");
        img_free(&img);
    }
}

/* Going further, rendered: the lab's `sh` method with five bands and the
 * judge's 25 coefficients: the white sphere shows albedo times the sum of
 * A_l L_lm Y_lm(n) over pi, A_l from the integral. */
typedef struct bands_expect_t {
    double l[SH_MAX_COEFFS][3];
    const float *albedo;
} bands_expect_t;
static void expect_bands(const double n[3], const double v[3], const void *user, double want[3]) {
    (void)v;
    const bands_expect_t *u = user;
    double y[SH_MAX_COEFFS];
    sh_basis_d(n, SH_MAX_BANDS, y);
    for (int c = 0; c < 3; c++) {
        want[c] = 0;
        for (int k = 0; k < SH_MAX_COEFFS; k++) want[c] += oracle_band((int)floor(sqrt(k + 0.5))) * u->l[k][c] * y[k];
        want[c] *= u->albedo[c] / PI_D;
    }
}

Test(sh, five_bands_rendered) {
    const char *const sets[] = {"object=spheres", "method=sh", "bands=5", "window=0", "spin=0", NULL};
    float l[SH_MAX_COEFFS][3];
    bands_expect_t u = {.albedo = lab11_sphere_albedo[0]};
    rng = 93u;
    for (int k = 0; k < SH_MAX_COEFFS; k++)
        for (int c = 0; c < 3; c++) l[k][c] = (float)(k == 0 ? 3.0 + rnd() : rnd() - 0.5), u.l[k][c] = l[k][c];
    img_t img = {0};
    render(sets, white_eye, white_target, OUT_RADIANCE, CUBE_DIRECTION, CUBE_DIRECTION, (const float(*)[3])l,
           SH_MAX_COEFFS, &img);
    check_sphere("the white sphere, method sh with 5 bands, the judge's 25 coefficients", &img, 0, white_eye,
                 white_target, expect_bands, &u, 0.004,
                 "irradiance() with METHOD_SH: the kit's irradiance_bands(n), which your cosine_band() builds");
    img_free(&img);
}
