/* Lab 04 — graded tests: split distances against the formula, cascade
 * fitting (containment, stabilisation), the aliasing measure of cascades and
 * LiSPSM against the uniform map at equal total texels, and the shadow mask
 * of every method against the ray-cast truth. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <criterion/criterion.h>

#include "cases.h"
#include "judge.h"
#include "oracle.h"
#include "shadelab/rt.h"
#include "student.h"
#include "world.h"

Test(splits, practical_scheme) {
    split_case_t cases[4] = {
        {0.3f, 100.0f, 0.75f, 4}, {1.0f, 50.0f, 0.0f, 3}, {0.1f, 200.0f, 1.0f, 4}, {0.5f, 80.0f, 0.5f, 2}};
    wire_t in = {0}, out;
    wire_add(&in, "splits", WIRE_BYTES, cases, sizeof cases);
    judge_produce("splits", &in, &out);
    judge_get(&out, "splits", cases, sizeof cases);
    for (int k = 0; k < 4; k++) {
        float n = cases[k].n, f = cases[k].f, lambda = cases[k].lambda, *c = cases[k].c;
        int m = cases[k].m;
        for (int i = 0; i <= m; i++) {
            float t = (float)i / (float)m;
            float want = lambda * n * powf(f / n, t) + (1.0f - lambda) * (n + (f - n) * t);
            cr_expect(fabsf(c[i] - want) <= 1e-4f * want,
                      "split_distances(n=%g, f=%g, m=%d, lambda=%g): c[%d] = %g, expected %g (README, Background)", n,
                      f, m, lambda, i, c[i], want);
        }
    }
}

/* A frustum slice of a camera at the origin looking along -z, rotated. */
static void slice(float yaw_deg, float a, float b, vec3 out[8]) {
    float tx = 0.7f, ty = 0.45f, yaw = glm_rad(yaw_deg);
    for (int i = 0; i < 8; i++) {
        float d = i & 4 ? b : a;
        vec3 p = {(i & 1 ? tx : -tx) * d, 1.5f + (i & 2 ? ty : -ty) * d, -d};
        out[i][0] = cosf(yaw) * p[0] + sinf(yaw) * p[2];
        out[i][1] = p[1];
        out[i][2] = -sinf(yaw) * p[0] + cosf(yaw) * p[2];
    }
}

/* The student's fit_cascade() for each of n slices (corners and light set). */
static void fit(fit_case_t *fits, int n) {
    wire_t in = {0}, out;
    wire_add(&in, "fits", WIRE_BYTES, fits, sizeof(fit_case_t) * (size_t)n);
    judge_produce("fit", &in, &out);
    judge_get(&out, "fits", fits, sizeof(fit_case_t) * (size_t)n);
    wire_free(&in), wire_free(&out);
}

static void check_contains(const fit_case_t *fc, const char *what) {
    const vec3 *corners = fc->corners;
    const float *light = fc->light;
    mat4 vp;
    glm_mat4_mul((vec4 *)fc->proj, (vec4 *)fc->view, vp);
    for (int i = 0; i < 8; i++) {
        vec4 c;
        glm_mat4_mulv(vp, (vec4){corners[i][0], corners[i][1], corners[i][2], 1.0f}, c);
        for (int k = 0; k < 3; k++)
            cr_assert(fabsf(c[k] / c[3]) <= 1.0f + 1e-4f,
                      "%s: corner %d (%.2f, %.2f, %.2f) of the slice lands at NDC (%.3f, %.3f, %.3f): the cascade's "
                      "box must contain all eight corners",
                      what, i, corners[i][0], corners[i][1], corners[i][2], c[0] / c[3], c[1] / c[3], c[2] / c[3]);
    }
    /* Casters up to LAB04_CASTER_REACH towards the light stay in range. */
    vec3 centre = {0};
    for (int i = 0; i < 8; i++) glm_vec3_muladds((float *)corners[i], 0.125f, centre);
    vec3 caster;
    glm_vec3_scale((float *)light, 0.95f * LAB04_CASTER_REACH, caster);
    glm_vec3_add(caster, centre, caster);
    vec4 c;
    glm_mat4_mulv(vp, (vec4){caster[0], caster[1], caster[2], 1.0f}, c);
    cr_expect(c[2] / c[3] >= -1.0f - 1e-4f,
              "%s: a caster %.0f units towards the light from the slice is clipped by the near plane (NDC z %.2f): "
              "reach LAB04_CASTER_REACH towards the light",
              what, 0.95f * LAB04_CASTER_REACH, c[2] / c[3]);
}

Test(cascades, contain_their_slice) {
    vec3 light;
    light_direction(120.0f, 35.0f, light);
    const float ranges[][2] = {{0.3f, 2.0f}, {2.0f, 9.0f}, {9.0f, 30.0f}, {30.0f, 100.0f}};
    fit_case_t fits[8] = {0};
    for (int s = 0; s < 2; s++)
        for (int k = 0; k < 4; k++) {
            fit_case_t *fc = &fits[4 * s + k];
            slice(17.0f * (float)k, ranges[k][0], ranges[k][1], fc->corners);
            glm_vec3_copy(light, fc->light);
            fc->resolution = 1024, fc->stabilize = s;
        }
    fit(fits, 8);
    for (int s = 0; s < 2; s++)
        for (int k = 0; k < 4; k++) {
            char what[96];
            snprintf(what, sizeof what, "slice %.1f..%.0f%s", ranges[k][0], ranges[k][1], s ? " (stabilised)" : "");
            check_contains(&fits[4 * s + k], what);
        }
}

/* The world origin's texel coordinate in a cascade's map. */
static void origin_texel(const fit_case_t *fc, float out[2], float *scale) {
    mat4 vp;
    glm_mat4_mul((vec4 *)fc->proj, (vec4 *)fc->view, vp);
    out[0] = (vp[3][0] + 1.0f) * 0.5f * 1024.0f;
    out[1] = (vp[3][1] + 1.0f) * 0.5f * 1024.0f;
    *scale = fc->proj[0][0];
}

Test(cascades, stabilised_grid_stays_fixed) {
    vec3 light;
    light_direction(120.0f, 35.0f, light);
    /* The slice, then moved by a fraction of a texel and turned a little. */
    fit_case_t fits[6] = {0};
    for (int k = 0; k < 6; k++) {
        fit_case_t *fc = &fits[k];
        glm_vec3_copy(light, fc->light);
        fc->resolution = 1024, fc->stabilize = 1;
        if (k == 0) {
            slice(10.0f, 9.0f, 30.0f, fc->corners);
            continue;
        }
        float dx = 0.013f * (float)k, turn = 0.2f * (float)(k - 1);
        slice(10.0f + turn, 9.0f, 30.0f, fc->corners);
        for (int i = 0; i < 8; i++) fc->corners[i][0] += dx, fc->corners[i][2] -= 0.5f * dx;
    }
    fit(fits, 6);
    float t0[2], s0, t1[2], s1;
    origin_texel(&fits[0], t0, &s0);
    for (int k = 0; k < 5; k++) {
        float dx = 0.013f * (float)(k + 1), turn = 0.2f * (float)k;
        origin_texel(&fits[k + 1], t1, &s1);
        float fx = t1[0] - t0[0] - roundf(t1[0] - t0[0]), fy = t1[1] - t0[1] - roundf(t1[1] - t0[1]);
        cr_expect(fabsf(s1 - s0) <= 1e-6f * fabsf(s0),
                  "stabilised cascade: turning the camera by %.1f° changed the box's size (x scale %g -> %g): size it "
                  "from the slice's bounding sphere",
                  turn, s0, s1);
        cr_expect(fabsf(fx) < 1e-2f && fabsf(fy) < 1e-2f,
                  "stabilised cascade: moving the camera by %.3f units shifted the texel grid by a fraction of a "
                  "texel (%.3f, %.3f): snap the box's position to whole texels in a light space that does not turn "
                  "with the camera",
                  dx, fx, fy);
    }
}

/* ---- aliasing ----------------------------------------------------------- */

typedef struct alias_t {
    double median, p95;
} alias_t;

static int cmp_float(const void *a, const void *b) {
    float x = *(const float *)a, y = *(const float *)b;
    return (x > y) - (x < y);
}

static alias_t measure(const char *method) {
    char m[64];
    snprintf(m, sizeof m, "method=%s", method);
    /* Tightly fitted cascades: stabilisation trades texels for stability. */
    app_t *app = judge_open(480, 270, "avenue", (const char *[]){m, "stabilize=off", NULL});
    img_t val = {0}, mask = {0}, depth = {0};
    judge_render(app, "shadow_mask", &mask, NULL, NULL);
    judge_render(app, "aliasing_value", &val, NULL, NULL);
    judge_depth(app, &depth);
    static float m_px[480 * 270];
    int n = 0;
    for (int y = 0; y < 270; y++)
        for (int x = 0; x < 480; x++) {
            float d = *img_px(&depth, x, y);
            if (d >= 1.0f || img_px(&mask, x, y)[0] < 0.5f) continue;
            vec3 p;
            rt_unproject(app_camera(app)->inv_view_proj, x, y, d, 480, 270, p);
            if (p[1] > 0.01f || p[2] < -60.0f) continue; /* lit ground within 60 units */
            m_px[n++] = powf(2.0f, img_px(&val, x, y)[0] * 16.0f - 8.0f);
        }
    cr_assert(n > 1000, "too few lit ground pixels (%d)", n);
    qsort(m_px, (size_t)n, sizeof(float), cmp_float);
    alias_t a = {m_px[n / 2], m_px[(int)(0.95 * n)]};
    img_free(&val);
    img_free(&mask);
    img_free(&depth);
    app_close(app);
    return a;
}

static void check_better(const char *method) {
    alias_t u = measure("uniform"), m = measure(method);
    cr_expect(m.median * 2.0 <= u.median && m.p95 * 2.0 <= u.p95,
              "%s at equal total texels: one texel covers %.2f pixels (median) / %.2f (95th percentile) of lit "
              "ground, the uniform map %.2f / %.2f; at least 2x smaller expected. Look at the aliasing view",
              method, m.median, m.p95, u.median, u.p95);
}

Test(aliasing, cascades_twice_better, .timeout = 90) { check_better("cascades"); }
Test(aliasing, lispsm_twice_better, .timeout = 90) { check_better("lispsm"); }

/* ---- shadows against ray casting ----------------------------------------- */

/* Whether the method is there at all: several cascades with their own
 * slices, and a warp with a perspective of its own — else its masks are the
 * uniform map's and earn nothing. */
static void check_in_use(const char *method) {
    char m[64];
    snprintf(m, sizeof m, "method=%s", method);
    app_t *app = judge_open(480, 270, "avenue", (const char *[]){m, NULL});
    wire_t in = {0}, out;
    judge_lab_request(app, &in);
    judge_produce("maps", &in, &out);
    maps_t maps;
    JUDGE_GET(&out, "maps", maps);
    bool cascades = !strcmp(method, "cascades") || !strcmp(method, "both");
    bool warp = !strcmp(method, "lispsm") || !strcmp(method, "both");
    if (cascades) {
        int distinct = maps.count > 0 && maps.split_far[0] < LAB04_FAR * 0.999f;
        for (int i = 1; i < maps.count && i < 4; i++) distinct += maps.split_far[i] > maps.split_far[i - 1] * 1.001f;
        cr_assert(distinct >= 3,
                  "%s: the light maps' slices end at %g, %g, %g, %g: the view range must be split into slices "
                  "(split_distances), each with a map of its own",
                  method, maps.split_far[0], maps.split_far[1], maps.split_far[2], maps.split_far[3]);
    }
    for (int i = 0; warp && i < maps.count && i < 4; i++) {
        const vec4 *vp = maps.view_proj[i];
        float persp = fabsf(vp[0][3]) + fabsf(vp[1][3]) + fabsf(vp[2][3]);
        cr_assert(persp > 1e-4f * fabsf(vp[3][3]),
                  "%s: light map %d is an orthographic projection (its fourth row is (0, 0, 0, w)): LiSPSM warps "
                  "it with a perspective of its own",
                  method, i);
    }
    wire_free(&in), wire_free(&out);
    app_close(app);
}

static void check_method(const char *method) {
    check_in_use(method);
    static const char *cases[] = {"custom", "behind", "facing", "parallel"};
    for (int k = 0; k < 4; k++) {
        char m[64], c[64], name[128];
        snprintf(m, sizeof m, "method=%s", method);
        snprintf(c, sizeof c, "light_case=%s", cases[k]);
        snprintf(name, sizeof name, "masks__%s_%s", method, cases[k]);
        app_t *app = judge_open(480, 270, "avenue", (const char *[]){m, c, NULL});
        oracle_light_t ol = {.directional = true};
        lab04_light(app_params(app), ol.dir_or_pos);
        mask_stats_t s = oracle_check_mask(app, ol, 3, 0.98, name);
        cr_expect(s.agreement >= 0.98,
                  "%s, light %s: the shadow mask agrees with the ray-cast truth on %.2f%% of %d pixels (need 98%%): "
                  "%d wrongly shadowed, %d wrongly lit. See %s_difference.png, and the overview view: does each "
                  "light frustum cover its slice?",
                  method, cases[k], 100.0 * s.agreement, s.compared, s.wrongly_shadowed, s.wrongly_lit, name);
        app_close(app);
    }
}

Test(masks, cascades, .timeout = 120) { check_method("cascades"); }
Test(masks, lispsm, .timeout = 120) { check_method("lispsm"); }
Test(masks, both, .timeout = 120) { check_method("both"); }
