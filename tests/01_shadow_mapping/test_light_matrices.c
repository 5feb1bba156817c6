/* Lab 01 — graded tests of light_matrices() (student.c), from the definition:
 * every corner of the bounds (and every vertex of the scene) must land
 * inside the light's clip volume, the volume must be tight (the corners fill
 * the map and the depth range), and the light must look the right way —
 * for the lab's scene and for boxes and targets of other sizes and places,
 * so that nothing of the lab's defaults can stand in for the inputs. The
 * producer only calls light_matrices(); the checks run here. These tests use
 * no shader, so a shader error does not cost their points. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>

#include <criterion/criterion.h>

#include "judge.h"
#include "shadelab/log.h"
#include "student.h"
#include "world.h"

typedef struct fixture_t {
    app_t *app;
    mesh_cpu_t world;
    mesh_bounds_t bounds;
} fixture_t;

static fixture_t fx;

static void setup(void) {
    fx.app = judge_open(64, 64, NULL, NULL);
    cr_assert(scene_world_mesh(app_scene(fx.app), false, &fx.world));
    fx.bounds = lab01_bounds(app_scene(fx.app));
}

static void teardown(void) {
    mesh_free(&fx.world);
    app_close(fx.app);
}

TestSuite(light_matrices, .init = setup, .fini = teardown, .timeout = 30);

/* The light the lab builds from parameter assignments (NULL-terminated). */
static light_t light_from(const char *const *sets) {
    par_set_t params;
    cr_assert(par_init(&params, lab_world.params, lab_world.param_count));
    for (int i = 0; sets[i]; i++) cr_assert(par_set_string(&params, sets[i]), "%s", log_last_error());
    light_t l;
    lab01_light(&params, &l);
    return l;
}

/* What the student's light_matrices() gives for each of n lights within bounds. */
static void matrices(const light_t *lights, const mesh_bounds_t *bounds, int n, mat4 *views, mat4 *projs) {
    wire_t in = {0}, out;
    wire_add(&in, "lights", WIRE_BYTES, lights, sizeof(light_t) * (size_t)n);
    wire_add(&in, "bounds", WIRE_BYTES, bounds, sizeof *bounds);
    judge_produce("light_matrices", &in, &out);
    int nv, np;
    const mat4 *v, *p;
    judge_get_array(&out, "views", sizeof(mat4), &v, &nv);
    judge_get_array(&out, "projs", sizeof(mat4), &p, &np);
    cr_assert(nv == n && np == n, "the lab's process sent %d / %d matrices for %d lights", nv, np, n);
    memcpy(views, v, sizeof(mat4) * (size_t)n);
    memcpy(projs, p, sizeof(mat4) * (size_t)n);
    wire_free(&in), wire_free(&out);
}

#define WHERE "(light_matrices() in student.c)"

static void to_clip(const mat4 view, const mat4 proj, const vec3 p, vec4 out) {
    mat4 vp;
    glm_mat4_mul((vec4 *)proj, (vec4 *)view, vp);
    glm_mat4_mulv(vp, (vec4){p[0], p[1], p[2], 1.0f}, out);
}

static bool finite_matrix(const mat4 m) {
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++)
            if (!isfinite(m[c][r])) return false;
    return true;
}

/* A reproducible stream of numbers in [0, 1) (the same boxes every run). */
static float next_uniform(uint32_t *state) {
    *state = *state * 1664525u + 1013904223u;
    return (float)(*state >> 8) / 16777216.0f;
}
static float uniform_in(uint32_t *state, float lo, float hi) { return lo + (hi - lo) * next_uniform(state); }

static void corner(const mesh_bounds_t *b, int i, vec3 out) {
    out[0] = i & 1 ? b->max[0] : b->min[0];
    out[1] = i & 2 ? b->max[1] : b->min[1];
    out[2] = i & 4 ? b->max[2] : b->min[2];
}

/* A box of another size and place than the lab's scene: the n-th of a fixed
 * series, some far from the origin, some thin. */
static mesh_bounds_t other_box(int n) {
    uint32_t st = 0x51ad0001u + 977u * (uint32_t)n;
    mesh_bounds_t b;
    for (int k = 0; k < 3; k++) {
        float c = uniform_in(&st, -15.0f, 15.0f), h = uniform_in(&st, 0.4f, 6.0f);
        b.min[k] = c - h;
        b.max[k] = c + h;
    }
    return b;
}

/* Where the corners of the bounds land: the NDC range they span on each
 * axis (lo, hi), with every corner and (if given) every scene vertex and a
 * sample of interior points checked to be inside the clip volume. */
typedef struct fit_t {
    mat4 view, proj;
    vec3 lo, hi;    /* NDC range of the 8 corners */
    float reach;    /* largest |x| or |y| of a corner in NDC */
    float near_depth, far_depth; /* view-space depth of the nearest and farthest corner */
} fit_t;

static void check_inside(const fit_t *f, const vec3 p, const char *what, const char *kind) {
    vec4 c;
    to_clip(f->view, f->proj, p, c);
    const float eps = 1e-4f;
    bool in = c[3] > 0.0f;
    for (int k = 0; k < 3 && in; k++) in = fabsf(c[k] / c[3]) <= 1.0f + eps;
    cr_assert(in,
              "%s: the %s (%.2f, %.2f, %.2f) lands outside the light's clip volume, at NDC (%.2f, %.2f, %.2f) with "
              "w = %.2f (all must be within [-1, 1] with w > 0) — check the projection's extent and near/far " WHERE,
              what, kind, p[0], p[1], p[2], c[0] / c[3], c[1] / c[3], c[2] / c[3], c[3]);
}

static fit_t fit(const light_t *light, const mesh_bounds_t *b, bool scene, const char *what) {
    fit_t f;
    matrices(light, b, 1, &f.view, &f.proj);
    cr_assert(finite_matrix(f.view) && finite_matrix(f.proj),
              "%s: the matrices contain NaN or infinity — is the up vector parallel to the viewing direction? " WHERE,
              what);
    glm_vec3_copy((vec3){INFINITY, INFINITY, INFINITY}, f.lo);
    glm_vec3_copy((vec3){-INFINITY, -INFINITY, -INFINITY}, f.hi);
    f.reach = 0.0f, f.near_depth = INFINITY, f.far_depth = -INFINITY;
    for (int i = 0; i < 8; i++) {
        vec3 p;
        corner(b, i, p);
        check_inside(&f, p, what, "corner of the bounds");
        vec4 c;
        to_clip(f.view, f.proj, p, c);
        for (int k = 0; k < 3; k++) f.lo[k] = fminf(f.lo[k], c[k] / c[3]), f.hi[k] = fmaxf(f.hi[k], c[k] / c[3]);
        f.reach = fmaxf(f.reach, fmaxf(fabsf(c[0] / c[3]), fabsf(c[1] / c[3])));
        vec3 v;
        glm_mat4_mulv3(f.view, p, 1.0f, v);
        f.near_depth = fminf(f.near_depth, -v[2]), f.far_depth = fmaxf(f.far_depth, -v[2]);
    }
    uint32_t st = 12345u;
    for (int i = 0; i < 64; i++) {
        vec3 p;
        for (int k = 0; k < 3; k++) p[k] = uniform_in(&st, b->min[k], b->max[k]);
        check_inside(&f, p, what, "point inside the bounds");
    }
    for (int i = 0; scene && i < fx.world.vertex_count; i++) check_inside(&f, fx.world.positions[i], what, "scene vertex");
    return f;
}

/* Directional: an orthographic box that the corners fill on every axis (a
 * loose box wastes texels; a loose depth range wastes the bias). */
static void check_directional(const light_t *light, const mesh_bounds_t *b, bool scene, const char *what) {
    fit_t f = fit(light, b, scene, what);
    const char *axis[3] = {"x", "y", "depth"};
    for (int k = 0; k < 3; k++)
        cr_expect(f.hi[k] - f.lo[k] >= 1.6f,
                  "%s: the corners of the bounds span only %.0f%% of the light's clip volume in %s (at least 80%% "
                  "expected): fit the orthographic box to the corners' extent in light view space, near and far "
                  "included " WHERE,
                  what, 50.0f * (f.hi[k] - f.lo[k]), axis[k]);
}

/* Spot: a symmetric, square perspective whose field of view the corners
 * nearly reach, with near and far close to the nearest and farthest corner. */
static void check_spot(const light_t *light, const mesh_bounds_t *b, bool scene, const char *what) {
    fit_t f = fit(light, b, scene, what);
    cr_expect(f.reach >= 0.65f,
              "%s: the farthest corner of the bounds reaches only %.0f%% of the way to the shadow map's edge (at "
              "least 65%% expected): the field of view is far wider than the corners need " WHERE,
              what, 100.0f * f.reach);
    const float(*P)[4] = (const float(*)[4])f.proj;
    cr_expect(P[2][3] < -0.999f && P[2][3] > -1.001f && fabsf(P[0][0] / P[1][1] - 1.0f) < 1e-3f &&
                  fabsf(P[2][0]) < 1e-4f && fabsf(P[2][1]) < 1e-4f,
              "%s: the projection is not a symmetric perspective with aspect 1 (x scale %.3f, y scale %.3f, "
              "off-centre %.3f, %.3f) — the shadow map is square " WHERE,
              what, P[0][0], P[1][1], P[2][0], P[2][1]);
    /* GL's perspective: z_clip = P22 z + P32, w = -z; near and far from them. */
    float near = P[3][2] / (P[2][2] - 1.0f), far = P[3][2] / (P[2][2] + 1.0f);
    cr_expect(near > 0.0f && near >= 0.5f * f.near_depth && far <= 2.0f * f.far_depth,
              "%s: near %.3f and far %.3f for corners at depths %.3f to %.3f: near must be > 0 and at least half "
              "the nearest corner's depth (the depth range, and with it the bias, is spent where nothing is), far "
              "past the farthest corner but not twice as far " WHERE,
              what, near, far, f.near_depth, f.far_depth);
}

static void check_angles(float azimuth, float elevation) {
    char az[64], el[64], what[128];
    snprintf(az, sizeof az, "light_azimuth=%g", azimuth);
    snprintf(el, sizeof el, "light_elevation=%g", elevation);
    snprintf(what, sizeof what, "directional light at azimuth %g°, elevation %g°", azimuth, elevation);
    light_t l = light_from((const char *[]){az, el, NULL});
    check_directional(&l, &fx.bounds, true, what);
}

Test(light_matrices, directional_encloses_scene) {
    check_angles(300.0f, 40.0f);
    check_angles(10.0f, 5.0f);
    check_angles(135.0f, 65.0f);
    /* Other boxes, other directions. */
    for (int n = 0; n < 6; n++) {
        mesh_bounds_t b = other_box(n);
        uint32_t st = 777u + (uint32_t)n;
        light_t l = {.type = LIGHT_DIRECTIONAL};
        light_direction(uniform_in(&st, 0.0f, 360.0f), uniform_in(&st, 3.0f, 85.0f), l.direction);
        char what[200];
        snprintf(what, sizeof what,
                 "directional light (%.2f, %.2f, %.2f) over the bounds (%.1f, %.1f, %.1f)-(%.1f, %.1f, %.1f)",
                 l.direction[0], l.direction[1], l.direction[2], b.min[0], b.min[1], b.min[2], b.max[0], b.max[1],
                 b.max[2]);
        check_directional(&l, &b, false, what);
    }
}

Test(light_matrices, directional_straight_down) {
    /* Exactly parallel to world up: a look-at with up = (0, 1, 0) breaks. */
    light_t l = {.type = LIGHT_DIRECTIONAL, .direction = {0.0f, 1.0f, 0.0f}};
    check_directional(&l, &fx.bounds, true, "directional light straight overhead, direction (0, 1, 0)");
    mesh_bounds_t b = other_box(7);
    check_directional(&l, &b, false, "directional light straight overhead over another box");
    light_t s = {.type = LIGHT_SPOT, .position = {0.0f, 6.0f, 0.0f}, .target = {0.0f, 0.5f, 0.0f}};
    fit(&s, &fx.bounds, true, "spot light straight above its target");
}

/* Two points on one light ray share (s, t); the one towards the light is
 * nearer (smaller depth). */
static void check_along(const light_t *light, const mesh_bounds_t *b, const vec3 a, const char *what) {
    mat4 view, proj;
    matrices(light, b, 1, &view, &proj);
    vec3 towards;
    glm_vec3_scale((float *)light->direction, 1.5f, towards);
    glm_vec3_add((float *)a, towards, towards);
    vec4 ca, cb;
    to_clip(view, proj, a, ca);
    to_clip(view, proj, towards, cb);
    float dx = ca[0] / ca[3] - cb[0] / cb[3], dy = ca[1] / ca[3] - cb[1] / cb[3];
    cr_expect(fabsf(dx) < 1e-3f && fabsf(dy) < 1e-3f,
              "%s: two points on the same light ray map to different shadow-map positions (off by %.4f, %.4f in "
              "NDC): the view must look along -direction " WHERE,
              what, dx, dy);
    cr_expect(cb[2] / cb[3] < ca[2] / ca[3],
              "%s: the point nearer the light has the larger depth (%.3f vs %.3f): the light looks the wrong way " WHERE,
              what, cb[2] / cb[3], ca[2] / ca[3]);
}

Test(light_matrices, directional_looks_along_light) {
    light_t light = light_from((const char *[]){"light_azimuth=210", "light_elevation=35", NULL});
    check_along(&light, &fx.bounds, (vec3){0.3f, 0.2f, -0.4f}, "directional light at azimuth 210°, elevation 35°");
    mesh_bounds_t b = other_box(3);
    light_t other = {.type = LIGHT_DIRECTIONAL};
    light_direction(75.0f, 20.0f, other.direction);
    vec3 mid;
    glm_vec3_center(b.min, b.max, mid);
    check_along(&other, &b, mid, "directional light at azimuth 75°, elevation 20°, over another box");
}

/* A spot outside the box b (at 2 to 3 times its radius from the centre, on
 * the upper side) aimed at a point inside it, not at its centre. */
static light_t other_spot(const mesh_bounds_t *b, int n) {
    uint32_t st = 0x5b07u + 31u * (uint32_t)n;
    vec3 centre, extent, dir;
    glm_vec3_center((float *)b->min, (float *)b->max, centre);
    glm_vec3_sub((float *)b->max, (float *)b->min, extent);
    float radius = 0.5f * glm_vec3_norm(extent);
    light_direction(uniform_in(&st, 0.0f, 360.0f), uniform_in(&st, 15.0f, 80.0f), dir);
    light_t l = {.type = LIGHT_SPOT};
    glm_vec3_scale(dir, radius * uniform_in(&st, 2.0f, 3.0f), l.position);
    glm_vec3_add(l.position, centre, l.position);
    for (int k = 0; k < 3; k++) l.target[k] = centre[k] + extent[k] * uniform_in(&st, -0.3f, 0.3f);
    return l;
}

static void check_spot_position(const char *position) {
    char pos[96], what[128];
    snprintf(pos, sizeof pos, "spot_position=%s", position);
    snprintf(what, sizeof what, "spot light at (%s)", position);
    light_t light = light_from((const char *[]){"light_type=spot", pos, NULL});
    check_spot(&light, &fx.bounds, true, what);
}

Test(light_matrices, spot_encloses_scene) {
    check_spot_position("3.5,6,3");
    check_spot_position("-5,4,1");
    check_spot_position("0.5,8,-0.5");
    for (int n = 0; n < 6; n++) {
        mesh_bounds_t b = other_box(10 + n);
        light_t l = other_spot(&b, n);
        char what[200];
        snprintf(what, sizeof what,
                 "spot light at (%.1f, %.1f, %.1f) aimed at (%.1f, %.1f, %.1f), bounds (%.1f, %.1f, %.1f)-(%.1f, "
                 "%.1f, %.1f)",
                 l.position[0], l.position[1], l.position[2], l.target[0], l.target[1], l.target[2], b.min[0],
                 b.min[1], b.min[2], b.max[0], b.max[1], b.max[2]);
        check_spot(&l, &b, false, what);
    }
}

/* The target maps to the centre of the map, and points farther along the
 * axis stay there with a larger depth. */
static void check_target(const light_t *light, const mesh_bounds_t *b, const char *what) {
    mat4 view, proj;
    matrices(light, b, 1, &view, &proj);
    vec3 axis, far_point;
    glm_vec3_sub((float *)light->target, (float *)light->position, axis);
    glm_vec3_scale(axis, 1.2f, far_point);
    glm_vec3_add((float *)light->position, far_point, far_point);
    vec4 ct, cf;
    to_clip(view, proj, light->target, ct);
    to_clip(view, proj, far_point, cf);
    cr_expect(ct[3] > 0.0f && fabsf(ct[0] / ct[3]) < 1e-3f && fabsf(ct[1] / ct[3]) < 1e-3f,
              "%s: the spot's target should map to the centre of the shadow map, but lands at NDC (%.3f, %.3f): "
              "look from position at target " WHERE,
              what, ct[0] / ct[3], ct[1] / ct[3]);
    cr_expect(cf[3] > 0.0f && fabsf(cf[0] / cf[3]) < 1e-3f && fabsf(cf[1] / cf[3]) < 1e-3f &&
                  cf[2] / cf[3] > ct[2] / ct[3],
              "%s: points farther along the spot's axis should stay at the centre with a larger depth " WHERE, what);
}

Test(light_matrices, spot_looks_at_target) {
    light_t light = light_from((const char *[]){"light_type=spot", "spot_position=-4,5,2", NULL});
    check_target(&light, &fx.bounds, "spot light at (-4, 5, 2)");
    for (int n = 0; n < 3; n++) {
        mesh_bounds_t b = other_box(20 + n);
        light_t l = other_spot(&b, 10 + n);
        char what[160];
        snprintf(what, sizeof what, "spot light at (%.1f, %.1f, %.1f) aimed at (%.1f, %.1f, %.1f)", l.position[0],
                 l.position[1], l.position[2], l.target[0], l.target[1], l.target[2]);
        check_target(&l, &b, what);
    }
}

/* ---- going further: the spot's camera fitted to its cone ------------------- */

#define WHERE_CONE "(spot_cone_matrices() in spot_cone.c)"

/* What the student's spot_cone_matrices() gives for one spot light and cone. */
static void cone_matrices(const light_t *light, float angle_deg, const mesh_bounds_t *bounds, mat4 view, mat4 proj) {
    wire_t in = {0}, out;
    wire_add(&in, "lights", WIRE_BYTES, light, sizeof *light);
    wire_add(&in, "angles", WIRE_BYTES, &angle_deg, sizeof angle_deg);
    wire_add(&in, "bounds", WIRE_BYTES, bounds, sizeof *bounds);
    judge_produce("spot_cone_matrices", &in, &out);
    int nv, np;
    const mat4 *v, *p;
    judge_get_array(&out, "views", sizeof(mat4), &v, &nv);
    judge_get_array(&out, "projs", sizeof(mat4), &p, &np);
    cr_assert(nv == 1 && np == 1, "the lab's process sent %d / %d matrices for 1 light", nv, np);
    glm_mat4_copy((vec4 *)v[0], view);
    glm_mat4_copy((vec4 *)p[0], proj);
    wire_free(&in), wire_free(&out);
}

/* The cone's edge must land on the map's inscribed circle: at a distance
 * from the centre between CONE_EDGE_MIN and 1 (plus rounding) of the way to
 * the map's edge, in every direction around the axis. */
#define CONE_EDGE_MIN 0.95f

static void check_cone(const light_t *light, float angle_deg, const mesh_bounds_t *b, const char *what) {
    mat4 view, proj;
    cone_matrices(light, angle_deg, b, view, proj);
    cr_assert(finite_matrix(view) && finite_matrix(proj),
              "%s, cone of %g°: the matrices contain NaN or infinity — is the up vector parallel to the viewing "
              "direction? " WHERE_CONE,
              what, angle_deg);
    const float(*P)[4] = (const float(*)[4])proj;
    cr_assert(P[2][3] < -0.999f && P[2][3] > -1.001f && fabsf(P[0][0] / P[1][1] - 1.0f) < 1e-3f &&
                  fabsf(P[2][0]) < 1e-4f && fabsf(P[2][1]) < 1e-4f,
              "%s, cone of %g°: the projection is not a symmetric perspective with aspect 1 (w = %.3f z, expected "
              "-z; x scale %.3f, y scale %.3f, off-centre %.3f, %.3f) — the cone is round and the shadow map is "
              "square " WHERE_CONE,
              what, angle_deg, P[2][3], P[0][0], P[1][1], P[2][0], P[2][1]);

    /* A look-at: a rotation (orthonormal rows) and a translation. */
    float worst = 0.0f;
    for (int r = 0; r < 3; r++)
        for (int q = 0; q < 3; q++) {
            float dot = view[0][r] * view[0][q] + view[1][r] * view[1][q] + view[2][r] * view[2][q];
            worst = fmaxf(worst, fabsf(dot - (r == q ? 1.0f : 0.0f)));
        }
    cr_assert(worst < 1e-3f,
              "%s, cone of %g°: the view matrix is not a rotation and a translation (its rows are off orthonormal by "
              "%.3f) — is the up vector parallel to the viewing direction? " WHERE_CONE,
              what, angle_deg, worst);

    /* The axis: the target at the centre of the map. */
    vec4 ct;
    to_clip(view, proj, light->target, ct);
    cr_assert(ct[3] > 0.0f && fabsf(ct[0] / ct[3]) < 1e-3f && fabsf(ct[1] / ct[3]) < 1e-3f,
              "%s, cone of %g°: the spot's target should map to the centre of the shadow map (the cone's axis), "
              "but lands at NDC (%.3f, %.3f) with w = %.3f: look from position at target " WHERE_CONE,
              what, angle_deg, ct[0] / ct[3], ct[1] / ct[3], ct[3]);

    /* The cone's edge, from the definition: directions at half the angle
     * from the axis, all the way round, at several distances. */
    vec3 axis, u, v;
    glm_vec3_sub((float *)light->target, (float *)light->position, axis);
    float dist = glm_vec3_norm(axis);
    glm_vec3_normalize(axis);
    glm_vec3_cross(axis, fabsf(axis[1]) < 0.9f ? (vec3){0.0f, 1.0f, 0.0f} : (vec3){1.0f, 0.0f, 0.0f}, u);
    glm_vec3_normalize(u);
    glm_vec3_cross(axis, u, v);
    double half = 0.5 * (double)angle_deg * GLM_PI / 180.0;
    float lo = INFINITY, hi = 0.0f;
    for (int i = 0; i < 72; i++) {
        double phi = 2.0 * GLM_PI * i / 72.0;
        float s = dist * (0.6f + 0.4f * (float)(i % 3));
        vec3 p;
        for (int k = 0; k < 3; k++)
            p[k] =
                light->position[k] + s * (float)(cos(half) * axis[k] + sin(half) * (cos(phi) * u[k] + sin(phi) * v[k]));
        vec4 c;
        to_clip(view, proj, p, c);
        float r = c[3] > 0.0f ? hypotf(c[0] / c[3], c[1] / c[3]) : INFINITY;
        lo = fminf(lo, r), hi = fmaxf(hi, r);
    }
    double fov = 2.0 * atan(1.0 / (double)P[1][1]) * 180.0 / GLM_PI;
    cr_expect(lo >= CONE_EDGE_MIN && hi <= 1.0f + 2e-3f,
              "%s, cone of %g°: the cone's edge lands at %.3f to %.3f of the way from the map's centre to its edge "
              "(expected %.2f to 1: the map's inscribed circle, so that the whole cone is in the map and fills it). "
              "The field of view is %.2f°, expected the cone's full angle, %g° " WHERE_CONE,
              what, angle_deg, lo, hi, CONE_EDGE_MIN, fov, angle_deg);

    /* Depth from the bounds: every corner inside [near, far], not far off. */
    float near_depth = INFINITY, far_depth = -INFINITY;
    for (int i = 0; i < 8; i++) {
        vec3 p, q;
        corner(b, i, p);
        glm_mat4_mulv3(view, p, 1.0f, q);
        near_depth = fminf(near_depth, -q[2]), far_depth = fmaxf(far_depth, -q[2]);
        vec4 c;
        to_clip(view, proj, p, c);
        cr_expect(c[3] > 0.0f && fabsf(c[2] / c[3]) <= 1.0f + 1e-4f,
                  "%s, cone of %g°: the corner (%.2f, %.2f, %.2f) of the bounds has NDC depth %.3f (w = %.3f), "
                  "outside [-1, 1]: near and far must hold every corner's depth, as in light_matrices() " WHERE_CONE,
                  what, angle_deg, p[0], p[1], p[2], c[2] / c[3], c[3]);
    }
    float near = P[3][2] / (P[2][2] - 1.0f), far = P[3][2] / (P[2][2] + 1.0f);
    cr_expect(near > 0.0f && near >= 0.5f * near_depth && far <= 2.0f * far_depth,
              "%s, cone of %g°: near %.3f and far %.3f for corners at depths %.3f to %.3f: near must be > 0 and at "
              "least half the nearest corner's depth, far past the farthest corner but not twice as far " WHERE_CONE,
              what, angle_deg, near, far, near_depth, far_depth);
}

Test(light_matrices, spot_cone_fits_cone) {
    const float angles[] = {70.0f, 25.0f, 150.0f};
    for (int i = 0; i < 3; i++) {
        char set[64];
        snprintf(set, sizeof set, "spot_angle=%g", angles[i]);
        light_t l = light_from((const char *[]){"light_type=spot", set, NULL});
        check_cone(&l, angles[i], &fx.bounds, "the lab's spot light at (3.5, 6, 3)");
    }
    light_t above = {.type = LIGHT_SPOT, .position = {0.0f, 6.0f, 0.0f}, .target = {0.0f, 0.5f, 0.0f}};
    check_cone(&above, 40.0f, &fx.bounds, "spot light straight above its target");
    for (int n = 0; n < 5; n++) {
        mesh_bounds_t b = other_box(30 + n);
        light_t l = other_spot(&b, 20 + n);
        uint32_t st = 0xc0e5u + 7u * (uint32_t)n;
        float angle = roundf(uniform_in(&st, 12.0f, 165.0f));
        char what[200];
        snprintf(what, sizeof what,
                 "spot light at (%.1f, %.1f, %.1f) aimed at (%.1f, %.1f, %.1f), bounds (%.1f, %.1f, %.1f)-(%.1f, "
                 "%.1f, %.1f)",
                 l.position[0], l.position[1], l.position[2], l.target[0], l.target[1], l.target[2], b.min[0], b.min[1],
                 b.min[2], b.max[0], b.max[1], b.max[2]);
        check_cone(&l, angle, &b, what);
    }
}
