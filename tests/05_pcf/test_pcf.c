/* Lab 05 — graded tests of the filters, from their definitions: an exact CPU
 * oracle for grid PCF over the judge's own shadow map, the bilinear weighting
 * of 2x2 comparisons for the hardware path (and the sampler state that makes
 * it), the shape of the lit fraction across an edge, the rotated Poisson
 * disk against every rotation of the disk, and PCSS against a ray-traced
 * area light.
 *
 * Two kinds of evidence: renders of the lab's lit_value view (the whole
 * pipeline, judged at the shadow coordinates unprojected from the judge's
 * depth buffer, so with a tolerance), and the filters evaluated by a probe at
 * world points the judge chooses (the producer's "filters" jobs, cases.h),
 * where the judge knows each shadow coordinate exactly and can hold the
 * results to the definitions themselves, at parameter values other than the
 * defaults. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <criterion/criterion.h>

#include "cases.h"
#include "judge.h"
#include "oracle.h"
#include "shadelab/gl.h"
#include "shadelab/log.h"
#include "shadelab/rt.h"
#include "world.h"

/* ---- the judge's shadow map and the definitions ---------------------------------- */

/* The shadow map as the judge draws it from the lab's world, its light
 * camera, and the parameters the filters read. */
typedef struct oracle_map_t {
    img_t map;
    mat4 light_vp;
    vec2 map_world; /* world width and height the map covers */
    int size;
    float bias;
} oracle_map_t;

static void oracle_map_make(app_t *app, oracle_map_t *m) {
    mat4 view, proj;
    m->size = lab05_light_camera(app, view, proj);
    judge_shadow_map(app, view, proj, m->size, &m->map);
    glm_mat4_mul(proj, view, m->light_vp);
    m->map_world[0] = 2.0f / fabsf(proj[0][0]);
    m->map_world[1] = 2.0f / fabsf(proj[1][1]);
    m->bias = par_f(app_params(app), "bias");
}

/* A world point's shadow coordinate, as the probe computes it. */
static void world_to_shadow(const oracle_map_t *m, const vec3 p, vec3 s) {
    vec4 c;
    glm_mat4_mulv((vec4 *)m->light_vp, (vec4){p[0], p[1], p[2], 1.0f}, c);
    for (int k = 0; k < 3; k++) s[k] = c[k] / c[3] * 0.5f + 0.5f;
}

static float stored_depth(const oracle_map_t *m, int ix, int iy) { return *img_px(&m->map, ix, m->size - 1 - iy); }

/* One comparison at a texel (outside the map: lit, the lab's white border). */
static float texel_test(const oracle_map_t *m, int ix, int iy, float z) {
    if (ix < 0 || iy < 0 || ix >= m->size || iy >= m->size) return 1.0f;
    return z - m->bias <= stored_depth(m, ix, iy) ? 1.0f : 0.0f;
}

/* The comparison at s.xy + (du, dv) in s.xy units, with nearest filtering. */
static float test_at(const oracle_map_t *m, const vec3 s, float du, float dv) {
    float size = (float)m->size;
    return texel_test(m, (int)floorf((s[0] + du) * size), (int)floorf((s[1] + dv) * size), s[2]);
}

/* The definition of N x N PCF: the mean of the comparisons. */
static float oracle_grid(const oracle_map_t *m, const vec3 s, int n, float radius) {
    float sum = 0.0f, half_n = (float)(n - 1) * 0.5f;
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++)
            sum += test_at(m, s, ((float)i - half_n) * radius / (float)m->size,
                           ((float)j - half_n) * radius / (float)m->size);
    return sum / (float)(n * n);
}

/* GL_LINEAR with comparison: bilinear weights over the 2x2 comparisons. */
static float oracle_hardware(const oracle_map_t *m, const vec3 s) {
    float u = s[0] * (float)m->size - 0.5f, v = s[1] * (float)m->size - 0.5f;
    int i0 = (int)floorf(u), j0 = (int)floorf(v);
    float a = u - (float)i0, b = v - (float)j0;
    return (1 - a) * (1 - b) * texel_test(m, i0, j0, s[2]) + a * (1 - b) * texel_test(m, i0 + 1, j0, s[2]) +
           (1 - a) * b * texel_test(m, i0, j0 + 1, s[2]) + a * b * texel_test(m, i0 + 1, j0 + 1, s[2]);
}

/* ---- the lab's geometry ------------------------------------------------------------ */

/* Horizontal (x, z) shift of the shadow of a point at height y on the ground. */
static void shadow_shift(float y, vec2 shift) {
    vec3 dir;
    lab05_light(NULL, dir, NULL);
    shift[0] = -y * dir[0] / dir[1];
    shift[1] = -y * dir[2] / dir[1];
}

/* Plate k's shadow on the ground: its +x edge (a line along z) and its +z
 * edge (a line along x). */
static float plate_edge_x(int k) {
    vec2 sh;
    shadow_shift(lab05_plate_height[k] + 0.02f, sh);
    return lab05_plate_x[k] + 0.6f + sh[0];
}
static float plate_edge_z(int k) {
    vec2 sh;
    shadow_shift(lab05_plate_height[k] + 0.02f, sh);
    return 0.6f + sh[1];
}
static float plate_mid_z(int k) {
    vec2 sh;
    shadow_shift(lab05_plate_height[k] + 0.02f, sh);
    return sh[1];
}

/* ---- the producer's filter jobs (cases.h) ----------------------------------------- */

/* `count` ground-level points from `from` to `to` (inclusive). */
static filter_job_t line_job(const char *sets, int method, const vec3 from, const vec3 to, int count) {
    filter_job_t j;
    memset(&j, 0, sizeof j);
    snprintf(j.sets, sizeof j.sets, "%s", sets ? sets : "");
    j.method = method;
    j.count = count;
    for (int c = 0; c < 3; c++) {
        j.start[c] = from[c];
        j.step[c] = count > 1 ? (to[c] - from[c]) / (float)(count - 1) : 0.0f;
    }
    return j;
}

static void job_point(const filter_job_t *j, int i, vec3 p) {
    for (int c = 0; c < 3; c++) p[c] = j->start[c] + j->step[c] * (float)i;
}

static int jobs_total(const filter_job_t *jobs, int n) {
    int total = 0;
    for (int k = 0; k < n; k++) total += jobs[k].count;
    return total;
}

/* Runs the jobs in the lab opened as `app` is: values gets each point's
 * result, job after job. A macro, as judge_produce is, so that a failure is
 * reported at the test's own line; more CPU than one plain case, since a
 * run may draw a shadow map per size and many probes. */
#define run_jobs(app, jobs, n, values)                                                                                 \
    do {                                                                                                               \
        wire_t in_ = {0}, res_;                                                                                        \
        judge_lab_request(app, &in_);                                                                                  \
        wire_add(&in_, "jobs", WIRE_BYTES, jobs, sizeof(filter_job_t) * (size_t)(n));                                  \
        judge_produce_limited("filters", &in_, 6.0, &res_);                                                            \
        int total_ = jobs_total(jobs, n);                                                                              \
        float(*raw_)[4] = malloc(sizeof *raw_ * (size_t)total_);                                                       \
        judge_get(&res_, "results", raw_, sizeof *raw_ *(size_t)total_);                                               \
        for (int i_ = 0; i_ < total_; i_++) (values)[i_] = raw_[i_][0];                                                \
        free(raw_);                                                                                                    \
        wire_free(&in_), wire_free(&res_);                                                                             \
    } while (0)

/* The judge's side of a run: its lab follows the jobs' assignments, with a
 * shadow map per size drawn when first needed. */
typedef struct oracle_lab_t {
    app_t *app;
    oracle_map_t maps[4];
    bool have[4];
} oracle_lab_t;

static const oracle_map_t *oracle_follow(oracle_lab_t *o, const filter_job_t *job) {
    char buf[sizeof job->sets + 1];
    snprintf(buf, sizeof buf, "%s", job->sets);
    for (char *save = NULL, *a = strtok_r(buf, ";", &save); a; a = strtok_r(NULL, ";", &save))
        cr_assert(par_set_string(app_params(o->app), a), "test setup: %s", log_last_error());
    int k = par_i(app_params(o->app), "shadow_map_size");
    if (!o->have[k]) oracle_map_make(o->app, &o->maps[k]), o->have[k] = true;
    o->maps[k].bias = par_f(app_params(o->app), "bias");
    return &o->maps[k];
}

static void oracle_close(oracle_lab_t *o) {
    for (int k = 0; k < 4; k++)
        if (o->have[k]) img_free(&o->maps[k].map);
    app_close(o->app);
}

/* ---- grid PCF in renders ------------------------------------------------------------ */

/* A rendered lit-fraction image with what the oracles need. */
typedef struct frame_t {
    app_t *app;
    int w, h;
    img_t lit, depth;
    oracle_map_t m;
} frame_t;

/* The student's lit fraction; the scene's depth, the shadow map and the
 * light camera as the judge draws and computes them from the lab's world. */
static void render_at(frame_t *f, const char *preset, int w, int h, const char *const *sets) {
    memset(f, 0, sizeof *f);
    f->w = w, f->h = h;
    f->app = judge_open(w, h, preset, sets);
    judge_render(f->app, "lit_value", &f->lit, NULL, NULL);
    judge_depth(f->app, &f->depth);
    oracle_map_make(f->app, &f->m);
}

static void release(frame_t *f) {
    img_free(&f->lit);
    img_free(&f->depth);
    img_free(&f->m.map);
    app_close(f->app);
}

/* Shadow coordinate of pixel (x, y); false for background. */
static bool shadow_coord(const frame_t *f, int x, int y, vec3 s) {
    float d = *img_px(&f->depth, x, y);
    if (d >= 1.0f) return false;
    vec3 p;
    rt_unproject(app_camera(f->app)->inv_view_proj, x, y, d, f->w, f->h, p);
    world_to_shadow(&f->m, p, s);
    return true;
}

static void check_grid(int n, float radius, const char *map_size) {
    char kernel[32], rad[32], size[48];
    snprintf(kernel, sizeof kernel, "kernel=%d", n);
    snprintf(rad, sizeof rad, "radius=%g", radius);
    snprintf(size, sizeof size, "shadow_map_size=%s", map_size);
    frame_t f;
    render_at(&f, "top", 640, 360, (const char *[]){"method=grid", kernel, rad, size, NULL});
    int penumbra = 0, good = 0, other = 0, other_good = 0, umbra = 0, umbra_good = 0;
    float worst_want = 0, worst_got = 0;
    /* One sample may land on the other side of a texel edge than the
     * oracle's (the render's shadow coordinates come from a depth buffer):
     * 1/N^2. A single sample flips the whole result, so the hard test is
     * held to the 8-bit step, its rare flips to the 1% allowed. The probe
     * test below holds the grid to the definition exactly. */
    const float tol = (n > 1 ? 1.0f / (float)(n * n) : 0.0f) + 1.5f / 255.0f;
    for (int y = 0; y < f.h; y += 2)
        for (int x = 0; x < f.w; x += 2) {
            vec3 s;
            if (!shadow_coord(&f, x, y, s)) continue;
            float want = oracle_grid(&f.m, s, n, radius), got = img_px(&f.lit, x, y)[0];
            bool ok = fabsf(got - want) <= tol;
            if (want > 0.0f && want < 1.0f) {
                penumbra++;
                good += ok;
                if (!ok && fabsf(got - want) > fabsf(worst_got - worst_want)) worst_want = want, worst_got = got;
            } else {
                other++;
                other_good += ok;
                umbra += want == 0.0f;
                umbra_good += want == 0.0f && ok;
            }
        }
    if (n > 1) cr_assert(penumbra > 40, "too few penumbra pixels to judge (%d)", penumbra);
    cr_assert(umbra > 200, "test setup: too few pixels in full shadow to judge (%d)", umbra);
    /* The shadows themselves, not only the light around them. */
    cr_expect(umbra_good >= 0.95 * umbra,
              "pcf_grid(), %dx%d grid: of the %d pixels in full shadow only %.1f%% are dark (the kernel's samples "
              "all fail there: the mean is 0)",
              n, n, umbra, 100.0 * umbra_good / umbra);
    double agree = penumbra ? (double)good / penumbra : 1.0, agree_other = other ? (double)other_good / other : 0;
    if (agree < 0.95) report_image("pcf__grid_actual", "lit", &f.lit);
    cr_expect(agree >= 0.95,
              "pcf_grid(), %dx%d grid, spacing %g texels, %s map: in the penumbra only %.1f%% of the pixels match "
              "the mean of the kernel's comparison results (e.g. %.3f where the definition gives %.3f). Compare "
              "each sample's stored depth with the fragment's depth and average the results — averaging the "
              "depths first gives only 0 or 1",
              n, n, radius, map_size, 100.0 * agree, worst_got, worst_want);
    cr_expect(agree_other >= 0.99,
              "pcf_grid(), %dx%d grid: outside the penumbra %.1f%% of pixels match (fully lit / "
              "umbra)",
              n, n, 100.0 * agree_other);
    release(&f);
}

Test(pcf, grid_3x3_exact, .timeout = 60) { check_grid(3, 1.0f, "1024"); }
Test(pcf, grid_5x5_spread_exact, .timeout = 60) { check_grid(5, 2.0f, "1024"); }
Test(pcf, grid_7x7_exact, .timeout = 60) { check_grid(7, 1.5f, "1024"); }
Test(pcf, grid_1x1_is_the_hard_test, .timeout = 60) { check_grid(1, 1.0f, "1024"); }
Test(pcf, grid_4x4_2048_exact, .timeout = 60) { check_grid(4, 1.0f, "2048"); }

/* ---- grid PCF at known points ------------------------------------------------------- */

/* Three lines across shadow edges: plate a's +x edge, plate b's +z edge,
 * and the ball's round shadow, each `half` world units either side. */
static void edge_lines(const char *sets, int method, int a, int b, float half, int count, filter_job_t *out) {
    float xa = plate_edge_x(a), za = plate_mid_z(a) + 0.1f;
    out[0] = line_job(sets, method, (vec3){xa - half, 0, za}, (vec3){xa + half, 0, za}, count);
    float zb = plate_edge_z(b), xb = plate_edge_x(b) - 0.25f;
    out[1] = line_job("", method, (vec3){xb, 0, zb - half}, (vec3){xb, 0, zb + half}, count);
    vec2 sh;
    shadow_shift(0.75f, sh);
    float xc = -0.9f + sh[0], zc = 1.9f + sh[1];
    out[2] = line_job("", method, (vec3){xc - 0.5f, 0, zc}, (vec3){xc + 0.5f, 0, zc}, count);
}

Test(pcf, grid_exact_at_ground_points, .timeout = 90) {
    /* Even N with a fractional spacing on a small map (the renders above
     * cover 1024 and 2048), odd N spread wide, and no bias at all (the
     * ground's own texels then fail about half their comparisons: acne,
     * which the mean must show too). */
    static const struct {
        const char *sets;
        int n;
        float radius;
    } configs[] = {
        {"shadow_map_size=512;kernel=6;radius=0.75", 6, 0.75f},
        {"shadow_map_size=1024;kernel=3;radius=2.5", 3, 2.5f},
        {"kernel=4;radius=1.25;bias=0", 4, 1.25f},
    };
    enum { C = 3, L = 3, N = 400 };
    filter_job_t jobs[C * L];
    for (int c = 0; c < C; c++) edge_lines(configs[c].sets, M_GRID, c, (c + 1) % 3, 0.08f, N, &jobs[c * L]);
    oracle_lab_t o = {.app = judge_open(64, 64, "top", NULL)};
    static float got[C * L * N];
    run_jobs(o.app, jobs, C * L, got);
    for (int c = 0, at = 0; c < C; c++) {
        int points = 0, exact = 0, penumbra = 0, exact_penumbra = 0;
        float worst_got = 0, worst_want = 0;
        vec3 worst_p = {0};
        const oracle_map_t *m = NULL;
        for (int l = 0; l < L; l++) {
            const filter_job_t *job = &jobs[c * L + l];
            m = oracle_follow(&o, job);
            for (int i = 0; i < job->count; i++, at++) {
                vec3 p, s;
                job_point(job, i, p);
                world_to_shadow(m, p, s);
                float want = oracle_grid(m, s, configs[c].n, configs[c].radius);
                bool ok = fabsf(got[at] - want) <= 1e-4f;
                points++, exact += ok;
                if (want > 0.0f && want < 1.0f) penumbra++, exact_penumbra += ok;
                if (!ok && fabsf(got[at] - want) > fabsf(worst_got - worst_want))
                    worst_got = got[at], worst_want = want, glm_vec3_copy(p, worst_p);
            }
        }
        cr_assert(penumbra >= 30, "test setup: only %d points in a penumbra (%s)", penumbra, configs[c].sets);
        cr_expect(exact_penumbra >= 0.98 * penumbra && exact >= 0.99 * points,
                  "pcf_grid(), %dx%d grid, spacing %g texels, %d map, bias %g: at %d of %d ground points (%d of %d "
                  "in a penumbra) the result is not the mean of the kernel's comparison results — e.g. %.4f at "
                  "(%.3f, %.3f) where the definition gives %.4f. Offsets (i - (N-1)/2) * u_radius texels of this map "
                  "(u_texel), each compared with s.z - u_bias",
                  configs[c].n, configs[c].n, configs[c].radius, m->size, m->bias, points - exact, points,
                  penumbra - exact_penumbra, penumbra, worst_got, worst_p[0], worst_p[2], worst_want);
    }
    oracle_close(&o);
}

/* ---- the shape of the grid's lit fraction -------------------------------------------- */

/* Across the middle plate's shadow edge on the ground: lit far away, 0
 * inside, never rising while entering the shadow, and soft. */
static void check_profile(int method, const char *name) {
    app_t *app = judge_open(64, 64, "top", (const char *[]){"kernel=5", "radius=2", NULL});
    enum { N = 300 };
    /* From open ground at x = -1.1 to the middle of the shadow at x = 0.3. */
    filter_job_t job =
        line_job("", method, (vec3){-1.1f, 0.0f, 0.1f}, (vec3){-1.1f + 1.4f * (N - 1) / N, 0.0f, 0.1f}, N);
    static float out[N];
    run_jobs(app, &job, 1, out);
    float prev = 2.0f, rises = 0.0f;
    int soft = 0;
    for (int i = 0; i < N; i++) {
        float v = out[i];
        if (v > prev + 1e-3f) rises += v - prev;
        soft += v > 0.02f && v < 0.98f;
        prev = v;
    }
    cr_expect(out[0] > 0.999f, "%s: open ground away from any shadow has lit fraction %.3f, expected 1", name, out[0]);
    cr_expect(out[N - 1] < 0.001f, "%s: deep inside the plate's shadow the lit fraction is %.3f, expected 0", name,
              out[N - 1]);
    cr_expect(rises < 0.02f,
              "%s: entering a straight shadow edge the lit fraction rises again by %.3f in total: it must fall "
              "monotonically",
              name, rises);
    cr_expect(soft >= 8,
              "%s: only %d of %d points across the edge lie between lit and shadowed: a 5x5 kernel 2 texels apart "
              "spreads the edge over about 8 texels",
              name, soft, N);
    app_close(app);
}

Test(pcf, grid_profile_across_an_edge, .timeout = 60) { check_profile(M_GRID, "pcf_grid()"); }

/* ---- hardware 2x2 --------------------------------------------------------------------- */

static void expect_sampler(const sampler_state_t *st, const char *which) {
    cr_expect(st->mode == GL_COMPARE_REF_TO_TEXTURE,
              "configure_compare_sampler(), %s: the comparison mode is 0x%x, which does not compare: lookups "
              "through u_shadow_cmp must return comparison results, not depths",
              which, st->mode);
    cr_expect(st->func == GL_LEQUAL,
              "configure_compare_sampler(), %s: the comparison function is 0x%x: a texel must give 1 exactly where "
              "the reference depth is not farther than the stored depth (lit)",
              which, st->func);
    cr_expect(st->min == GL_LINEAR && st->mag == GL_LINEAR,
              "configure_compare_sampler(), %s: the filters (min / mag) are 0x%x / 0x%x: for hardware PCF both must "
              "interpolate between the four texels around the lookup, within the map's single level (nearest "
              "filtering compares one texel)",
              which, st->min, st->mag);
}

Test(pcf, hardware_sampler_state, .timeout = 30) {
    wire_t out;
    judge_produce("sampler", NULL, &out);
    sampler_state_t lab, preset[2];
    JUDGE_GET(&out, "state", lab);
    JUDGE_GET(&out, "preset", preset);
    wire_free(&out);
    expect_sampler(&lab, "the lab's sampler");
    /* Every parameter is set, whatever the sampler held before: a sampler
     * whose state was the opposite, and a second one after it. */
    expect_sampler(&preset[0], "a sampler preset to other values for all four parameters");
    expect_sampler(&preset[1], "a second preset sampler, configured after the first");
}

Test(pcf, hardware_matches_bilinear_comparisons, .timeout = 60) {
    frame_t f;
    /* Close up: one texel spans a few pixels, so the 2x2 ramp is resolved. */
    render_at(&f, "close", 640, 360, (const char *[]){"method=hardware_2x2", NULL});
    int penumbra = 0, good = 0, fractional = 0;
    for (int y = 0; y < f.h; y++)
        for (int x = 0; x < f.w; x++) {
            vec3 s;
            if (!shadow_coord(&f, x, y, s)) continue;
            float want = oracle_hardware(&f.m, s), got = img_px(&f.lit, x, y)[0];
            if (want <= 0.0f || want >= 1.0f) continue;
            penumbra++;
            good += fabsf(got - want) <= 0.08f;
            fractional += got > 0.05f && got < 0.95f;
        }
    cr_assert(penumbra > 20, "too few penumbra pixels to judge (%d)", penumbra);
    cr_expect(fractional > penumbra / 3,
              "pcf_hardware() returns only 0 or 1 at shadow edges: is it one lookup through u_shadow_cmp with a "
              "reference depth, and does configure_compare_sampler() make that lookup weight four comparisons?");
    cr_expect((double)good / penumbra >= 0.9,
              "pcf_hardware(): %.1f%% of edge pixels match the bilinear weighting of the 2x2 comparisons (the "
              "sampler of configure_compare_sampler(), reference s.z - u_bias)",
              100.0 * good / penumbra);
    release(&f);
}

/* Open ground, far from every shadow. */
static filter_job_t open_ground_job(const char *sets, int method, int count) {
    return line_job(sets, method, (vec3){2.9f, 0.0f, -2.0f}, (vec3){3.9f, 0.0f, -2.2f}, count);
}

Test(pcf, hardware_one_lookup_with_u_bias, .timeout = 60) {
    enum { N = 400 };
    filter_job_t jobs[6];
    /* Without bias (on open ground and across an edge) the ground's own
     * texels fail about half their comparisons, so the result depends on
     * where the point lies between texel centres; then the default bias
     * across two edges. Assignments persist from job to job. */
    jobs[0] = open_ground_job("bias=0", M_HARDWARE, N);
    float xa = plate_edge_x(1), za = plate_mid_z(1);
    jobs[1] = line_job("", M_HARDWARE, (vec3){xa - 0.05f, 0, za}, (vec3){xa + 0.05f, 0, za}, N);
    jobs[2] = line_job("bias=0.004", M_HARDWARE, (vec3){xa - 0.05f, 0, za - 0.2f}, (vec3){xa + 0.05f, 0, za - 0.2f}, N);
    float zb = plate_edge_z(0), xb = plate_edge_x(0) - 0.3f;
    jobs[3] = line_job("", M_HARDWARE, (vec3){xb, 0, zb - 0.05f}, (vec3){xb, 0, zb + 0.05f}, N);
    /* The compare sampler's unit holds a map that blocks everything, the
     * plain one the lab's: one lookup through u_shadow_cmp gives 0. */
    jobs[4] = open_ground_job("", M_HARDWARE, N);
    jobs[4].blocking_cmp = 1;
    jobs[5] = line_job("", M_HARDWARE, (vec3){xa - 0.05f, 0, za}, (vec3){xa + 0.05f, 0, za}, N);
    jobs[5].blocking_cmp = 1;
    oracle_lab_t o = {.app = judge_open(64, 64, "top", NULL)};
    static float got[6 * N];
    run_jobs(o.app, jobs, 6, got);
    for (int k = 0, at = 0; k < 6; k++) {
        const filter_job_t *job = &jobs[k];
        const oracle_map_t *m = oracle_follow(&o, job);
        int good = 0, fractional = 0, worst = -1;
        float worst_want = 0;
        for (int i = 0; i < job->count; i++) {
            vec3 p, s;
            job_point(job, i, p);
            world_to_shadow(m, p, s);
            float want = job->blocking_cmp ? 0.0f : oracle_hardware(m, s), v = got[at + i];
            fractional += want > 0.05f && want < 0.95f;
            /* 8-bit filter weights, at exact shadow coordinates. */
            bool ok = fabsf(v - want) <= (job->blocking_cmp ? 0.01f : 0.03f);
            good += ok;
            if (!ok && (worst < 0 || fabsf(v - want) > fabsf(got[at + worst] - worst_want)))
                worst = i, worst_want = want;
        }
        if (job->blocking_cmp) {
            cr_expect(good == job->count,
                      "pcf_hardware(): with the texture behind u_shadow_cmp replaced by one where everything blocks "
                      "the light (u_shadow_map unchanged), %d of %d points still give light (e.g. %.3f): the 2x2 "
                      "filter is one lookup through u_shadow_cmp, done by the hardware, not comparisons read "
                      "from u_shadow_map",
                      job->count - good, job->count, worst >= 0 ? got[at + worst] : 0.0f);
        } else {
            cr_assert(fractional >= 20, "test setup: only %d points between texels of different results (job %d)",
                      fractional, k);
            cr_expect(good >= 0.95 * job->count,
                      "pcf_hardware() with u_bias = %g: only %.1f%% of %d ground points match the bilinear weighting "
                      "of the 2x2 comparisons with the reference s.z - u_bias (e.g. %.3f where it is %.3f)",
                      m->bias, 100.0 * good / job->count, job->count, worst >= 0 ? got[at + worst] : 0.0f, worst_want);
        }
        at += job->count;
    }
    oracle_close(&o);
}

/* ---- Poisson disk ---------------------------------------------------------------------- */

/* Whether some rotation of the disk gives `v` at s: the pixel's angle is a
 * hash the judge cannot reproduce bit for bit, so every angle of a fine
 * sweep is tried. */
enum { SWEEP = 4096 };
static bool poisson_reachable(const oracle_map_t *m, const vec3 s, const vec2 *disk, int count, float radius, float v,
                              const float *cosines, const float *sines) {
    float scale = radius / (float)m->size;
    for (int a = 0; a < SWEEP; a++) {
        float c = cosines[a], sn = sines[a];
        int lit = 0;
        for (int k = 0; k < count; k++)
            lit += (int)test_at(m, s, (c * disk[k][0] - sn * disk[k][1]) * scale,
                                (sn * disk[k][0] + c * disk[k][1]) * scale);
        if (fabsf((float)lit / (float)count - v) <= 1e-4f) return true;
    }
    return false;
}

Test(pcf, poisson_rotates_per_pixel, .timeout = 60) {
    enum { N = 64 };
    /* One point just outside the middle plate's shadow, seen from N pixels
     * (no step). */
    app_t *app = judge_open(64, 64, "top", (const char *[]){"poisson_radius=4", "poisson_count=16", NULL});
    float x = plate_edge_x(1) + 0.005f, z = 0.1f;
    filter_job_t job = line_job("", M_POISSON, (vec3){x, 0, z}, (vec3){x, 0, z}, N);
    float out[N];
    run_jobs(app, &job, 1, out);
    int distinct = 0;
    float seen[N];
    for (int i = 0; i < N; i++) {
        bool dup = false;
        for (int k = 0; k < distinct; k++) dup |= fabsf(seen[k] - out[i]) < 1e-4f;
        if (!dup) seen[distinct++] = out[i];
    }
    cr_expect(distinct >= 4,
              "pcf_poisson(): one shadow-map point seen from %d different pixels gives only %d different results: "
              "rotate the disk by poisson_angle(pixel)",
              N, distinct);
    app_close(app);
}

Test(pcf, poisson_radius_and_count, .timeout = 90) {
    /* Lines across shadow edges at several radii, counts and map sizes:
     * each pixel turns the disk by its own angle, and its result must be
     * what the disk turned by SOME angle gives, scaled by u_poisson_radius
     * texels of this map, with exactly u_poisson_count samples. A disk
     * scaled wrongly, sheared instead of turned, or summed over the wrong
     * samples reaches results that no rotation gives. */
    static const struct {
        const char *sets;
        int count;
        float radius;
    } configs[] = {
        {"shadow_map_size=1024;poisson_count=16;poisson_radius=3", 16, 3.0f},
        {"poisson_count=16;poisson_radius=8", 16, 8.0f},
        {"poisson_count=5;poisson_radius=6", 5, 6.0f},
        {"poisson_count=32;poisson_radius=4", 32, 4.0f},
        {"shadow_map_size=2048;poisson_count=16;poisson_radius=8", 16, 8.0f},
        {"poisson_count=7;poisson_radius=5", 7, 5.0f},
    };
    enum { C = 6, L = 3, N = 256 };
    filter_job_t jobs[C * L];
    oracle_lab_t o = {.app = judge_open(64, 64, "top", NULL)};
    for (int c = 0; c < C; c++) {
        /* About 2.5 disk radii either side of the edges (the map spans about
         * 8.4 world units). */
        float texel = 8.4f / (float)(c < 4 ? 1024 : 2048), half = 2.5f * configs[c].radius * texel;
        int a = c % 3, b = (c + 1) % 3;
        float xa = plate_edge_x(a), za = plate_mid_z(a) + 0.1f * (float)(c % 2);
        jobs[c * L] = line_job(configs[c].sets, M_POISSON, (vec3){xa - half, 0, za}, (vec3){xa + half, 0, za}, N);
        float zb = plate_edge_z(b), xb = plate_edge_x(b) - 0.3f;
        jobs[c * L + 1] = line_job("", M_POISSON, (vec3){xb, 0, zb - half}, (vec3){xb, 0, zb + half}, N);
        jobs[c * L + 2] = open_ground_job("", M_POISSON, N);
    }
    static float got[C * L * N];
    run_jobs(o.app, jobs, C * L, got);
    vec2 disk[LAB05_POISSON];
    lab05_poisson_disk(disk);
    for (int k = 0; k < LAB05_POISSON; k++)
        cr_assert(glm_vec2_norm(disk[k]) > 0 && glm_vec2_norm(disk[k]) <= 1.0f,
                  "test setup: the lab's Poisson disk "
                  "has point %d at (%g, %g)",
                  k, disk[k][0], disk[k][1]);
    static float cosines[SWEEP], sines[SWEEP];
    for (int a = 0; a < SWEEP; a++)
        cosines[a] = cosf(6.2831853f * (float)a / SWEEP), sines[a] = sinf(6.2831853f * (float)a / SWEEP);
    int points = 0, unreached = 0;
    for (int c = 0, at = 0; c < C; c++) {
        int n = configs[c].count, c_unreached = 0, c_points = 0, example = -1;
        vec3 example_p = {0};
        const oracle_map_t *m = NULL;
        for (int l = 0; l < L; l++) {
            const filter_job_t *job = &jobs[c * L + l];
            m = oracle_follow(&o, job);
            for (int i = 0; i < job->count; i++, at++) {
                float v = got[at];
                cr_assert(v >= -1e-4f && v <= 1.0f + 1e-4f,
                          "pcf_poisson() with %d samples returned %.4f: a mean of comparison results lies in [0, 1] "
                          "— average exactly u_poisson_count comparisons",
                          n, v);
                cr_assert(fabsf(v * (float)n - roundf(v * (float)n)) < 1e-3f,
                          "pcf_poisson() with poisson_count = %d returned %.4f, not a multiple of 1/%d: use "
                          "u_poisson_count samples",
                          n, v, n);
                vec3 p, s;
                job_point(job, i, p);
                world_to_shadow(m, p, s);
                c_points++;
                if (!poisson_reachable(m, s, disk, n, configs[c].radius, v, cosines, sines)) {
                    c_unreached++;
                    if (example < 0) example = at, glm_vec3_copy(p, example_p);
                }
            }
        }
        points += c_points, unreached += c_unreached;
        /* Each setting on its own: a scale wrong at one map size only. The
         * sweep is fine enough that the lab's solution and its variants miss
         * no result at all; a little room for an angle between two of its
         * steps that alone gives a result. */
        cr_expect(c_unreached <= c_points / 200,
                  "pcf_poisson(), %d samples of radius %g texels on a %d map: at %d of %d points across shadow edges "
                  "and on open ground the result (e.g. %.4f at (%.3f, %.3f)) is not what the disk gives turned by any "
                  "angle — rotate "
                  "(not shear) the disk's points, scale them by u_poisson_radius texels (u_texel) and average "
                  "u_poisson_count comparisons",
                  n, configs[c].radius, m->size, c_unreached, c_points, example >= 0 ? got[example] : 0.0f,
                  example_p[0], example_p[2]);
    }
    cr_expect(unreached <= points / 400,
              "pcf_poisson(): at %d of %d points the result is what no rotation of the disk gives", unreached, points);
    oracle_close(&o);
}

/* ---- PCSS against a ray-traced disk light --------------------------------- */

/* Fraction of a disk light of angular diameter alpha around `dir` seen from p. */
static float area_light_visibility(rt_scene_t *rt, const vec3 p, const vec3 dir, float alpha_deg) {
    vec3 t1, t2;
    glm_vec3_cross((float *)dir, (vec3){0, 0, 1}, t1);
    glm_vec3_normalize(t1);
    glm_vec3_cross((float *)dir, t1, t2);
    float r = tanf(glm_rad(0.5f * alpha_deg));
    int lit = 0, total = 0;
    const int k = 24;
    for (int j = 0; j < k; j++)
        for (int i = 0; i < k; i++) {
            float u = ((float)i + 0.5f) / (float)k * 2.0f - 1.0f, v = ((float)j + 0.5f) / (float)k * 2.0f - 1.0f;
            if (u * u + v * v > 1.0f) continue;
            vec3 d = {dir[0] + r * (u * t1[0] + v * t2[0]), dir[1] + r * (u * t1[1] + v * t2[1]),
                      dir[2] + r * (u * t1[2] + v * t2[2])};
            glm_vec3_normalize(d);
            total++;
            lit += !rt_occluded(rt, p, d, 1e-3f, INFINITY);
        }
    return (float)lit / (float)total;
}

/* World-x width between the 10% and 90% crossings of a profile. */
static float width_10_90(const float *xs, const float *vals, int n) {
    float x10 = NAN, x90 = NAN;
    for (int i = 1; i < n; i++) {
        if (isnan(x90) && vals[i - 1] >= 0.9f && vals[i] < 0.9f) x90 = xs[i];
        if (isnan(x10) && vals[i - 1] >= 0.1f && vals[i] < 0.1f) x10 = xs[i];
    }
    return fabsf(x10 - x90);
}

/* Lines across each plate's shadow edge along +x on the ground, from inside
 * the shadow out. */
enum { PCSS_N = 400 };
static void pcss_edge_jobs(filter_job_t jobs[LAB05_PLATES]) {
    for (int k = 0; k < LAB05_PLATES; k++) {
        float edge = plate_edge_x(k), z = 0.1f;
        jobs[k] = line_job("", M_PCSS, (vec3){edge - 0.4f, 0, z},
                           (vec3){edge - 0.4f + 0.8f * (PCSS_N - 1) / PCSS_N, 0, z}, PCSS_N);
    }
}

Test(pcss, penumbra_matches_area_light, .timeout = 120) {
    /* The lab renders once (its shadow map), then pcss() is evaluated at
     * ground points on lines across each plate's shadow edge, and compared
     * with the visibility of a disk light ray-traced at the same points. */
    app_t *app = judge_open(64, 64, "top",
                            (const char *[]){"method=pcss", "kernel=7", "light_size=8", "shadow_map_size=2048", NULL});
    filter_job_t jobs[LAB05_PLATES];
    pcss_edge_jobs(jobs);
    static float out[LAB05_PLATES * PCSS_N];
    run_jobs(app, jobs, LAB05_PLATES, out);
    mesh_cpu_t world;
    cr_assert(scene_world_mesh(app_scene(app), false, &world));
    rt_scene_t *rt = rt_create(&world);
    mesh_free(&world);
    vec3 dir;
    float alpha;
    lab05_light(app_params(app), dir, &alpha);
    float widths[LAB05_PLATES], refs[LAB05_PLATES];
    for (int k = 0; k < LAB05_PLATES; k++) {
        enum { N = PCSS_N };
        float xs[N], got[N], ref[N];
        for (int i = 0; i < N; i++) {
            vec3 q;
            job_point(&jobs[k], i, q);
            xs[N - 1 - i] = -q[0]; /* walk from the lit side into the shadow */
            got[N - 1 - i] = out[k * N + i];
            ref[N - 1 - i] = area_light_visibility(rt, q, dir, alpha);
        }
        widths[k] = width_10_90(xs, got, N);
        refs[k] = width_10_90(xs, ref, N);
        cr_assert(isfinite(refs[k]), "test setup: no shadow edge found for plate %d", k);
    }
    rt_destroy(rt);
    for (int k = 0; k < LAB05_PLATES; k++)
        cr_expect(isfinite(widths[k]) && fabsf(widths[k] - refs[k]) <= 0.3f * refs[k],
                  "pcss(): below the plate %.1f above the ground the penumbra is %.3f wide (10%%-90%%), a ray-traced "
                  "disk light of %g° gives %.3f (within 30%% expected)",
                  lab05_plate_height[k], widths[k], alpha, refs[k]);
    cr_expect(widths[0] < widths[1] && widths[1] < widths[2],
              "pcss(): the penumbra must widen with the distance between blocker and receiver: %.3f, %.3f, %.3f for "
              "heights 0.3, 0.9, 1.6",
              widths[0], widths[1], widths[2]);
    app_close(app);
}

/* Whether the judge's map holds a blocker (a texel nearer than s.z - bias)
 * within `reach` texels of s in either direction: a square that holds
 * any search region of u_search_texels, square or round. */
static bool any_blocker(const oracle_map_t *m, const vec3 s, int reach) {
    int cx = (int)floorf(s[0] * (float)m->size), cy = (int)floorf(s[1] * (float)m->size);
    for (int iy = cy - reach; iy <= cy + reach; iy++)
        for (int ix = cx - reach; ix <= cx + reach; ix++)
            if (ix >= 0 && iy >= 0 && ix < m->size && iy < m->size && stored_depth(m, ix, iy) < s[2] - m->bias)
                return true;
    return false;
}

Test(pcss, no_blocker_lit_and_kernel_samples, .timeout = 90) {
    app_t *app = judge_open(64, 64, "top",
                            (const char *[]){"method=pcss", "kernel=3", "light_size=8", "shadow_map_size=2048", NULL});
    enum { J = LAB05_PLATES + 1 + LAB05_PLATES, M = 200 };
    filter_job_t jobs[J];
    /* 1. A 3x3 kernel across the three edges: each result is a fraction of
     *    at most 9 comparisons. */
    pcss_edge_jobs(jobs);
    /* 2. Where the search finds no blocker, pcss() is 1: open ground with a
     *    bias at which the ground's own texels up-slope are no blockers, and
     *    the plates' tops along their edge that faces the light. */
    jobs[3] = line_job("bias=0.02", M_PCSS, (vec3){3.6f, 0, -2.6f}, (vec3){3.6f, 0, -0.8f}, M);
    for (int k = 0; k < LAB05_PLATES; k++) {
        float x = lab05_plate_x[k] - 0.6f + 0.012f, y = lab05_plate_height[k] + 0.02f;
        jobs[4 + k] = line_job(k ? "" : "bias=0.004", M_PCSS, (vec3){x, y, -0.45f}, (vec3){x, y, 0.45f}, M);
    }
    static float got[LAB05_PLATES * PCSS_N + 4 * M];
    run_jobs(app, jobs, J, got);
    oracle_lab_t o = {.app = app};
    int at = 0;
    for (int k = 0; k < LAB05_PLATES; k++) {
        oracle_follow(&o, &jobs[k]);
        int fractional = 0;
        for (int i = 0; i < jobs[k].count; i++, at++) {
            float v = got[at];
            bool fraction = false;
            for (int d = 1; d <= 9 && !fraction; d++) fraction = fabsf(v * (float)d - roundf(v * (float)d)) < 1e-3f;
            cr_assert(fraction && v >= 0.0f && v <= 1.0f,
                      "pcss() with u_kernel = 3 returned %.4f below plate %d: that is no fraction of 3 x 3 "
                      "comparisons — filter with u_kernel x u_kernel samples",
                      v, k);
            fractional += v > 0.0f && v < 1.0f;
        }
        cr_expect(fractional >= 5,
                  "pcss() with u_kernel = 3: across the edge of plate %d only %d points lie between lit and shadowed",
                  k, fractional);
    }
    int valid = 0, lit = 0, example = -1;
    for (int k = LAB05_PLATES; k < J; k++) {
        const oracle_map_t *m = oracle_follow(&o, &jobs[k]);
        for (int i = 0; i < jobs[k].count; i++, at++) {
            vec3 p, s;
            job_point(&jobs[k], i, p);
            world_to_shadow(m, p, s);
            if (any_blocker(m, s, 42)) continue;
            valid++;
            bool ok = fabsf(got[at] - 1.0f) <= 1e-3f;
            lit += ok;
            if (!ok && example < 0) example = at;
        }
    }
    cr_assert(valid >= 100, "test setup: only %d points without a blocker in reach", valid);
    cr_expect(lit == valid,
              "pcss(): at %d of %d points where the search region holds no blocker the result is not 1 (e.g. %.3f): "
              "no blocker means nothing shadows the point",
              valid - lit, valid, example >= 0 ? got[example] : 0.0f);
    oracle_close(&o);
}
