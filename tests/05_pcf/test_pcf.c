/* Lab 05 — graded tests of the filters, from their definitions: an exact CPU
 * oracle for grid PCF over the read-back shadow map, the bilinear weighting
 * of 2x2 comparisons for the hardware path (and the sampler state that makes
 * it), the shape of the lit fraction across an edge, the Poisson disk's
 * noise, and PCSS against a ray-traced area light. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <criterion/criterion.h>

#include "judge.h"
#include "oracle.h"
#include "shadelab/gl.h"
#include "shadelab/log.h"
#include "shadelab/rt.h"
#include "world.h"

/* A rendered lit-fraction image with what the oracles need. */
typedef struct frame_t {
    app_t *app;
    int w, h;
    img_t lit, depth, map;
    mat4 light_vp;
    int size;
    float bias;
} frame_t;

/* The student's lit fraction; the scene's depth, the shadow map and the
 * light camera as the judge draws and computes them from the lab's world. */
static void render_at(frame_t *f, const char *preset, int w, int h, const char *const *sets) {
    memset(f, 0, sizeof *f);
    f->w = w, f->h = h;
    f->app = judge_open(w, h, preset, sets);
    judge_render(f->app, "lit_value", &f->lit, NULL, NULL);
    judge_depth(f->app, &f->depth);
    mat4 view, proj;
    f->size = lab05_light_camera(f->app, view, proj);
    judge_shadow_map(f->app, view, proj, f->size, &f->map);
    glm_mat4_mul(proj, view, f->light_vp);
    f->bias = par_f(app_params(f->app), "bias");
}

static void render(frame_t *f, int w, int h, const char *const *sets) { render_at(f, "top", w, h, sets); }

static void release(frame_t *f) {
    img_free(&f->lit);
    img_free(&f->depth);
    img_free(&f->map);
    app_close(f->app);
}

/* Shadow coordinate of pixel (x, y); false for background. */
static bool shadow_coord(const frame_t *f, int x, int y, vec3 s) {
    float d = *img_px(&f->depth, x, y);
    if (d >= 1.0f) return false;
    vec3 p;
    rt_unproject(app_camera(f->app)->inv_view_proj, x, y, d, f->w, f->h, p);
    vec4 c;
    glm_mat4_mulv((vec4 *)f->light_vp, (vec4){p[0], p[1], p[2], 1.0f}, c);
    for (int k = 0; k < 3; k++) s[k] = c[k] / c[3] * 0.5f + 0.5f;
    return true;
}

/* One comparison at a texel (outside the map: lit). */
static float texel_test(const frame_t *f, int ix, int iy, float z) {
    if (ix < 0 || iy < 0 || ix >= f->size || iy >= f->size) return 1.0f;
    return z - f->bias <= *img_px(&f->map, ix, f->size - 1 - iy) ? 1.0f : 0.0f;
}

/* The definition of N x N PCF: the mean of the comparisons. */
static float oracle_grid(const frame_t *f, const vec3 s, int n, float radius) {
    float sum = 0.0f, half_n = (float)(n - 1) * 0.5f;
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++) {
            float u = s[0] + ((float)i - half_n) * radius / (float)f->size;
            float v = s[1] + ((float)j - half_n) * radius / (float)f->size;
            sum += texel_test(f, (int)floorf(u * (float)f->size), (int)floorf(v * (float)f->size), s[2]);
        }
    return sum / (float)(n * n);
}

/* GL_LINEAR with comparison: bilinear weights over the 2x2 comparisons. */
static float oracle_hardware(const frame_t *f, const vec3 s) {
    float u = s[0] * (float)f->size - 0.5f, v = s[1] * (float)f->size - 0.5f;
    int i0 = (int)floorf(u), j0 = (int)floorf(v);
    float a = u - (float)i0, b = v - (float)j0;
    return (1 - a) * (1 - b) * texel_test(f, i0, j0, s[2]) + a * (1 - b) * texel_test(f, i0 + 1, j0, s[2]) +
           (1 - a) * b * texel_test(f, i0, j0 + 1, s[2]) + a * b * texel_test(f, i0 + 1, j0 + 1, s[2]);
}

static void check_grid(int n, float radius, const char *map_size) {
    char kernel[32], rad[32], size[48];
    snprintf(kernel, sizeof kernel, "kernel=%d", n);
    snprintf(rad, sizeof rad, "radius=%g", radius);
    snprintf(size, sizeof size, "shadow_map_size=%s", map_size);
    frame_t f;
    render(&f, 640, 360, (const char *[]){"method=grid", kernel, rad, size, NULL});
    int penumbra = 0, good = 0, other = 0, other_good = 0, umbra = 0, umbra_good = 0;
    float worst_want = 0, worst_got = 0;
    /* One sample may land on the other side of a texel edge than the
     * oracle's: 1/N^2. A single sample flips the whole result, so the hard
     * test is held to the 8-bit step, its rare flips to the 1% allowed. */
    const float tol = (n > 1 ? 1.0f / (float)(n * n) : 0.0f) + 1.5f / 255.0f;
    for (int y = 0; y < f.h; y += 2)
        for (int x = 0; x < f.w; x += 2) {
            vec3 s;
            if (!shadow_coord(&f, x, y, s)) continue;
            float want = oracle_grid(&f, s, n, radius), got = img_px(&f.lit, x, y)[0];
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
              "%dx%d grid: of the %d pixels in full shadow only %.1f%% are dark (the kernel's samples all fail "
              "there: the mean is 0)",
              n, n, umbra, 100.0 * umbra_good / umbra);
    double agree = penumbra ? (double)good / penumbra : 1.0, agree_other = other ? (double)other_good / other : 0;
    if (agree < 0.95) report_image("pcf__grid_actual", "lit", &f.lit);
    cr_expect(agree >= 0.95,
              "%dx%d grid, spacing %g texels: in the penumbra only %.1f%% of the pixels match the mean of the "
              "kernel's comparison results (e.g. %.3f where the definition gives %.3f). Compare each sample's "
              "stored depth with the fragment's depth and average the results — averaging the depths first "
              "gives only 0 or 1",
              n, n, radius, 100.0 * agree, worst_got, worst_want);
    cr_expect(agree_other >= 0.99, "%dx%d grid: outside the penumbra %.1f%% of pixels match (fully lit / umbra)", n, n,
              100.0 * agree_other);
    release(&f);
}

Test(pcf, grid_3x3_exact, .timeout = 60) { check_grid(3, 1.0f, "1024"); }
Test(pcf, grid_5x5_spread_exact, .timeout = 60) { check_grid(5, 2.0f, "1024"); }
Test(pcf, grid_7x7_exact, .timeout = 60) { check_grid(7, 1.5f, "1024"); }
Test(pcf, grid_1x1_is_the_hard_test, .timeout = 60) { check_grid(1, 1.0f, "1024"); }
Test(pcf, grid_4x4_2048_exact, .timeout = 60) { check_grid(4, 1.0f, "2048"); }

Test(pcf, hardware_sampler_state, .timeout = 30) {
    wire_t out;
    judge_produce("sampler", NULL, &out);
    int state[4];
    judge_get(&out, "state", state, sizeof state);
    int mode = state[0], func = state[1], min = state[2], mag = state[3];
    cr_expect(mode == GL_COMPARE_REF_TO_TEXTURE, "GL_TEXTURE_COMPARE_MODE is 0x%x, expected GL_COMPARE_REF_TO_TEXTURE",
              mode);
    cr_expect(func == GL_LEQUAL, "GL_TEXTURE_COMPARE_FUNC is 0x%x, expected GL_LEQUAL", func);
    cr_expect(min == GL_LINEAR && mag == GL_LINEAR,
              "the filters are 0x%x / 0x%x: hardware PCF needs GL_LINEAR for both (GL_NEAREST compares one texel)", min,
              mag);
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
            float want = oracle_hardware(&f, s), got = img_px(&f.lit, x, y)[0];
            if (want <= 0.0f || want >= 1.0f) continue;
            penumbra++;
            good += fabsf(got - want) <= 0.08f;
            fractional += got > 0.05f && got < 0.95f;
        }
    cr_assert(penumbra > 20, "too few penumbra pixels to judge (%d)", penumbra);
    cr_expect(fractional > penumbra / 3,
              "the hardware path returns only 0 or 1 at shadow edges: look it up through u_shadow_cmp "
              "(sampler2DShadow with a reference depth), with the sampler's linear filtering");
    cr_expect((double)good / penumbra >= 0.9,
              "hardware 2x2: %.1f%% of edge pixels match the bilinear weighting of the 2x2 comparisons",
              100.0 * good / penumbra);
    release(&f);
}

/* Evaluates filter `method` at n ground points from `start` in steps of
 * `step`, with the shadow map and uniforms of the lab opened as app is. */
static void probe_line(const app_t *app, int method, const vec3 start, const vec3 step, int n, vec4 *out) {
    wire_t in = {0}, res;
    judge_lab_request(app, &in);
    wire_add(&in, "start", WIRE_BYTES, start, sizeof(vec3));
    wire_add(&in, "step", WIRE_BYTES, step, sizeof(vec3));
    wire_add(&in, "count", WIRE_BYTES, &n, sizeof n);
    wire_add(&in, "method", WIRE_BYTES, &method, sizeof method);
    judge_produce("filter_line", &in, &res);
    judge_get(&res, "results", out, sizeof(vec4) * (size_t)n);
    wire_free(&in), wire_free(&res);
}

/* Across the middle plate's shadow edge on the ground: lit far away, 0
 * inside, never rising while entering the shadow, and soft. */
static void check_profile(int method, const char *name) {
    app_t *app = judge_open(64, 64, "top", (const char *[]){"kernel=5", "radius=2", NULL});
    enum { N = 300 };
    /* From open ground at x = -1.1 to the middle of the shadow at x = 0.3. */
    vec3 start = {-1.1f, 0.0f, 0.1f}, step = {1.4f / N, 0.0f, 0.0f};
    static vec4 out[N];
    probe_line(app, method, start, step, N, out);
    float prev = 2.0f, rises = 0.0f;
    int soft = 0;
    for (int i = 0; i < N; i++) {
        float v = out[i][0];
        if (v > prev + 1e-3f) rises += v - prev;
        soft += v > 0.02f && v < 0.98f;
        prev = v;
    }
    cr_expect(out[0][0] > 0.999f, "%s: open ground away from any shadow has lit fraction %.3f, expected 1", name,
              out[0][0]);
    cr_expect(out[N - 1][0] < 0.001f, "%s: deep inside the plate's shadow the lit fraction is %.3f, expected 0", name,
              out[N - 1][0]);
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

Test(pcf, grid_profile_across_an_edge, .timeout = 60) { check_profile(2, "grid"); }

/* Poisson: at one shadow coordinate seen from many pixels (u_step = 0),
 * the rotation must vary the result; the radius must set the footprint; the
 * count must set the quantisation; and open ground / umbra stay 1 / 0. */
static void poisson_at(const char *radius, const char *count, float x, vec4 *out, int n) {
    char r[64], c[64];
    snprintf(r, sizeof r, "poisson_radius=%s", radius);
    snprintf(c, sizeof c, "poisson_count=%s", count);
    app_t *app = judge_open(64, 64, "top", (const char *[]){r, c, NULL});
    probe_line(app, 3, (vec3){x, 0.0f, 0.1f}, (vec3){0, 0, 0}, n, out);
    app_close(app);
}

/* The middle plate's shadow edge along +x (lit for x above it). */
static float middle_edge(void) {
    vec3 dir;
    lab05_light(NULL, dir, NULL);
    return lab05_plate_x[1] + 0.6f - (lab05_plate_height[1] + 0.02f) * dir[0] / dir[1];
}

Test(pcf, poisson_rotates_per_pixel, .timeout = 60) {
    enum { N = 64 };
    static vec4 out[N];
    poisson_at("4", "16", middle_edge() + 0.005f, out, N);
    int distinct = 0;
    float seen[N];
    for (int i = 0; i < N; i++) {
        bool dup = false;
        for (int k = 0; k < distinct; k++) dup |= fabsf(seen[k] - out[i][0]) < 1e-4f;
        if (!dup) seen[distinct++] = out[i][0];
    }
    cr_expect(distinct >= 4,
              "Poisson: one shadow-map point seen from %d different pixels gives only %d different results: rotate "
              "the disk by poisson_angle(pixel)",
              N, distinct);
}

Test(pcf, poisson_radius_and_count, .timeout = 60) {
    enum { N = 64 };
    static vec4 out[N];
    /* ~3 texels from the edge: a 1-texel disk sees only lit texels... */
    float x = middle_edge() + 0.028f;
    poisson_at("1", "16", x, out, N);
    for (int i = 0; i < N; i++)
        cr_assert(out[i][0] > 0.999f,
                  "Poisson, radius 1 texel, 3 texels from the shadow: lit fraction %.3f, expected 1 — are the disk's "
                  "points scaled by u_poisson_radius texels (u_texel)?",
                  out[i][0]);
    /* ... a 8-texel disk reaches into the shadow. */
    poisson_at("8", "16", x, out, N);
    int partial = 0;
    for (int i = 0; i < N; i++) partial += out[i][0] < 0.999f;
    cr_expect(partial > N / 2,
              "Poisson, radius 8 texels, 3 texels from the shadow: only %d of %d pixels see the "
              "shadow — is u_poisson_radius used?",
              partial, N);
    /* The count: with 5 samples every result is a multiple of 1/5. */
    poisson_at("6", "5", middle_edge() + 0.005f, out, N);
    for (int i = 0; i < N; i++)
        cr_assert(fabsf(out[i][0] * 5.0f - roundf(out[i][0] * 5.0f)) < 1e-3f,
                  "Poisson with poisson_count = 5 returned %.4f, not a multiple of 1/5: use u_poisson_count samples",
                  out[i][0]);
    /* Open ground and umbra. */
    poisson_at("4", "16", middle_edge() + 0.3f, out, 4);
    cr_expect(out[0][0] > 0.999f, "Poisson: open ground has lit fraction %.3f, expected 1", out[0][0]);
    poisson_at("4", "16", middle_edge() - 0.3f, out, 4);
    cr_expect(out[0][0] < 0.001f, "Poisson: deep in the umbra the lit fraction is %.3f, expected 0", out[0][0]);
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

Test(pcss, penumbra_matches_area_light, .timeout = 120) {
    /* The lab renders once (its shadow map), then pcss() is evaluated at
     * ground points on lines across each plate's shadow edge, and compared
     * with the visibility of a disk light ray-traced at the same points. */
    app_t *app = judge_open(64, 64, "top",
                            (const char *[]){"method=pcss", "kernel=7", "light_size=8", "shadow_map_size=2048", NULL});
    enum { N = 400 };
    mesh_cpu_t world;
    cr_assert(scene_world_mesh(app_scene(app), false, &world));
    rt_scene_t *rt = rt_create(&world);
    mesh_free(&world);
    vec3 dir;
    float alpha;
    lab05_light(app_params(app), dir, &alpha);
    float widths[LAB05_PLATES], refs[LAB05_PLATES];
    for (int k = 0; k < LAB05_PLATES; k++) {
        /* The shadow's edge along +x, from the plate's +x edge shifted by
         * the light's slant; the line runs from inside the shadow out. */
        float h = lab05_plate_height[k], edge = lab05_plate_x[k] + 0.6f - (h + 0.02f) * dir[0] / dir[1];
        vec3 start = {edge - 0.4f, 0.0f, 0.1f}, step = {0.8f / N, 0.0f, 0.0f};
        static vec4 out[N];
        probe_line(app, 4, start, step, N, out);
        float xs[N], got[N], ref[N];
        for (int i = 0; i < N; i++) {
            vec3 q = {start[0] + step[0] * (float)i, 0.0f, start[2]};
            xs[N - 1 - i] = q[0]; /* walk from the lit side into the shadow */
            got[N - 1 - i] = out[i][0];
            ref[N - 1 - i] = area_light_visibility(rt, q, dir, alpha);
        }
        for (int i = 0; i < N; i++) xs[i] = -xs[i];
        widths[k] = width_10_90(xs, got, N);
        refs[k] = width_10_90(xs, ref, N);
        cr_assert(isfinite(refs[k]), "test setup: no shadow edge found for plate %d", k);
    }
    rt_destroy(rt);
    for (int k = 0; k < LAB05_PLATES; k++)
        cr_expect(isfinite(widths[k]) && fabsf(widths[k] - refs[k]) <= 0.3f * refs[k],
                  "PCSS: below the plate %.1f above the ground the penumbra is %.3f wide (10%%-90%%), a ray-traced "
                  "area light of %g° gives %.3f (within 30%% expected)",
                  lab05_plate_height[k], widths[k], alpha, refs[k]);
    cr_expect(widths[0] < widths[1] && widths[1] < widths[2],
              "PCSS: the penumbra must widen with the distance between blocker and receiver: %.3f, %.3f, %.3f for "
              "heights 0.3, 0.9, 1.6",
              widths[0], widths[1], widths[2]);
    app_close(app);
}
