/* Lab 01 — graded tests of shadow_coord() and shadow_lit() (shaders/shadow.glsl),
 * evaluated on the GPU at known points with known matrices and a known map. */
#include <math.h>
#include <string.h>

#include <criterion/criterion.h>

#include "judge.h"

/* A 2x2 shadow map, texel (i, j) = column i, row j counted from t = 0:
 * what each of the four stores. */
static const float map2x2[2][2] = {{0.3f, 0.45f}, {0.6f, 1.0f}}; /* [i][j] */

/* shadow_coord() and shadow_lit() at n points (at most 64), with the 2x2 map
 * above: out[i] = (coord, lit). */
static void run_points(const mat4 light_view_proj, float bias, const vec3 *points, int n, vec4 *out) {
    judge_probe_t p;
    judge_probe_begin(&p, "probe_shadow.frag");
    img_t map = {0};
    cr_assert(img_alloc(&map, 2, 2, 1));
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2; j++) map.data[(1 - j) * 2 + i] = map2x2[i][j]; /* img rows run top-down */
    judge_probe_texture(&p, "u_shadow_map", &map);
    img_free(&map);
    judge_probe_mat4(&p, "u_light_view_proj", (const float *)light_view_proj);
    judge_probe_float(&p, "u_bias", bias);
    judge_probe_vec(&p, "u_points", 3, (const float *)points, n);
    judge_probe_run(&p, n, out);
}

/* Expected shadow coordinate from the definition: B * M * p, divided by w. */
static void expected_coord(const mat4 m, const vec3 p, vec3 out) {
    vec4 c;
    glm_mat4_mulv((vec4 *)m, (vec4){p[0], p[1], p[2], 1.0f}, c);
    for (int k = 0; k < 3; k++) out[k] = c[k] / c[3] * 0.5f + 0.5f;
}

static void check_coords(const mat4 m, const char *what) {
    vec3 pts[8] = {{0, 0, 0}, {1, 0.5f, -1}, {-2, 1, 0.5f}, {0.5f, -0.5f, 2}, {2.5f, 1.5f, -2}, {-1, 2, -1}};
    vec4 got[8];
    run_points(m, 0.0f, pts, 6, got);
    for (int i = 0; i < 6; i++) {
        vec3 want;
        expected_coord(m, pts[i], want);
        bool ok = true; /* per component, so that a NaN cannot hide behind a max() */
        for (int k = 0; k < 3; k++) ok = ok && isfinite(got[i][k]) && fabsf(got[i][k] - want[k]) < 1e-4f;
        cr_expect(ok,
                  "%s: shadow_coord(%.1f, %.1f, %.1f) = (%.4f, %.4f, %.4f), expected (%.4f, %.4f, %.4f) — "
                  "shadow_coord() in shaders/shadow.glsl must give (s, t, d) as README, Background defines them",
                  what, pts[i][0], pts[i][1], pts[i][2], got[i][0], got[i][1], got[i][2], want[0], want[1], want[2]);
    }
}

Test(shadow_test, coords_orthographic, .timeout = 30) {
    mat4 view, proj, m;
    glm_lookat((vec3){4, 6, 3}, (vec3){0, 0, 0}, (vec3){0, 1, 0}, view);
    glm_ortho(-5, 5, -4, 4, 1, 20, proj);
    glm_mat4_mul(proj, view, m);
    check_coords(m, "orthographic light");
}

static void spot_matrix(mat4 m) {
    mat4 view, proj;
    glm_lookat((vec3){3, 7, 4}, (vec3){0, 0.5f, 0}, (vec3){0, 1, 0}, view);
    glm_perspective(glm_rad(70.0f), 1.0f, 0.5f, 30.0f, proj);
    glm_mat4_mul(proj, view, m);
}

Test(shadow_test, coords_perspective, .timeout = 30) {
    mat4 m;
    spot_matrix(m);
    check_coords(m, "perspective (spot) light");
}

/* A point of the comparison tests: where it lands in the map (s, t, depth),
 * what shadow_lit() must give, and why. */
typedef struct lit_case_t {
    float s, t, d, want;
    const char *why;
} lit_case_t;

/* The world point whose shadow coordinate under m is (s, t, d). */
static void point_at(const mat4 m, const lit_case_t *c, vec3 out) {
    mat4 inv;
    glm_mat4_inv((vec4 *)m, inv);
    vec4 w;
    glm_mat4_mulv(inv, (vec4){2 * c->s - 1, 2 * c->t - 1, 2 * c->d - 1, 1.0f}, w);
    for (int k = 0; k < 3; k++) out[k] = w[k] / w[3];
}

static int add(lit_case_t *cases, int n, float s, float t, float d, float want, const char *why) {
    cases[n] = (lit_case_t){s, t, d, want, why};
    return n + 1;
}

/* Runs the cases under m with the given bias; returns how many failed, with
 * the first failure described in `first`. */
static int run_cases(const mat4 m, float bias, const lit_case_t *cases, int n, char *first, size_t size) {
    vec3 pts[64];
    vec4 got[64];
    cr_assert(n <= 64);
    for (int i = 0; i < n; i++) point_at(m, &cases[i], pts[i]);
    run_points(m, bias, pts, n, got);
    int failed = 0;
    for (int i = 0; i < n; i++) {
        if (isfinite(got[i][3]) && fabsf(got[i][3] - cases[i].want) < 1e-3f) continue;
        if (!failed++)
            snprintf(first, size,
                     "shadow_lit() = %.2f at (s, t) = (%.2f, %.2f), depth %.4f, with u_bias = %g: expected %.0f (%s)",
                     got[i][3], cases[i].s, cases[i].t, cases[i].d, bias, cases[i].want, cases[i].why);
    }
    return failed;
}

/* The stored depth of texel (i, j) sits at its centre (0.25 + 0.5 i, 0.25 + 0.5 j). */
#define TEXEL(i, j) 0.25f + 0.5f * (i), 0.25f + 0.5f * (j)

Test(shadow_test, depth_comparison, .timeout = 30) {
    /* In front of and behind each stored depth, under an orthographic
     * (identity) matrix and under a perspective one: shadow_lit() must find
     * the point's texel and depth through shadow_coord()'s path too. */
    lit_case_t cases[32];
    int n = 0;
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2; j++) {
            float v = map2x2[i][j];
            n = add(cases, n, TEXEL(i, j), v - 0.1f, 1, "in front of the stored depth: lit");
            if (v < 1.0f) n = add(cases, n, TEXEL(i, j), v + 0.1f, 0, "behind the stored depth: shadow");
        }
    mat4 id = GLM_MAT4_IDENTITY_INIT, spot;
    spot_matrix(spot);
    char first[300];
    int failed = run_cases(id, 0.01f, cases, n, first, sizeof first);
    cr_expect(!failed, "%d of %d points wrong under an orthographic light; e.g. %s — a point is in shadow when its "
                       "depth is greater than the stored depth plus u_bias",
              failed, n, first);
    failed = run_cases(spot, 0.01f, cases, n, first, sizeof first);
    cr_expect(!failed, "%d of %d points wrong under a perspective (spot) light; e.g. %s — shadow_lit() must look up "
                       "the map at shadow_coord(world_pos), perspective divide included",
              failed, n, first);
}

Test(shadow_test, bias_is_u_bias, .timeout = 30) {
    /* The same points at several biases: only a comparison with u_bias
     * itself gets them all right. */
    const float biases[] = {0.0f, 0.002f, 0.01f, 0.03f};
    mat4 id = GLM_MAT4_IDENTITY_INIT;
    for (int b = 0; b < 4; b++) {
        float bias = biases[b];
        lit_case_t cases[16];
        int n = 0;
        for (int i = 0; i < 2; i++)
            for (int j = 0; j < 2; j++) {
                float v = map2x2[i][j];
                if (v >= 1.0f) continue;
                if (bias > 0) {
                    n = add(cases, n, TEXEL(i, j), v + 0.5f * bias, 1, "behind the stored depth by half the bias: lit");
                    n = add(cases, n, TEXEL(i, j), v + 1.5f * bias + 1e-3f, 0, "beyond the stored depth plus the bias");
                } else {
                    n = add(cases, n, TEXEL(i, j), v + 1e-3f, 0, "behind the stored depth, with no bias");
                    n = add(cases, n, TEXEL(i, j), v - 1e-3f, 1, "in front of the stored depth");
                }
            }
        char first[300];
        int failed = run_cases(id, bias, cases, n, first, sizeof first);
        cr_expect(!failed, "%d of %d points wrong with u_bias = %g; e.g. %s — shadow_lit() must compare with the "
                           "stored depth plus u_bias (the lab's bias parameter), not a constant of its own",
                  failed, n, bias, first);
    }
}

Test(shadow_test, outside_map_lit, .timeout = 30) {
    /* Just outside each edge of the map, where a lookup would clamp onto a
     * texel that stores a nearer depth, and beyond the far plane: all lit. */
    lit_case_t cases[16];
    int n = 0;
    n = add(cases, n, -0.2f, 0.25f, 0.8f, 1, "outside the map, s < 0");
    n = add(cases, n, 1.2f, 0.25f, 0.8f, 1, "outside the map, s > 1");
    n = add(cases, n, 0.25f, -0.2f, 0.8f, 1, "outside the map, t < 0");
    n = add(cases, n, 0.25f, 1.2f, 0.8f, 1, "outside the map, t > 1");
    n = add(cases, n, TEXEL(0, 0), 1.2f, 1, "beyond the light's far plane, depth > 1");
    n = add(cases, n, TEXEL(1, 0), 1.05f, 1, "beyond the light's far plane, depth > 1");
    /* The same points just inside the map are in shadow: what is lit must be
     * lit because it is outside, not because nothing ever is in shadow. */
    n = add(cases, n, 0.02f, 0.25f, 0.8f, 0, "just inside the map's edge s = 0, behind the stored depth: shadow");
    n = add(cases, n, 0.98f, 0.25f, 0.8f, 0, "just inside the map's edge s = 1, behind the stored depth: shadow");
    n = add(cases, n, 0.25f, 0.02f, 0.8f, 0, "just inside the map's edge t = 0, behind the stored depth: shadow");
    n = add(cases, n, 0.25f, 0.98f, 0.8f, 0, "just inside the map's edge t = 1, behind the stored depth: shadow");
    n = add(cases, n, TEXEL(0, 0), 0.99f, 0, "depth just below 1, behind the stored depth: shadow");
    mat4 id = GLM_MAT4_IDENTITY_INIT;
    char first[300];
    int failed = run_cases(id, 0.01f, cases, n, first, sizeof first);
    cr_expect(!failed, "%d of %d points at the map's edges are wrong; e.g. %s — in shadow_lit(), a point whose s, t "
                       "or depth is outside [0, 1] was never seen by the light's camera: count it as lit; inside, "
                       "compare as usual",
              failed, n, first);
}
