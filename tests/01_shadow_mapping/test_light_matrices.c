/* Lab 01 — graded tests of light_matrices() (student.c), from the definition:
 * every scene vertex must land inside the light's clip volume, the map must
 * be used (tight), and the light must look the right way. The producer only
 * calls light_matrices(); the checks run here. These tests use no shader,
 * so a shader error does not cost their points. */
#include <math.h>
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

/* What the student's light_matrices() gives for each of n lights. */
static void matrices(const light_t *lights, int n, mat4 *views, mat4 *projs) {
    wire_t in = {0}, out;
    wire_add(&in, "lights", WIRE_BYTES, lights, sizeof(light_t) * (size_t)n);
    wire_add(&in, "bounds", WIRE_BYTES, &fx.bounds, sizeof fx.bounds);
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

/* Checks every vertex of the scene; returns the NDC extent in x and y. */
static void check_encloses(const light_t *light, const char *what, float extent[2]) {
    mat4 view, proj;
    matrices(light, 1, &view, &proj);
    cr_assert(finite_matrix(view) && finite_matrix(proj),
              "%s: the matrices contain NaN or infinity — is the up vector parallel to the viewing direction?", what);
    float lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
    int outside = 0, first = -1;
    for (int i = 0; i < fx.world.vertex_count; i++) {
        vec4 c;
        to_clip(view, proj, fx.world.positions[i], c);
        const float eps = 1e-4f;
        bool in = c[3] > 0.0f;
        for (int k = 0; k < 3 && in; k++) in = fabsf(c[k] / c[3]) <= 1.0f + eps;
        if (!in) {
            outside++;
            if (first < 0) first = i;
            continue;
        }
        for (int k = 0; k < 2; k++) {
            lo[k] = fminf(lo[k], c[k] / c[3]);
            hi[k] = fmaxf(hi[k], c[k] / c[3]);
        }
    }
    if (outside) {
        vec4 c;
        to_clip(view, proj, fx.world.positions[first], c);
        const float *p = fx.world.positions[first];
        cr_assert_fail("%s: %d of the scene's %d vertices fall outside the light's clip volume; e.g. (%.2f, %.2f, "
                       "%.2f) lands at NDC (%.2f, %.2f, %.2f) with w = %.2f (all must be within [-1, 1] with w > 0) "
                       "— check the projection's extent and near/far in light_matrices()",
                       what, outside, fx.world.vertex_count, p[0], p[1], p[2], c[0] / c[3], c[1] / c[3], c[2] / c[3],
                       c[3]);
    }
    extent[0] = hi[0] - lo[0];
    extent[1] = hi[1] - lo[1];
}

static void check_directional(const light_t *light, const char *what) {
    float extent[2];
    check_encloses(light, what, extent);
    cr_expect(extent[0] >= 1.0f && extent[1] >= 1.0f,
              "%s: the scene covers only %.0f%% x %.0f%% of the shadow map (at least 50%% each way expected); fit "
              "the orthographic box to the scene's extent in light space so its texels are not wasted",
              what, 50.0f * extent[0], 50.0f * extent[1]);
}

static void check_angles(float azimuth, float elevation) {
    char az[64], el[64], what[128];
    snprintf(az, sizeof az, "light_azimuth=%g", azimuth);
    snprintf(el, sizeof el, "light_elevation=%g", elevation);
    snprintf(what, sizeof what, "directional light at azimuth %g°, elevation %g°", azimuth, elevation);
    light_t l = light_from((const char *[]){az, el, NULL});
    check_directional(&l, what);
}

Test(light_matrices, directional_encloses_scene) {
    check_angles(300.0f, 40.0f);
    check_angles(10.0f, 5.0f);
    check_angles(135.0f, 65.0f);
}

Test(light_matrices, directional_straight_down) {
    /* Exactly parallel to world up: a look-at with up = (0, 1, 0) breaks. */
    light_t l = {.type = LIGHT_DIRECTIONAL, .direction = {0.0f, 1.0f, 0.0f}};
    check_directional(&l, "directional light straight overhead, direction (0, 1, 0)");
    light_t s = {.type = LIGHT_SPOT, .position = {0.0f, 6.0f, 0.0f}, .target = {0.0f, 0.5f, 0.0f}};
    float extent[2];
    check_encloses(&s, "spot light straight above its target", extent);
}

Test(light_matrices, directional_looks_along_light) {
    light_t light = light_from((const char *[]){"light_azimuth=210", "light_elevation=35", NULL});
    mat4 view, proj;
    matrices(&light, 1, &view, &proj);
    /* Two points on one light ray share (s, t); the one towards the light is
     * nearer (smaller depth). */
    vec3 a = {0.3f, 0.2f, -0.4f}, b;
    glm_vec3_scale(light.direction, 1.5f, b);
    glm_vec3_add(a, b, b);
    vec4 ca, cb;
    to_clip(view, proj, a, ca);
    to_clip(view, proj, b, cb);
    float dx = ca[0] / ca[3] - cb[0] / cb[3], dy = ca[1] / ca[3] - cb[1] / cb[3];
    cr_expect(fabsf(dx) < 1e-3f && fabsf(dy) < 1e-3f,
              "two points on the same light ray map to different shadow-map positions (off by %.4f, %.4f in NDC): "
              "the view must look along -direction",
              dx, dy);
    cr_expect(cb[2] / cb[3] < ca[2] / ca[3],
              "the point nearer the light has the larger depth (%.3f vs %.3f): the light looks the wrong way",
              cb[2] / cb[3], ca[2] / ca[3]);
}

static void check_spot(const char *position) {
    char pos[96], what[128];
    snprintf(pos, sizeof pos, "spot_position=%s", position);
    snprintf(what, sizeof what, "spot light at (%s)", position);
    light_t light = light_from((const char *[]){"light_type=spot", pos, NULL});
    float extent[2];
    check_encloses(&light, what, extent);
    cr_expect(extent[0] >= 0.8f || extent[1] >= 0.8f,
              "%s: the scene covers only %.0f%% x %.0f%% of the shadow map (at least 40%% one way expected); the "
              "field of view is far wider than needed",
              what, 50.0f * extent[0], 50.0f * extent[1]);
}

Test(light_matrices, spot_encloses_scene) {
    check_spot("3.5,6,3");
    check_spot("-5,4,1");
    check_spot("0.5,8,-0.5");
}

Test(light_matrices, spot_looks_at_target) {
    light_t light = light_from((const char *[]){"light_type=spot", "spot_position=-4,5,2", NULL});
    mat4 view, proj;
    matrices(&light, 1, &view, &proj);
    vec3 axis, far_point;
    glm_vec3_sub(light.target, light.position, axis);
    glm_vec3_scale(axis, 1.2f, far_point);
    glm_vec3_add(light.position, far_point, far_point);
    vec4 ct, cf;
    to_clip(view, proj, light.target, ct);
    to_clip(view, proj, far_point, cf);
    cr_expect(ct[3] > 0.0f && fabsf(ct[0] / ct[3]) < 1e-3f && fabsf(ct[1] / ct[3]) < 1e-3f,
              "the spot's target should map to the centre of the shadow map, but lands at NDC (%.3f, %.3f): "
              "look from position at target",
              ct[0] / ct[3], ct[1] / ct[3]);
    cr_expect(cf[3] > 0.0f && fabsf(cf[0] / cf[3]) < 1e-3f && fabsf(cf[1] / cf[3]) < 1e-3f &&
                  cf[2] / cf[3] > ct[2] / ct[3],
              "points farther along the spot's axis should stay at the centre with a larger depth");
}
