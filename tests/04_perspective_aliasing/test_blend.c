/* Lab 04 — going further, graded: blending between cascades. The student's
 * cascade_blend() (shaders/cascade_blend.glsl) probed at many depths against
 * the closed form, compared as the weight each cascade gets (so that a depth
 * exactly on a split may be named either way when the weights agree); its
 * continuity across every split; and the lab's blend_value view against the
 * same closed form at every pixel of the avenue. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <criterion/criterion.h>

#include "cases.h"
#include "judge.h"
#include "oracle.h"
#include "shadelab/rt.h"
#include "world.h"

/* The closed form (README, Going further): the weight of each of the four
 * cascades at view depth d. The slice holding d is the first k < count - 1
 * with d <= b_k; its band is the last `band` fraction of its length. */
static void want_weights(double d, double near, const float split[4], int count, double band, double e[4]) {
    memset(e, 0, 4 * sizeof *e);
    int i = 0;
    while (i < count - 1 && d > split[i]) i++;
    double w = 0.0;
    if (i < count - 1 && band > 0.0) {
        double a = i ? split[i - 1] : near, b = split[i], width = band * (b - a);
        if (width > 0.0) w = fmin(fmax((d - (b - width)) / width, 0.0), 1.0);
    }
    e[i] += 1.0 - w;
    if (w > 0.0) e[i + 1] += w;
}

/* What the student's vec2(i, w) says, as weights of the four cascades; false
 * (and why) when it is not a cascade index and a weight in [0, 1]. A weight
 * for a cascade past the last one is kept apart, in *past. */
static bool got_weights(const float r[4], int count, double e[4], double *past, char *why, size_t size) {
    memset(e, 0, 4 * sizeof *e);
    *past = 0.0;
    if (!isfinite(r[0]) || !isfinite(r[1]) || fabsf(r[0]) > 1e6f)
        return snprintf(why, size, "not a cascade and a weight"), false;
    long i = lroundf(r[0]);
    if (fabsf(r[0] - (float)i) > 1e-3f || i < 0 || i >= count)
        return snprintf(why, size, "i = %g is not a cascade 0..%d", r[0], count - 1), false;
    if (r[1] < -1e-4f || r[1] > 1.0f + 1e-4f) return snprintf(why, size, "w = %g is not in [0, 1]", r[1]), false;
    double w = fmin(fmax(r[1], 0.0), 1.0);
    e[i] += 1.0 - w;
    if (i + 1 < count)
        e[i + 1] += w;
    else
        *past = w;
    return true;
}

static double weights_diff(const double a[4], const double b[4]) {
    double m = 0.0;
    for (int k = 0; k < 4; k++) m = fmax(m, fabs(a[k] - b[k]));
    return m;
}

static void weights_text(const double e[4], int count, char *out, size_t size) {
    int n = snprintf(out, size, "(");
    for (int k = 0; k < count && n < (int)size; k++)
        n += snprintf(out + n, size - (size_t)n, k ? ", %.3f" : "%.3f", e[k]);
    if (n < (int)size) snprintf(out + n, size - (size_t)n, ")");
}

typedef struct blend_config_t {
    const char *name;
    float near, split[4];
    int count;
    float band;
} blend_config_t;

enum { MAX_CONFIGS = 8, MAX_DEPTHS = 4096 };

/* The depths to ask about: spread over the whole range (before near and past
 * the last split too), and dense around every split and across every band;
 * around[k] holds where the depths just before and just after split k are. */
static int depths_for(const blend_config_t *c, float *d, int around[4][2]) {
    int n = 0;
    float lo = 0.5f * c->near, hi = 1.15f * c->split[c->count - 1];
    for (int k = 0; k < 320; k++) d[n++] = lo + (hi - lo) * (float)k / 319.0f;
    d[n++] = 0.0f, d[n++] = c->near;
    static const float eps[4] = {1e-6f, 1e-5f, 1e-4f, 1e-3f};
    for (int k = 0; k < c->count; k++) {
        float a = k ? c->split[k - 1] : c->near, b = c->split[k], s = b - c->band * (b - a);
        d[n++] = b;
        around[k][0] = n, around[k][1] = n + 1;
        for (int e = 0; e < 4; e++) d[n++] = b * (1.0f - eps[e]), d[n++] = b * (1.0f + eps[e]);
        /* Across the band, and as much again before it (where w must be 0). */
        float width = fmaxf(b - s, 0.02f * (b - a));
        for (int t = 0; t <= 40; t++) d[n++] = b - 2.0f * width + width * (float)t / 20.0f;
    }
    return n;
}

/* The student's cascade_blend() at n depths, depth i with configuration
 * which[i]: out[i] = (i, w, the depth read, the configuration read). One
 * producer run for all. */
static void probe_blend(const blend_config_t *c, int configs, const float *d, const float *which, int n, vec4 *out) {
    judge_probe_t p;
    judge_probe_begin(&p, "probe_blend.frag");
    img_t inputs = {0}; /* the depths, then each one's configuration */
    cr_assert(img_alloc(&inputs, 2 * n, 1, 1));
    memcpy(inputs.data, d, sizeof(float) * (size_t)n);
    memcpy(inputs.data + n, which, sizeof(float) * (size_t)n);
    judge_probe_texture(&p, "u_inputs", &inputs);
    img_free(&inputs);
    judge_probe_int(&p, "u_n", n);
    float near[MAX_CONFIGS], split[MAX_CONFIGS][4], band[MAX_CONFIGS];
    int count[MAX_CONFIGS];
    for (int k = 0; k < configs; k++) {
        near[k] = c[k].near, band[k] = c[k].band, count[k] = c[k].count;
        memcpy(split[k], c[k].split, sizeof split[k]);
    }
    judge_probe_vec(&p, "u_near", 1, near, configs);
    judge_probe_vec(&p, "u_split_far", 4, (const float *)split, configs);
    judge_probe_vec(&p, "u_band", 1, band, configs);
    for (int k = 0; k < configs; k++) {
        char name[32];
        snprintf(name, sizeof name, "u_count[%d]", k);
        judge_probe_int(&p, name, count[k]);
    }
    judge_probe_run(&p, n, out);
}

/* The lab's practical splits (the README's formula, computed here). */
static void practical_splits(float n, float f, int m, float lambda, float *split) {
    for (int i = 1; i <= 4; i++) {
        float t = (float)(i < m ? i : m) / (float)m;
        split[i - 1] = lambda * n * powf(f / n, t) + (1.0f - lambda) * (n + (f - n) * t);
    }
}

/* One configuration's answers against the closed form, and its continuity
 * across every inner split. */
static void check_config(const blend_config_t *cf, const float *depths, const vec4 *out, int n, int around[4][2]) {
    char what[256];
    snprintf(what, sizeof what, "%s: cascade_blend(d, near=%g, split_far={%g, %g, %g, %g}, count=%d, band=%g)",
             cf->name, cf->near, cf->split[0], cf->split[1], cf->split[2], cf->split[3], cf->count, cf->band);
    int wrong = 0;
    for (int i = 0; i < n; i++) {
        float d = depths[i];
        cr_assert(out[i][2] == d, "%s: the probe read depth %g, asked %g", what, out[i][2], d);
        /* Without a band the switch is a step: exactly on an inner split
         * either side is a fair reading of the float. */
        bool on_step = false;
        for (int k = 0; k + 1 < cf->count; k++) on_step |= cf->band <= 0.0f && fabsf(d - cf->split[k]) <= 1e-5f * d;
        if (on_step) continue;
        double want[4], got[4], past;
        char why[96], ws[64], gs[64];
        want_weights(d, cf->near, cf->split, cf->count, cf->band, want);
        if (!got_weights(out[i], cf->count, got, &past, why, sizeof why)) {
            if (wrong++ < 2) cr_expect_fail("%s at d = %g returned (%g, %g): %s", what, d, out[i][0], out[i][1], why);
            continue;
        }
        if (past > 1e-3) {
            if (wrong++ < 2)
                cr_expect_fail("%s at d = %g returned (%g, %g): a weight of %.3f for cascade %d, past the last one: "
                               "the last slice has no next cascade, w = 0 there",
                               what, d, out[i][0], out[i][1], past, cf->count);
            continue;
        }
        if (weights_diff(got, want) > 2e-3) {
            weights_text(want, cf->count, ws, sizeof ws), weights_text(got, cf->count, gs, sizeof gs);
            if (wrong++ < 2)
                cr_expect_fail("%s at d = %g returned (%g, %g), the cascades weighing %s; expected %s "
                               "(w rises linearly from 0 at b_i - band (b_i - a_i) to 1 at the split b_i)",
                               what, d, out[i][0], out[i][1], gs, ws);
        }
    }
    if (wrong > 2) cr_expect_fail("%s: %d of %d depths wrong in all (the first 2 shown)", what, wrong, n);
    /* Continuity: just before and just after each inner split, the same
     * weights (with a band; without one the switch is the step). */
    int jumps = 0;
    for (int k = 0; cf->band > 0.0f && k + 1 < cf->count; k++) {
        double e0[4], e1[4], p0, p1;
        char why[96], s0[64], s1[64];
        if (!got_weights(out[around[k][0]], cf->count, e0, &p0, why, sizeof why) ||
            !got_weights(out[around[k][1]], cf->count, e1, &p1, why, sizeof why))
            continue; /* reported above */
        if (weights_diff(e0, e1) <= 0.01 || jumps++) continue;
        weights_text(e0, cf->count, s0, sizeof s0), weights_text(e1, cf->count, s1, sizeof s1);
        cr_expect_fail("%s jumps at the split d = %g: just before it the cascades weigh %s, just after %s; the "
                       "weight of the next cascade must reach 1 at the split, from the near side",
                       what, cf->split[k], s0, s1);
    }
    if (jumps > 1) cr_expect_fail("%s: it jumps at %d of its %d splits (the first shown)", what, jumps, cf->count - 1);
}

Test(blend, weights_probe) {
    blend_config_t configs[] = {
        {"the lab's four slices, band 0.2", 0.3f, {0}, 4, 0.2f},
        {"the lab's four slices, band 0 (off: the hard switch)", 0.3f, {0}, 4, 0.0f},
        {"the lab's four slices, band 1 (the whole slice)", 0.3f, {0}, 4, 1.0f},
        {"three uniform slices of 1..50, band 0.35", 1.0f, {0}, 3, 0.35f},
        {"two slices 0.5..4..80, band 0.1", 0.5f, {4.0f, 80.0f, 80.0f, 80.0f}, 2, 0.1f},
        {"one slice (nothing to blend into), band 0.5", 0.3f, {100.0f, 100.0f, 100.0f, 100.0f}, 1, 0.5f},
        {"uneven slices 2..3..20..21..90, band 0.6", 2.0f, {3.0f, 20.0f, 21.0f, 90.0f}, 4, 0.6f},
    };
    enum { N = sizeof configs / sizeof configs[0] };
    for (int k = 0; k < 3; k++) practical_splits(0.3f, 100.0f, 4, 0.75f, configs[k].split);
    practical_splits(1.0f, 50.0f, 3, 0.0f, configs[3].split);
    static float depths[MAX_DEPTHS], which[MAX_DEPTHS];
    static vec4 out[MAX_DEPTHS];
    int first[N + 1], around[N][4][2], n = 0;
    for (int c = 0; c < N; c++) {
        first[c] = n;
        int m = depths_for(&configs[c], depths + n, around[c]);
        for (int i = 0; i < m; i++) which[n + i] = (float)c;
        n += m;
        cr_assert(n <= MAX_DEPTHS);
    }
    first[N] = n;
    probe_blend(configs, N, depths, which, n, out);
    for (int c = 0; c < N; c++) {
        for (int i = first[c]; i < first[c + 1]; i++)
            cr_assert(out[i][3] == (float)c, "the probe read configuration %g, asked %d", out[i][3], c);
        check_config(&configs[c], depths + first[c], out + first[c], first[c + 1] - first[c], around[c]);
    }
}

/* ---- the view ----------------------------------------------------------- */

Test(blend, no_seam_in_view, .timeout = 60) {
    const float band = 0.3f;
    app_t *app =
        judge_open(480, 270, "avenue", (const char *[]){"method=cascades", "blend=on", "blend_band=0.3", NULL});
    /* The slices the lab used (from split_distances(): only the blend is
     * judged here). */
    wire_t in = {0}, res;
    judge_lab_request(app, &in);
    judge_produce("maps", &in, &res);
    maps_t maps;
    JUDGE_GET(&res, "maps", maps);
    wire_free(&in), wire_free(&res);
    cr_assert(maps.count >= 1 && maps.count <= 4, "the lab used %d light maps", maps.count);
    float split[4];
    for (int k = 0; k < 4; k++) split[k] = maps.split_far[k < maps.count ? k : maps.count - 1];
    img_t val = {0}, depth = {0}, want = {0};
    judge_render(app, "blend_value", &val, NULL, NULL);
    judge_depth(app, &depth);
    cr_assert(img_alloc(&want, 480, 270, 4));
    const app_camera_t *cam = app_camera(app);
    vec3 view_dir = {-cam->view[0][2], -cam->view[1][2], -cam->view[2][2]};
    int compared = 0, agree = 0, in_band = 0, band_agree = 0;
    float worst = 0.0f, worst_d = 0.0f, worst_got = 0.0f, worst_want = 0.0f;
    for (int y = 0; y < 270; y++)
        for (int x = 0; x < 480; x++) {
            float z = *img_px(&depth, x, y), *o = img_px(&want, x, y);
            o[3] = 1.0f;
            if (z >= 1.0f) continue;
            vec3 p, rel;
            rt_unproject(cam->inv_view_proj, x, y, z, 480, 270, p);
            glm_vec3_sub(p, (float *)cam->eye, rel);
            double d = glm_vec3_dot(rel, view_dir), e[4], v = 1.0;
            want_weights(d, LAB04_NEAR, split, maps.count, band, e);
            for (int k = 0; k < 4; k++) v += k * e[k];
            float w = (float)(v / 5.0), got = img_px(&val, x, y)[0];
            o[0] = o[1] = o[2] = w;
            bool banded = fmod(v, 1.0) > 0.05 && fmod(v, 1.0) < 0.95;
            in_band += banded;
            compared++;
            if (fabsf(got - w) <= 0.012f)
                agree++, band_agree += banded;
            else if (fabsf(got - w) > worst)
                worst = fabsf(got - w), worst_d = (float)d, worst_got = got, worst_want = w;
        }
    cr_assert(compared > 10000, "too few scene pixels (%d)", compared);
    cr_assert(in_band >= compared / 50,
              "blend_value view: with the lab's splits (%g, %g, %g, %g, from split_distances()) only %d of %d pixels "
              "lie in a blend band of %g: finish split_distances() first, then cascade_blend() is judged here",
              split[0], split[1], split[2], split[3], in_band, compared, band);
    bool ok = agree >= 0.995 * compared && band_agree >= 0.98 * in_band;
    if (!ok) {
        report_image("blend_value", "expected", &want);
        report_image("blend_value", "actual", &val);
    }
    cr_expect(ok,
              "blend_value view, cascades blended over band %g: %d of %d pixels (%d of the %d in a band) show the "
              "closed form (i + w + 1) / 5 to within 0.012, need 99.5%% (98%% in the bands); the worst, at view depth "
              "%.2f (splits %g, %g, %g, %g), "
              "shows %.3f, expected %.3f: check cascade_blend() in shaders/cascade_blend.glsl (the view must ramp "
              "from slice to slice, with no step at a split). See %s",
              band, agree, compared, band_agree, in_band, worst_d, split[0], split[1], split[2], split[3], worst_got,
              worst_want, report_path("blend_value", "expected"));
    img_free(&val), img_free(&depth), img_free(&want);
    app_close(app);
}
