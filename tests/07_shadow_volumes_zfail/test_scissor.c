/* Lab 07 — graded tests of the going-further task: light_scissor(), the
 * screen rectangle that a point light reaching a ball of some radius can
 * change. The truth is sampled, not solved: the ball's part in front of the
 * near plane projects to a convex region whose outline comes from two
 * circles — where the eye's rays graze the sphere (the tangent cone's
 * circle of contact) and where the near plane cuts it — so the bounds of
 * thousands of their points (and of points all over the sphere), each
 * projected through the case's own matrices, are the region's bounds to
 * well under a hundredth of a pixel. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <criterion/criterion.h>

#include "cases.h"
#include "judge.h"
#include "student.h"
#include "world.h"

#define CONTOUR_SAMPLES 8192
#define SURFACE_SAMPLES 4096
/* How far (pixels) the student's rectangle may fall short of the sampled
 * bounds (float rounding), and what no case comes nearer than to a
 * viewport edge or to one of the near plane's cases (so that the answer is
 * never a matter of rounding). */
#define CONTAIN_EPS 0.05
#define EDGE_MARGIN 0.1
#define NEAR_MARGIN 0.01

/* The part of the ball in front of the near plane, projected: its bounds
 * in window pixels (from the bottom-left), not cut to the viewport. */
typedef struct region_t {
    bool any; /* some of the ball is in front of the near plane */
    double lo[2], hi[2];
} region_t;

static void eye_space(const scissor_case_t *k, double c[3]) {
    for (int r = 0; r < 3; r++)
        c[r] = (double)k->view[0][r] * k->light[0] + (double)k->view[1][r] * k->light[1] +
               (double)k->view[2][r] * k->light[2] + (double)k->view[3][r];
}

static void add_point(const scissor_case_t *k, const double p[3], region_t *g) {
    if (p[2] > -(double)k->znear) return;
    double clip[4];
    for (int r = 0; r < 4; r++)
        clip[r] = (double)k->proj[0][r] * p[0] + (double)k->proj[1][r] * p[1] + (double)k->proj[2][r] * p[2] +
                  (double)k->proj[3][r];
    const int size[2] = {k->width, k->height};
    for (int a = 0; a < 2; a++) {
        double w = (clip[a] / clip[3] + 1.0) * 0.5 * size[a];
        if (!g->any || w < g->lo[a]) g->lo[a] = w;
        if (!g->any || w > g->hi[a]) g->hi[a] = w;
    }
    g->any = true;
}

/* Points of the circle with this centre and radius in the plane normal to axis (unit). */
static void add_circle(const scissor_case_t *k, const double centre[3], double radius, const double axis[3],
                       region_t *g) {
    double e1[3], e2[3], t[3] = {1, 0, 0};
    if (fabs(axis[0]) > 0.7) t[0] = 0, t[1] = 1;
    e1[0] = axis[1] * t[2] - axis[2] * t[1], e1[1] = axis[2] * t[0] - axis[0] * t[2],
    e1[2] = axis[0] * t[1] - axis[1] * t[0];
    double n = sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
    for (int i = 0; i < 3; i++) e1[i] /= n;
    e2[0] = axis[1] * e1[2] - axis[2] * e1[1], e2[1] = axis[2] * e1[0] - axis[0] * e1[2],
    e2[2] = axis[0] * e1[1] - axis[1] * e1[0];
    for (int s = 0; s < CONTOUR_SAMPLES; s++) {
        double a = 2.0 * GLM_PI * s / CONTOUR_SAMPLES, p[3];
        for (int i = 0; i < 3; i++) p[i] = centre[i] + radius * (cos(a) * e1[i] + sin(a) * e2[i]);
        add_point(k, p, g);
    }
}

static region_t ball_region(const scissor_case_t *k) {
    region_t g = {0};
    double c[3], r = k->radius, n = k->znear;
    eye_space(k, c);
    double l2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2], l = sqrt(l2);
    /* The circle of contact of the cone from the eye (outside the ball). */
    if (l > r) {
        double centre[3], axis[3] = {c[0] / l, c[1] / l, c[2] / l};
        for (int i = 0; i < 3; i++) centre[i] = c[i] * (1.0 - r * r / l2);
        add_circle(k, centre, r * sqrt(l2 - r * r) / l, axis, &g);
    }
    /* Where the near plane cuts the sphere. */
    if (fabs(c[2] + n) < r) {
        double centre[3] = {c[0], c[1], -n}, axis[3] = {0, 0, 1};
        add_circle(k, centre, sqrt(r * r - (c[2] + n) * (c[2] + n)), axis, &g);
    }
    /* The sphere itself (a Fibonacci spiral): inside the outline, a check on it. */
    for (int s = 0; s < SURFACE_SAMPLES; s++) {
        double z = 1.0 - 2.0 * (s + 0.5) / SURFACE_SAMPLES, rho = sqrt(1.0 - z * z), a = s * GLM_PI * (3.0 - sqrt(5.0));
        double p[3] = {c[0] + r * rho * cos(a), c[1] + r * rho * sin(a), c[2] + r * z};
        add_point(k, p, &g);
    }
    return g;
}

/* ---- cases ------------------------------------------------------------------------------ */

static float rnd(uint32_t *seed, float lo, float hi) {
    *seed = *seed * 1664525u + 1013904223u;
    return lo + (hi - lo) * (float)(*seed >> 8) / 16777216.0f;
}

static const int sizes[][2] = {{400, 225}, {640, 360}, {333, 197}, {256, 256}, {300, 500}};
static const float nears[] = {0.05f, 0.1f, 0.37f, 1.5f};

/* A random eye (never looking straight up or down) and its projection. */
static void random_camera(uint32_t *seed, int i, scissor_case_t *k) {
    vec3 eye = {rnd(seed, -6, 6), rnd(seed, 0.5f, 4), rnd(seed, -6, 6)}, forward, at;
    do {
        for (int j = 0; j < 3; j++) forward[j] = rnd(seed, -1, 1);
    } while (glm_vec3_norm(forward) < 0.1f || fabsf(forward[1]) > 0.8f * glm_vec3_norm(forward));
    glm_vec3_add(eye, forward, at);
    glm_lookat(eye, at, (vec3){0, 1, 0}, k->view);
    k->width = sizes[i % 5][0], k->height = sizes[i % 5][1];
    k->znear = nears[(i / 5) % 4];
    glm_perspective(glm_rad(rnd(seed, 35, 90)), (float)k->width / (float)k->height, k->znear, i % 2 ? 100.0f : 1e5f,
                    k->proj);
}

/* The light at eye-space point c (through the inverse of the case's view). */
static void place_light(scissor_case_t *k, const vec3 c) {
    mat4 inv;
    vec4 w;
    glm_mat4_inv(k->view, inv);
    glm_mat4_mulv(inv, (vec4){c[0], c[1], c[2], 1.0f}, w);
    glm_vec3_copy(w, k->light);
}

/* The eye-space point that projects to ndc (u, v) at depth d. */
static void at_ndc(const scissor_case_t *k, float u, float v, float d, vec3 out) {
    out[0] = u * d / k->proj[0][0], out[1] = v * d / k->proj[1][1], out[2] = -d;
}

enum { WHOLLY_IN_FRONT, REACHES_NEAR, WHOLLY_BEHIND };

static int near_class(const scissor_case_t *k) {
    double c[3];
    eye_space(k, c);
    return c[2] + k->radius <= -(double)k->znear   ? WHOLLY_IN_FRONT
           : c[2] - k->radius >= -(double)k->znear ? WHOLLY_BEHIND
                                                   : REACHES_NEAR;
}

/* Whether the case's answer is no matter of rounding: the ball clear of
 * the near plane's cases, its projection's bounds clear of the viewport's
 * edges. */
static bool clear_case(const scissor_case_t *k) {
    double c[3], n = k->znear;
    eye_space(k, c);
    if (fabs(c[2] + k->radius + n) < NEAR_MARGIN || fabs(c[2] - k->radius + n) < NEAR_MARGIN) return false;
    region_t g = ball_region(k);
    const int size[2] = {k->width, k->height};
    for (int a = 0; a < 2 && g.any; a++)
        if (fabs(g.lo[a]) < EDGE_MARGIN || fabs(g.lo[a] - size[a]) < EDGE_MARGIN || fabs(g.hi[a]) < EDGE_MARGIN ||
            fabs(g.hi[a] - size[a]) < EDGE_MARGIN)
            return false;
    return true;
}

/* The region cut to the viewport; false if nothing of it is on screen. */
static bool on_screen(const scissor_case_t *k, const region_t *g, double lo[2], double hi[2]) {
    const int size[2] = {k->width, k->height};
    if (!g->any) return false;
    for (int a = 0; a < 2; a++) {
        lo[a] = fmax(g->lo[a], 0.0), hi[a] = fmin(g->hi[a], size[a]);
        if (hi[a] <= lo[a]) return false;
    }
    return true;
}

/* Balls wholly in front of the near plane: on screen, across its edges, off it. */
static int tight_cases(scissor_case_t *out, int max) {
    uint32_t seed = 0x5c155012u;
    int n = 0;
    /* Two chosen ones: straight ahead, and large in a corner just past the
     * near plane, where perspective widens the ball's image most. */
    scissor_case_t k = {0};
    random_camera(&seed, 0, &k);
    vec3 c;
    k.radius = 1.0f;
    at_ndc(&k, 0.0f, 0.0f, 6.0f, c);
    place_light(&k, c);
    out[n++] = k;
    random_camera(&seed, 7, &k);
    k.radius = 1.2f;
    at_ndc(&k, 0.8f, 0.75f, k.znear + 1.3f, c);
    place_light(&k, c);
    out[n++] = k;
    for (int i = 0; i < n; i++)
        cr_assert(near_class(&out[i]) == WHOLLY_IN_FRONT && clear_case(&out[i]),
                  "test setup: chosen case %d is not clearly in front of the near plane and of the viewport's edges",
                  i);
    while (n < max) {
        k = (scissor_case_t){0};
        random_camera(&seed, n, &k);
        k.radius = rnd(&seed, 0.2f, 4.0f);
        /* Off screen, across an edge, on it (the last further off, to fit). */
        float t = rnd(&seed, 0, 1), d = k.znear + k.radius + (n % 5 >= 3 ? 2.0f : 0.03f) + 25.0f * t * t;
        float reach = n % 5 == 0 ? 4.0f : n % 5 <= 2 ? 1.5f : 0.6f;
        float u = rnd(&seed, -reach, reach), v = rnd(&seed, -reach, reach);
        if (n % 5 == 0 && fabsf(u) < 1.5f && fabsf(v) < 1.5f) u = u < 0 ? u - 1.5f : u + 1.5f;
        at_ndc(&k, u, v, d, c);
        place_light(&k, c);
        if (near_class(&k) == WHOLLY_IN_FRONT && clear_case(&k)) out[n++] = k;
    }
    return n;
}

/* Balls reaching the near plane (cut by it ahead, holding the eye, beside
 * the eye) and wholly behind it. */
static int near_cases(scissor_case_t *out, int max) {
    uint32_t seed = 0x2ea7b1a5u;
    int n = 0;
    while (n < max) {
        scissor_case_t k = {0};
        random_camera(&seed, n, &k);
        vec3 c;
        float r = rnd(&seed, 0.3f, 4.0f);
        switch (n % 5) {
        case 0: /* the near plane cuts it ahead */
            at_ndc(&k, rnd(&seed, -1.5f, 1.5f), rnd(&seed, -1.5f, 1.5f), k.znear + rnd(&seed, -0.95f, 0.95f) * r, c);
            break;
        case 1: /* the eye inside */
            for (int j = 0; j < 3; j++) c[j] = rnd(&seed, -0.55f, 0.55f) * r;
            break;
        case 2: { /* beside the eye, across the eye's plane */
            float a = rnd(&seed, 0, 2 * GLM_PIf), s = r + rnd(&seed, 0.1f, 2.0f);
            c[0] = s * cosf(a), c[1] = s * sinf(a), c[2] = rnd(&seed, -0.8f, 0.8f) * r;
            break;
        }
        case 3: /* behind the eye */
            at_ndc(&k, rnd(&seed, -2, 2), rnd(&seed, -2, 2), -(r + rnd(&seed, 0.05f, 5.0f)), c);
            break;
        default: /* small, between the eye and the near plane */
            k.znear = 1.5f;
            glm_perspective(2.0f * atanf(1.0f / k.proj[1][1]), (float)k.width / (float)k.height, k.znear, 100.0f,
                            k.proj);
            r = rnd(&seed, 0.1f, 0.6f);
            at_ndc(&k, rnd(&seed, -1, 1), rnd(&seed, -1, 1), rnd(&seed, r + 0.02f, k.znear - r - 0.02f), c);
            break;
        }
        k.radius = r;
        place_light(&k, c);
        int cls = near_class(&k);
        if (cls != WHOLLY_IN_FRONT && clear_case(&k) && (cls == WHOLLY_BEHIND) == (n % 5 >= 3)) out[n++] = k;
    }
    return n;
}

/* ---- verdicts ---------------------------------------------------------------------------- */

typedef struct verdict_t {
    int wrong;
    char first[1400];
} verdict_t;

static void describe(const scissor_case_t *k, const region_t *g, char *out, size_t size) {
    double c[3];
    eye_space(k, c);
    int len =
        snprintf(out, size,
                 "a light at (%g, %g, %g) reaching %g units — (%.3g, %.3g, %.3g) in eye space — seen with "
                 "near %g in a %d x %d viewport",
                 k->light[0], k->light[1], k->light[2], k->radius, c[0], c[1], c[2], k->znear, k->width, k->height);
    if (g->any && len > 0 && (size_t)len < size)
        snprintf(out + len, size - (size_t)len,
                 "; the part in front of the near plane projects to x %.2f .. %.2f, y %.2f .. %.2f (window pixels "
                 "from the bottom-left, before cutting to the viewport)",
                 g->lo[0], g->hi[0], g->lo[1], g->hi[1]);
}

static void fail(verdict_t *v, const scissor_case_t *k, const region_t *g, const scissor_case_t *got,
                 const char *what) {
    if (v->wrong++ > 0) return;
    char d[700];
    describe(k, g, d, sizeof d);
    snprintf(v->first, sizeof v->first, "%s: %s; light_scissor returned %s (x %d, y %d, w %d, h %d)", d, what,
             got->answer ? "true" : "false", got->rect[0], got->rect[1], got->rect[2], got->rect[3]);
}

/* One answer against the truth. tight: the ball is wholly in front of the
 * near plane, so the rectangle must be the region's, at most a pixel more
 * each way; otherwise any rectangle that holds the region will do. */
static void check_case(const scissor_case_t *k, const scissor_case_t *got, verdict_t *v) {
    region_t g = ball_region(k);
    int cls = near_class(k);
    double lo[2], hi[2];
    bool visible = cls != WHOLLY_BEHIND && on_screen(k, &g, lo, hi);
    const int *r = got->rect;
    char what[400];
    if (!got->answer) {
        if (visible) {
            snprintf(what, sizeof what,
                     "%s part of it is on screen, so there are pixels to light (true, with a rectangle)",
                     cls == REACHES_NEAR ? "it reaches the near plane and" : "");
            fail(v, k, &g, got, what);
        } else if (r[0] || r[1] || r[2] || r[3]) {
            fail(v, k, &g, got, "nothing to light; the rectangle must then be (0, 0, 0, 0)");
        }
        return;
    }
    if (cls == WHOLLY_BEHIND) {
        fail(v, k, &g, got, "the ball is wholly behind the near plane: nothing it lights can be seen (false)");
        return;
    }
    if (r[2] <= 0 || r[3] <= 0 || r[0] < 0 || r[1] < 0 || (long long)r[0] + r[2] > k->width ||
        (long long)r[1] + r[3] > k->height) {
        fail(v, k, &g, got,
             "true needs a rectangle of pixels inside the viewport (w, h > 0; cut to 0 .. width, 0 .. height)");
        return;
    }
    if (!visible) {
        if (cls == WHOLLY_IN_FRONT) fail(v, k, &g, got, "its projection misses the viewport: nothing to light (false)");
        return; /* reaching the near plane: a rectangle that lights nothing extra is allowed */
    }
    int want[4] = {(int)floor(lo[0]), (int)floor(lo[1]), (int)ceil(hi[0]), (int)ceil(hi[1])};
    int got_lo[2] = {r[0], r[1]}, got_hi[2] = {r[0] + r[2], r[1] + r[3]};
    for (int a = 0; a < 2; a++) {
        if (got_lo[a] > lo[a] + CONTAIN_EPS || got_hi[a] < hi[a] - CONTAIN_EPS) {
            snprintf(what, sizeof what,
                     "the rectangle must hold every pixel the ball can reach on screen, %c %d .. %d (the region cut "
                     "to the viewport, rounded outwards), but it covers %c %d .. %d",
                     "xy"[a], want[a], want[a + 2], "xy"[a], got_lo[a], got_hi[a]);
            fail(v, k, &g, got, what);
            return;
        }
        if (cls == WHOLLY_IN_FRONT && (got_lo[a] < want[a] - 1 || got_hi[a] > want[a + 2] + 1)) {
            snprintf(what, sizeof what,
                     "the ball is wholly in front of the near plane, so the rectangle is its projection's: %c %d .. "
                     "%d (one pixel more each way is accepted), but it covers %c %d .. %d",
                     "xy"[a], want[a], want[a + 2], "xy"[a], got_lo[a], got_hi[a]);
            fail(v, k, &g, got, what);
            return;
        }
    }
}

static void run_cases(const char *what, scissor_case_t *cases, int n) {
    wire_t in = {0}, out;
    wire_add(&in, "cases", WIRE_BYTES, cases, sizeof(scissor_case_t) * (size_t)n);
    judge_produce("scissor", &in, &out);
    static scissor_case_t got[SCISSOR_MAX_CASES];
    judge_get(&out, "cases", got, sizeof(scissor_case_t) * (size_t)n);
    wire_free(&in), wire_free(&out);
    verdict_t v = {0};
    for (int i = 0; i < n; i++) check_case(&cases[i], &got[i], &v);
    cr_expect(v.wrong == 0, "light_scissor(): %d of %d %s got a wrong answer; the first: %s", v.wrong, n, what,
              v.first);
}

/* The lab's own cases: each camera preset with the default point light
 * and reach, sorted by whether the ball reaches the near plane. */
static int preset_cases(scissor_case_t *out, bool wholly_in_front) {
    int n = 0;
    float reach = 0.0f;
    for (int i = 0; i < lab_world.param_count; i++)
        if (!strcmp(lab_world.params[i].name, "light_reach")) reach = lab_world.params[i].def;
    cr_assert(reach > 0.0f, "test setup: the lab has no light_reach parameter");
    for (int p = 0; p < lab_world.preset_count; p++) {
        app_t *app = judge_open(400, 225, lab_world.presets[p].name, NULL);
        const app_camera_t *cam = app_camera(app);
        vol_light_t l;
        lab07_light(app, &l);
        scissor_case_t k = {.radius = reach, .znear = cam->znear, .width = 400, .height = 225};
        glm_vec3_copy(l.vector, k.light);
        glm_mat4_copy((vec4 *)cam->view, k.view);
        glm_mat4_copy((vec4 *)cam->proj, k.proj);
        app_close(app);
        if ((near_class(&k) == WHOLLY_IN_FRONT) == wholly_in_front && clear_case(&k)) out[n++] = k;
    }
    return n;
}

#define TIGHT_CASES 160
#define NEAR_CASES  90

Test(scissor, tight_rectangle) {
    static scissor_case_t cases[TIGHT_CASES + 8];
    int n = preset_cases(cases, true);
    n += tight_cases(cases + n, TIGHT_CASES);
    int kinds[3] = {0}; /* on screen, across an edge, off it */
    for (int i = 0; i < n; i++) {
        region_t g = ball_region(&cases[i]);
        double lo[2], hi[2];
        bool inside = g.lo[0] >= 0 && g.lo[1] >= 0 && g.hi[0] <= cases[i].width && g.hi[1] <= cases[i].height;
        kinds[!on_screen(&cases[i], &g, lo, hi) ? 2 : inside ? 0 : 1]++;
    }
    cr_assert(kinds[0] >= 40 && kinds[1] >= 30 && kinds[2] >= 15,
              "test setup: the cases must include balls on screen (%d), across its edges (%d) and off it (%d)",
              kinds[0], kinds[1], kinds[2]);
    run_cases("balls wholly in front of the near plane", cases, n);
}

Test(scissor, near_plane_and_behind) {
    static scissor_case_t cases[NEAR_CASES + 8];
    int n = preset_cases(cases, false);
    n += near_cases(cases + n, NEAR_CASES);
    int visible = 0, behind = 0;
    for (int i = 0; i < n; i++) {
        region_t g = ball_region(&cases[i]);
        double lo[2], hi[2];
        behind += near_class(&cases[i]) == WHOLLY_BEHIND;
        visible += near_class(&cases[i]) == REACHES_NEAR && on_screen(&cases[i], &g, lo, hi);
    }
    cr_assert(visible >= 25 && behind >= 25,
              "test setup: the cases must include balls reaching the near plane on screen (%d) and wholly behind "
              "it (%d)",
              visible, behind);
    run_cases("balls reaching the near plane or behind it", cases, n);
}
