/* sh (the framework's part: basis, evaluation, rotation, windowing) and
 * task (the threaded job with its progress): the basis orthonormal under an
 * independent numerical integration and at REFERENCE's constants, the
 * quadrature exact, rotation against evaluation at the rotated direction,
 * the window's effect on ringing, every item of a job run exactly once. */
#include <math.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>

#include <criterion/criterion.h>

#include "shadelab/sh.h"
#include "shadelab/task.h"

static const double PI_D = 3.14159265358979323846;

static unsigned rng = 777u;
static float rnd(void) {
    rng = rng * 1664525u + 1013904223u;
    return (float)(rng >> 8) / 16777216.0f;
}
static void random_dir(vec3 d) {
    float z = 2.0f * rnd() - 1.0f, phi = 6.2831853f * rnd(), r = sqrtf(1.0f - z * z);
    d[0] = r * cosf(phi), d[1] = r * sinf(phi), d[2] = z;
}
static void random_rotation(mat3 r) {
    vec3 axis;
    random_dir(axis);
    mat4 m;
    glm_rotate_make(m, 6.2831853f * rnd(), axis);
    glm_mat4_pick3(m, r);
}
static void random_function(sh_rgb_t *f, int bands) {
    memset(f, 0, sizeof *f);
    f->bands = bands;
    for (int k = 0; k < bands * bands; k++)
        for (int c = 0; c < 3; c++) f->c[k][c] = 2.0f * rnd() - 1.0f;
}

/* Midpoint rule in (theta, phi), in double: independent of the kit's
 * quadrature, accurate to ~1e-5 for these polynomials. */
Test(sh, basis_is_orthonormal) {
    enum { NT = 300, NP = 600 };
    static double gram[SH_MAX_COEFFS][SH_MAX_COEFFS];
    memset(gram, 0, sizeof gram);
    for (int i = 0; i < NT; i++) {
        double t = (i + 0.5) * PI_D / NT, w = sin(t) * (PI_D / NT) * (2.0 * PI_D / NP);
        for (int j = 0; j < NP; j++) {
            double p = (j + 0.5) * 2.0 * PI_D / NP, d[3] = {sin(t) * cos(p), sin(t) * sin(p), cos(t)}, y[SH_MAX_COEFFS];
            sh_basis_d(d, SH_MAX_BANDS, y);
            for (int a = 0; a < SH_MAX_COEFFS; a++)
                for (int b = 0; b <= a; b++) gram[a][b] += w * y[a] * y[b];
        }
    }
    for (int a = 0; a < SH_MAX_COEFFS; a++)
        for (int b = 0; b <= a; b++)
            cr_expect(fabs(gram[a][b] - (a == b)) < 1e-4, "<Y%d, Y%d> = %.6f, want %d", a, b, gram[a][b], a == b);
}

Test(sh, basis_at_reference_constants) {
    float y[SH_MAX_COEFFS];
    sh_basis((vec3){0, 0, 1}, 3, y);
    cr_expect(fabsf(y[0] - 0.282095f) < 1e-6f && fabsf(y[2] - 0.488603f) < 1e-6f, "Y00, Y10 at +z");
    cr_expect(fabsf(y[6] - 2.0f * 0.315392f) < 1e-6f, "Y20(+z) = 0.315392 (3 - 1): %f", y[6]);
    float s = sqrtf(0.5f);
    sh_basis((vec3){s, s, 0}, 3, y);
    cr_expect(fabsf(y[1] - 0.488603f * s) < 1e-6f && fabsf(y[3] - 0.488603f * s) < 1e-6f, "Y1-1 = c y, Y11 = c x");
    cr_expect(fabsf(y[4] - 1.092548f * 0.5f) < 1e-6f, "Y2-2 = 1.092548 xy: %f", y[4]);
    cr_expect(fabsf(y[8]) < 1e-6f && fabsf(y[6] + 0.315392f) < 1e-6f, "Y22 = 0 and Y20 = -0.315392 on the diagonal");
    float f[5];
    sh_basis((vec3){0, 1, 0}, 1, f);
    cr_expect(fabsf(f[0] - 0.282095f) < 1e-6f, "one band writes Y00 alone");
}

Test(sh, quadrature_integrates_band4_products_exactly) {
    double total = 0.0;
    static double gram[SH_MAX_COEFFS][SH_MAX_COEFFS];
    memset(gram, 0, sizeof gram);
    for (int k = 0; k < SH_QUADRATURE; k++) {
        vec3 d;
        float w, y[SH_MAX_COEFFS];
        sh_quadrature_node(k, d, &w);
        cr_expect(fabsf(glm_vec3_norm(d) - 1.0f) < 1e-6f);
        total += w;
        sh_basis(d, SH_MAX_BANDS, y);
        for (int a = 0; a < SH_MAX_COEFFS; a++)
            for (int b = 0; b < SH_MAX_COEFFS; b++) gram[a][b] += (double)w * y[a] * y[b];
    }
    cr_expect(fabs(total - 4.0 * PI_D) < 1e-5, "the weights sum to 4 pi: %f", total);
    for (int a = 0; a < SH_MAX_COEFFS; a++)
        for (int b = 0; b < SH_MAX_COEFFS; b++)
            cr_expect(fabs(gram[a][b] - (a == b)) < 2e-5, "quadrature <Y%d, Y%d> = %.7f", a, b, gram[a][b]);
}

Test(sh, rotation_moves_the_function) {
    for (int trial = 0; trial < 20; trial++) {
        sh_rgb_t f, g;
        mat3 r;
        random_function(&f, 1 + trial % SH_MAX_BANDS);
        random_rotation(r);
        sh_rotate(&f, r, &g);
        cr_expect_eq(g.bands, f.bands);
        for (int k = 0; k < 10; k++) {
            vec3 d, rd, a, b;
            random_dir(d);
            glm_mat3_mulv(r, d, rd);
            sh_eval(&f, d, a);
            sh_eval(&g, rd, b);
            for (int c = 0; c < 3; c++)
                cr_expect(fabsf(a[c] - b[c]) < 2e-4f, "bands %d: f(d) = %f but rotated f(R d) = %f", f.bands, a[c],
                          b[c]);
        }
        /* Each band keeps its energy: rotation mixes only within a band. */
        for (int l = 0; l < f.bands; l++) {
            double ef = 0, eg = 0;
            for (int m = -l; m <= l; m++)
                ef += f.c[SH_INDEX(l, m)][0] * f.c[SH_INDEX(l, m)][0],
                    eg += g.c[SH_INDEX(l, m)][0] * g.c[SH_INDEX(l, m)][0];
            cr_expect(fabs(ef - eg) < 1e-4 * (1 + ef), "band %d's energy %f became %f", l, ef, eg);
        }
    }
}

Test(sh, rotations_compose_and_identity_keeps) {
    sh_rgb_t f, a, b, c;
    mat3 r1, r2, r21, id = GLM_MAT3_IDENTITY_INIT;
    random_function(&f, 5);
    random_rotation(r1);
    random_rotation(r2);
    glm_mat3_mul(r2, r1, r21);
    sh_rotate(&f, r1, &a);
    sh_rotate(&a, r2, &b);
    sh_rotate(&f, r21, &c);
    for (int k = 0; k < 25; k++)
        for (int ch = 0; ch < 3; ch++) cr_expect(fabsf(b.c[k][ch] - c.c[k][ch]) < 2e-4f, "coefficient %d", k);
    sh_rotate(&f, id, &a);
    for (int k = 0; k < 25; k++) cr_expect(fabsf(a.c[k][1] - f.c[k][1]) < 1e-5f, "identity, coefficient %d", k);
    /* In place, as documented. */
    a = f;
    sh_rotate(&a, r1, &a);
    sh_rotate(&f, r1, &b);
    cr_expect(memcmp(&a, &b, sizeof a) == 0, "in place gives the same");
}

/* A delta light at +z (coefficients Y_lm(+z)) rings: its 5-band sum dips
 * below zero away from the light; the Hann window shrinks the dip and keeps
 * band 0. */
Test(sh, hann_window_reduces_ringing) {
    sh_rgb_t f = {.bands = 5};
    float y[SH_MAX_COEFFS];
    sh_basis((vec3){0, 0, 1}, 5, y);
    for (int k = 0; k < 25; k++) f.c[k][0] = f.c[k][1] = f.c[k][2] = y[k];
    sh_rgb_t w = f;
    sh_window_hann(&w, 6);
    float min_f = 1e9f, min_w = 1e9f;
    for (int i = 0; i <= 180; i++) {
        float t = (float)i * 3.14159265f / 180.0f;
        vec3 d = {sinf(t), 0, cosf(t)}, a, b;
        sh_eval(&f, d, a);
        sh_eval(&w, d, b);
        min_f = fminf(min_f, a[0]), min_w = fminf(min_w, b[0]);
    }
    cr_expect(min_f < -0.1f, "the unwindowed delta rings: minimum %f", min_f);
    cr_expect(fabsf(min_w) < 0.5f * fabsf(min_f), "windowing halves the ringing at least: %f against %f", min_w, min_f);
    cr_expect_float_eq(w.c[0][0], f.c[0][0], 1e-7f, "band 0 is kept");
    sh_rgb_t one = f;
    sh_window_hann(&one, 1);
    for (int k = 1; k < 25; k++) cr_expect(one.c[k][0] == 0.0f, "width 1 keeps band 0 alone");
}

Test(sh, texels_allocate_zeroed) {
    sh_texels_t t;
    cr_assert(sh_texels_alloc(&t, 100));
    cr_expect(t.count == 100 && t.x[99] == 0.0f && t.b[0] == 0.0f);
    sh_texels_free(&t);
    cr_expect(t.count == 0 && t.x == NULL);
    cr_expect(!sh_texels_alloc(&t, 0), "no texels is refused");
    sh_texels_free(&t); /* freeing a zero one is a no-op */
}

typedef struct visits_t {
    atomic_int *count;
} visits_t;
static void visit(void *user, int begin, int end) {
    visits_t *v = user;
    for (int i = begin; i < end; i++) atomic_fetch_add(&v->count[i], 1);
}
static float last_done = -1.0f;
static int progress_calls;
static void on_progress(void *user, const char *label, float done) {
    (void)user;
    cr_expect_str_eq(label, "visits");
    cr_expect(done >= last_done - 1e-6f && done <= 1.0f, "progress never goes back: %f after %f", done, last_done);
    last_done = done;
    progress_calls++;
}

Test(task, every_item_runs_once) {
    enum { N = 100000 };
    atomic_int *count = calloc(N, sizeof *count);
    visits_t v = {count};
    for (int threads = 1; threads <= 4; threads += 3) {
        memset(count, 0, N * sizeof *count);
        last_done = -1.0f, progress_calls = 0;
        double seconds = -1;
        int used = 0;
        cr_assert(task_run(&(task_desc_t){.label = "visits",
                                          .count = N,
                                          .fn = visit,
                                          .user = &v,
                                          .threads = threads,
                                          .quiet = true,
                                          .progress = on_progress},
                           &seconds, &used));
        int wrong = -1;
        for (int i = 0; i < N && wrong < 0; i++)
            if (count[i] != 1) wrong = i;
        cr_expect(wrong < 0, "item %d ran %d times with %d threads", wrong, wrong < 0 ? 1 : count[wrong], threads);
        cr_expect_eq(used, threads);
        cr_expect(seconds >= 0.0);
        cr_expect(progress_calls >= 1 && last_done == 1.0f, "the callback ends at 1");
    }
    free(count);
    cr_expect(task_run(&(task_desc_t){.count = 0, .fn = visit, .quiet = true}, NULL, NULL), "an empty job is done");
    cr_expect_eq(task_threads(3), 3);
    cr_expect(task_threads(0) >= 1);
    cr_expect_eq(task_threads(1000), TASK_MAX_THREADS);
}
