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
    split_case_t cases[6] = {{0.3f, 100.0f, 0.75f, 4}, {1.0f, 50.0f, 0.0f, 3}, {0.1f, 200.0f, 1.0f, 4},
                             {0.5f, 80.0f, 0.5f, 2},   {2.0f, 60.0f, 0.9f, 7}, {0.5f, 40.0f, 0.3f, 1}};
    wire_t in = {0}, out;
    wire_add(&in, "splits", WIRE_BYTES, cases, sizeof cases);
    judge_produce("splits", &in, &out);
    judge_get(&out, "splits", cases, sizeof cases);
    for (int k = 0; k < 6; k++) {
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

/* What the lab passes for a slice: its cross-sections at 8 distances from a
 * to b, clamped to the scene's box, so their hull is not the corners' hull
 * and a fit that reads only the first 8 points misses the rest. */
static void cross_sections(float yaw_deg, float a, float b, vec3 out[LAB04_FIT_POINTS]) {
    for (int k = 0; k < 8; k++) {
        vec3 c[8];
        float d = a * powf(b / a, (float)k / 7.0f);
        slice(yaw_deg, d, d, c);
        for (int i = 0; i < 4; i++) {
            out[4 * k + i][0] = glm_clamp(c[i][0], -7.0f, 7.0f);
            out[4 * k + i][1] = glm_clamp(c[i][1], 0.0f, 3.5f);
            out[4 * k + i][2] = glm_clamp(c[i][2], -105.0f, 5.0f);
        }
    }
}

/* The student's fit_cascade() for each of n fits (points and light set). */
static void fit(fit_case_t *fits, int n) {
    wire_t in = {0}, out;
    wire_add(&in, "fits", WIRE_BYTES, fits, sizeof(fit_case_t) * (size_t)n);
    judge_produce("fit", &in, &out);
    judge_get(&out, "fits", fits, sizeof(fit_case_t) * (size_t)n);
    wire_free(&in), wire_free(&out);
}

static void ndc_of(const mat4 m, const float *p, vec4 out) {
    glm_mat4_mulv((vec4 *)m, (vec4){p[0], p[1], p[2], 1.0f}, out);
    for (int k = 0; k < 3; k++) out[k] /= out[3];
}

static bool mat4_finite(const mat4 m) {
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++)
            if (!isfinite(m[c][r])) return false;
    return true;
}

/* One cascade: its box holds every point (tightly unless stabilised: a
 * texel of snapping is allowed then), looks along -light orthographically,
 * and its depth range reaches LAB04_CASTER_REACH past the point nearest the
 * light, on that side only. */
static void check_contains(const fit_case_t *fc, const char *what) {
    const float *light = fc->light;
    mat4 vp;
    glm_mat4_mul((vec4 *)fc->proj, (vec4 *)fc->view, vp);
    cr_assert(mat4_finite(vp),
              "%s: fit_cascade() gave a matrix with NaN or infinite entries (is the light view's up vector parallel "
              "to the light?)",
              what);
    float tol = fc->stabilize ? 2.0f / (float)fc->resolution + 1e-4f : 1e-4f, reach_x = 0.0f, reach_y = 0.0f;
    int nearest = 0;
    for (int i = 0; i < fc->count; i++) {
        const float *p = fc->points[i];
        vec4 c;
        ndc_of(vp, p, c);
        for (int k = 0; k < 3; k++)
            cr_assert(fabsf(c[k]) <= 1.0f + tol,
                      "%s: point %d of %d (%.2f, %.2f, %.2f) lands at NDC (%.3f, %.3f, %.3f): the box of "
                      "fit_cascade() must contain all `count` points",
                      what, i, fc->count, p[0], p[1], p[2], c[0], c[1], c[2]);
        reach_x = fmaxf(reach_x, fabsf(c[0])), reach_y = fmaxf(reach_y, fabsf(c[1]));
        if (glm_vec3_dot((float *)p, (float *)light) > glm_vec3_dot((float *)fc->points[nearest], (float *)light))
            nearest = i;
    }
    if (!fc->stabilize)
        cr_expect(reach_x >= 0.95f && reach_y >= 0.95f,
                  "%s: the points reach only NDC |x| %.3f, |y| %.3f of the box of fit_cascade(): without "
                  "stabilisation the box is fitted tightly to them in light space",
                  what, reach_x, reach_y);
    /* Along the light: the same image point, nearer to the light's side. */
    const float *p = fc->points[nearest];
    vec3 step, caster;
    glm_vec3_add((float *)p, (float *)light, step);
    vec4 a, b, c;
    ndc_of(vp, p, a), ndc_of(vp, step, b);
    cr_expect(fabsf(a[0] - b[0]) < 1e-4f && fabsf(a[1] - b[1]) < 1e-4f && b[2] < a[2],
              "%s: a step of 1 towards the light moves NDC (%.4f, %.4f, %.4f) to (%.4f, %.4f, %.4f): "
              "fit_cascade() must look along -light_dir, orthographically (same image point, smaller depth)",
              what, a[0], a[1], a[2], b[0], b[1], b[2]);
    glm_vec3_scale((float *)light, 0.99f * LAB04_CASTER_REACH, caster);
    glm_vec3_add(caster, (float *)p, caster);
    ndc_of(vp, caster, c);
    cr_expect(fabsf(c[2]) <= 1.0f + 1e-4f,
              "%s: a caster %.0f units towards the light from the slice's point nearest the light lands at NDC z "
              "%.2f, outside the depth range of fit_cascade(): reach LAB04_CASTER_REACH towards the light",
              what, 0.99f * LAB04_CASTER_REACH, c[2]);
}

Test(cascades, contain_their_slice) {
    /* Lights from several sides, down to grazing, and straight overhead. */
    vec3 lights[4] = {{0, 1, 0}};
    light_direction(120.0f, 35.0f, lights[0]);
    light_direction(200.0f, 60.0f, lights[1]);
    light_direction(45.0f, 10.0f, lights[2]);
    glm_vec3_copy((vec3){0.0f, 1.0f, 0.0f}, lights[3]);
    const float ranges[][2] = {{0.3f, 2.0f}, {2.0f, 9.0f}, {9.0f, 30.0f}, {30.0f, 100.0f}};
    enum { PER_LIGHT = 10 };
    static fit_case_t fits[4 * PER_LIGHT];
    memset(fits, 0, sizeof fits);
    for (int l = 0; l < 4; l++)
        for (int j = 0; j < PER_LIGHT; j++) {
            fit_case_t *fc = &fits[PER_LIGHT * l + j];
            glm_vec3_copy(lights[l], fc->light);
            fc->stabilize = j & 1;
            if (j < 8) { /* the corners of one slice, as in a four-cascade view */
                int k = j / 2;
                slice(17.0f * (float)k, ranges[k][0], ranges[k][1], fc->points);
                fc->count = 8, fc->resolution = 1024;
            } else { /* the lab's cross-sections, for a three-cascade map size */
                cross_sections(20.0f, 2.0f, 30.0f, fc->points);
                fc->count = LAB04_FIT_POINTS, fc->resolution = 1182;
            }
        }
    fit(fits, 4 * PER_LIGHT);
    for (int i = 0; i < 4 * PER_LIGHT; i++) {
        const fit_case_t *fc = &fits[i];
        const float *l = fc->light;
        int j = i % PER_LIGHT;
        char what[160];
        snprintf(what, sizeof what, "light (%.2f, %.2f, %.2f), %s %.1f..%.0f, resolution %d%s", l[0], l[1], l[2],
                 j < 8 ? "8 corners of slice" : "32 cross-section points of", j < 8 ? ranges[j / 2][0] : 2.0f,
                 j < 8 ? ranges[j / 2][1] : 30.0f, fc->resolution, fc->stabilize ? " (stabilised)" : "");
        check_contains(fc, what);
    }
}

/* The world origin's texel coordinate in a cascade's map, and the map's
 * scale (world units to NDC) across and up the image. */
static void origin_texel(const fit_case_t *fc, float out[2], float scale[2]) {
    mat4 vp;
    glm_mat4_mul((vec4 *)fc->proj, (vec4 *)fc->view, vp);
    for (int k = 0; k < 2; k++) {
        out[k] = (vp[3][k] + 1.0f) * 0.5f * (float)fc->resolution;
        scale[k] = sqrtf(vp[0][k] * vp[0][k] + vp[1][k] * vp[1][k] + vp[2][k] * vp[2][k]);
    }
}

Test(cascades, stabilised_grid_stays_fixed) {
    /* For maps of several sizes: a slice, then the camera moved (by a
     * fraction of a texel up to many texels) and turned (slightly, up to
     * right round). */
    static const int sizes[3] = {512, 1182, 2048};
    static const float moves[6] = {0.013f, 0.031f, 0.4f, 1.7f, 3.3f, 8.2f},
                       turns[6] = {0.4f, 2.0f, 5.0f, 30.0f, 90.0f, 180.0f};
    enum { PER_SIZE = 7 };
    static fit_case_t fits[3 * PER_SIZE];
    memset(fits, 0, sizeof fits);
    for (int s = 0; s < 3; s++)
        for (int k = 0; k < PER_SIZE; k++) {
            fit_case_t *fc = &fits[PER_SIZE * s + k];
            light_direction(s == 1 ? 200.0f : 120.0f, s == 1 ? 60.0f : 35.0f, fc->light);
            fc->resolution = sizes[s], fc->stabilize = 1, fc->count = 8;
            float dx = k ? moves[k - 1] : 0.0f, turn = k ? turns[k - 1] : 0.0f;
            slice(10.0f + turn, 9.0f, 30.0f, fc->points);
            for (int i = 0; i < 8; i++) fc->points[i][0] += dx, fc->points[i][2] -= 0.5f * dx;
        }
    fit(fits, 3 * PER_SIZE);
    for (int s = 0; s < 3; s++) {
        float t0[2], s0[2], t1[2], s1[2];
        origin_texel(&fits[PER_SIZE * s], t0, s0);
        cr_assert(isfinite(t0[0]) && isfinite(t0[1]) && s0[0] > 0.0f && s0[1] > 0.0f,
                  "stabilised cascade (%d-texel map): fit_cascade() gave a degenerate matrix", sizes[s]);
        for (int k = 1; k < PER_SIZE; k++) {
            origin_texel(&fits[PER_SIZE * s + k], t1, s1);
            float fx = t1[0] - t0[0] - roundf(t1[0] - t0[0]), fy = t1[1] - t0[1] - roundf(t1[1] - t0[1]);
            cr_expect(fabsf(s1[0] - s0[0]) <= 1e-5f * s0[0] && fabsf(s1[1] - s0[1]) <= 1e-5f * s0[1],
                      "stabilised cascade (%d-texel map): turning the camera by %.1f° changed the box's size "
                      "(scale %g x %g -> %g x %g): fit_cascade() must size it from the slice's bounding sphere",
                      sizes[s], turns[k - 1], s0[0], s0[1], s1[0], s1[1]);
            cr_expect(fabsf(fx) < 2e-2f && fabsf(fy) < 2e-2f,
                      "stabilised cascade (%d-texel map): moving the camera by %.3f units (and turning it %.1f°) "
                      "shifted the texel grid by a fraction of a texel (%.3f, %.3f): fit_cascade() must snap the "
                      "box's position to whole texels of the `resolution`-texel map, in a light space that does "
                      "not turn with the camera",
                      sizes[s], moves[k - 1], turns[k - 1], fx, fy);
        }
    }
}

/* ---- LiSPSM, probed directly ---------------------------------------------- */

/* An eye looking down the avenue, and the body the lab gives lispsm_matrix():
 * the view's cross-sections from a to b clamped to the scene's box, and the
 * same pushed LAB04_CASTER_REACH towards the light. */
static const vec3 probe_eye = {0.0f, 1.2f, 2.0f};

static void probe_case(lispsm_case_t *lc, const vec3 view_dir, const vec3 light, float a, float b, float n_override) {
    memset(lc, 0, sizeof *lc);
    glm_vec3_copy((float *)probe_eye, lc->eye);
    glm_vec3_copy((float *)view_dir, lc->view_dir);
    glm_vec3_copy((float *)light, lc->light);
    lc->z_near = a, lc->z_far = b, lc->n_override = n_override;
    vec3 right, up;
    glm_vec3_crossn(lc->view_dir, (vec3){0, 1, 0}, right);
    glm_vec3_cross(right, lc->view_dir, up);
    float ty = tanf(glm_rad(22.5f)), tx = ty * 16.0f / 9.0f;
    int n = 0;
    for (int k = 0; k < 8; k++) {
        float d = a * powf(b / a, (float)k / 7.0f);
        for (int i = 0; i < 4; i++, n++) {
            for (int c = 0; c < 3; c++)
                lc->body[n][c] = lc->eye[c] + lc->view_dir[c] * d + right[c] * (i & 1 ? tx : -tx) * d +
                                 up[c] * (i & 2 ? ty : -ty) * d;
            lc->body[n][0] = glm_clamp(lc->body[n][0], -7.0f, 7.0f);
            lc->body[n][1] = glm_clamp(lc->body[n][1], 0.0f, 3.5f);
            lc->body[n][2] = glm_clamp(lc->body[n][2], -105.0f, 5.0f);
        }
    }
    for (int i = 0; i < n; i++) {
        glm_vec3_copy(lc->body[i], lc->body[n + i]);
        glm_vec3_muladds((float *)light, LAB04_CASTER_REACH, lc->body[n + i]);
    }
    lc->count = 2 * n;
}

/* How far a unit step moves a point in the map's image (NDC x, y). */
static float image_step(const mat4 m, const float *p, const float *dir) {
    vec3 q;
    glm_vec3_add((float *)p, (float *)dir, q);
    vec4 a, b;
    ndc_of(m, p, a), ndc_of(m, q, b);
    return hypotf(b[0] - a[0], b[1] - a[1]);
}

static void check_lispsm(const lispsm_case_t *lc, const char *what) {
    const float *l = lc->light, *v = lc->view_dir;
    cr_assert(mat4_finite(lc->out), "%s: lispsm_matrix() gave a matrix with NaN or infinite entries", what);
    float lim_x = 0.0f, lim_y = 0.0f;
    vec3 centroid = {0};
    for (int i = 0; i < lc->count; i++) {
        vec4 c;
        ndc_of(lc->out, lc->body[i], c);
        cr_assert(c[3] > 0.0f && fabsf(c[0]) <= 1.001f && fabsf(c[1]) <= 1.001f && fabsf(c[2]) <= 1.001f,
                  "%s: body point %d (%.2f, %.2f, %.2f) lands at NDC (%.3f, %.3f, %.3f), w %.3g: the matrix of "
                  "lispsm_matrix() must map the whole body into the clip cube, in front of the warp's centre",
                  what, i, lc->body[i][0], lc->body[i][1], lc->body[i][2], c[0], c[1], c[2], c[3]);
        lim_x = fmaxf(lim_x, fabsf(c[0])), lim_y = fmaxf(lim_y, fabsf(c[1]));
        glm_vec3_muladds((float *)lc->body[i], 1.0f / (float)lc->count, centroid);
    }
    cr_expect(lim_x >= 0.95f && lim_y >= 0.95f,
              "%s: the body reaches only NDC |x| %.3f, |y| %.3f: lispsm_matrix() must fit the warped body into "
              "the map tightly",
              what, lim_x, lim_y);
    /* The map's depth is the light direction: a step towards the light keeps
     * the image point and lowers the depth. */
    vec3 q;
    glm_vec3_add(centroid, (float *)l, q);
    vec4 a, b;
    ndc_of(lc->out, centroid, a), ndc_of(lc->out, q, b);
    cr_expect(fabsf(a[0] - b[0]) < 1e-4f && fabsf(a[1] - b[1]) < 1e-4f && b[2] < a[2],
              "%s: a step of 1 towards the light moves NDC (%.4f, %.4f, %.4f) to (%.4f, %.4f, %.4f): the map's "
              "image axes of lispsm_matrix() must be across the light (the warp's x and depth), its depth along "
              "the light",
              what, a[0], a[1], a[2], b[0], b[1], b[2]);
    /* The warp's axis: the view direction projected perpendicular to the
     * light (any perpendicular when the two are parallel). */
    float cos_g = glm_vec3_dot((float *)v, (float *)l), sin_g = sqrtf(fmaxf(1.0f - cos_g * cos_g, 0.0f));
    vec3 axis, across;
    glm_vec3_copy((float *)v, axis);
    glm_vec3_muladds((float *)l, -cos_g, axis);
    if (glm_vec3_norm(axis) < 1e-6f) glm_vec3_cross((float *)l, (vec3){1, 0, 0}, axis);
    glm_vec3_normalize(axis);
    glm_vec3_crossn((float *)l, axis, across);
    float lo = INFINITY, hi = -INFINITY;
    for (int i = 0; i < lc->count; i++) {
        float t = glm_vec3_dot((float *)lc->body[i], axis);
        lo = fminf(lo, t), hi = fmaxf(hi, t);
    }
    float depth = hi - lo, mid = glm_vec3_dot(centroid, axis);
    float n_want =
        lc->n_override > 0.0f ? lc->n_override : (lc->z_near + sqrtf(lc->z_near * lc->z_far)) / fmaxf(sin_g, 1e-6f);
    if (n_want <= 20.0f * depth) {
        /* A step across the axis shrinks in the image as 1 / (n + distance
         * from the body's near end): its ratio between the ends gives n. */
        vec3 p_near, p_far;
        glm_vec3_copy(centroid, p_near), glm_vec3_copy(centroid, p_far);
        glm_vec3_muladds(axis, lo - mid, p_near);
        glm_vec3_muladds(axis, hi - mid, p_far);
        float ratio = image_step(lc->out, p_near, across) / image_step(lc->out, p_far, across);
        float n_est = ratio > 1.0f ? depth / (ratio - 1.0f) : -1.0f;
        cr_expect(fabsf(n_est - n_want) <= 0.1f * n_want + 0.5f,
                  "%s: across the warp's axis the map's scale changes %.3fx from the body's near end to its far "
                  "end (%.1f units along the axis): a near distance n of %.2f, expected %.2f (%s) in "
                  "lispsm_matrix()",
                  what, ratio, depth, n_est, n_want,
                  lc->n_override > 0.0f ? "n_override" : "n_opt from z_near, z_far and sin gamma");
    } else {
        /* n -> infinity: a uniform map, the same scale everywhere. */
        vec3 dirs[2];
        glm_vec3_copy(axis, dirs[0]), glm_vec3_copy(across, dirs[1]);
        for (int d = 0; d < 2; d++) {
            float smin = INFINITY, smax = 0.0f;
            for (int i = 0; i < lc->count; i++) {
                float s = image_step(lc->out, lc->body[i], dirs[d]);
                smin = fminf(smin, s), smax = fmaxf(smax, s);
            }
            cr_expect(smax < 1.06f * smin,
                      "%s: with the light (almost) along the view, n_opt is %.3g, so the map must be (nearly) "
                      "uniform, but its scale varies %.3fx over the body: lispsm_matrix() must fade to an "
                      "orthographic map as gamma -> 0",
                      what, n_want, smax / smin);
        }
    }
}

Test(lispsm, warp_probe) {
    vec3 custom, behind, facing, grazing, off, view = {0.0f, -0.08f, -1.0f}, back;
    glm_vec3_normalize(view);
    glm_vec3_negate_to(view, back);
    /* Looking straight down -z, the view and a light along it are exact in
     * floats: the projected axis is exactly zero. */
    vec3 ahead = {0.0f, 0.0f, -1.0f}, behind_z = {0.0f, 0.0f, 1.0f};
    light_direction(120.0f, 35.0f, custom);
    light_direction(5.0f, 25.0f, behind);   /* towards +z: behind the eye, which looks along -z */
    light_direction(175.0f, 30.0f, facing); /* ahead of the eye, shining back at it */
    light_direction(180.0f, 8.0f, grazing);
    /* Half a degree off the view direction. */
    glm_vec3_copy(view, off);
    glm_vec3_muladds((vec3){1, 0, 0}, tanf(glm_rad(0.5f)), off);
    glm_vec3_normalize(off);
    struct {
        const char *name;
        const float *view, *light;
        float a, b, n_override;
    } cases[] = {
        {"custom light", view, custom, 0.3f, 100.0f, 0},
        {"light behind", view, behind, 0.3f, 100.0f, 0},
        {"light facing", view, facing, 0.3f, 100.0f, 0},
        {"grazing light", view, grazing, 0.3f, 100.0f, 0},
        {"custom light", view, custom, 0.3f, 100.0f, 5.0f},
        {"custom light", view, custom, 0.3f, 100.0f, 40.0f},
        {"light behind", view, behind, 0.3f, 7.27f, 0},
        {"light behind", view, behind, 7.27f, 16.65f, 0},
        {"light facing", view, facing, 16.65f, 40.0f, 0},
        {"light along the view", view, view, 0.3f, 100.0f, 0},
        {"light against the view", view, back, 0.3f, 100.0f, 0},
        {"light 0.5° off the view", view, off, 0.3f, 100.0f, 0},
        {"view along -z, light exactly along it", ahead, ahead, 0.3f, 100.0f, 0},
        {"view along -z, light exactly against it", ahead, behind_z, 0.3f, 100.0f, 0},
    };
    enum { N = sizeof cases / sizeof cases[0] };
    static lispsm_case_t lc[N];
    for (int k = 0; k < N; k++)
        probe_case(&lc[k], cases[k].view, cases[k].light, cases[k].a, cases[k].b, cases[k].n_override);
    wire_t in = {0}, out;
    wire_add(&in, "lispsm", WIRE_BYTES, lc, sizeof lc);
    judge_produce("lispsm", &in, &out);
    judge_get(&out, "lispsm", lc, sizeof lc);
    wire_free(&in), wire_free(&out);
    for (int k = 0; k < N; k++) {
        char what[160];
        snprintf(what, sizeof what, "%s, z %.2f..%.2f, n_override %g", cases[k].name, cases[k].a, cases[k].b,
                 cases[k].n_override);
        check_lispsm(&lc[k], what);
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
              "ground, the uniform map %.2f / %.2f; at least 2x smaller expected. Measured at 480 x 270, the "
              "avenue camera, stabilize off (the README's table is at 640 x 360, so its numbers are larger). Look "
              "at the aliasing view",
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
                  "%d wrongly shadowed, %d wrongly lit. See %s, and the overview view: does each "
                  "light frustum cover its slice?",
                  method, cases[k], 100.0 * s.agreement, s.compared, s.wrongly_shadowed, s.wrongly_lit,
                  report_path(name, "difference"));
        app_close(app);
    }
}

Test(masks, cascades, .timeout = 120) { check_method("cascades"); }
Test(masks, lispsm, .timeout = 120) { check_method("lispsm"); }
Test(masks, both, .timeout = 120) { check_method("both"); }
