/* Lab 01 — graded tests of shadow_coord() and shadow_lit() (shaders/shadow.glsl),
 * evaluated on the GPU at known points with known matrices and a known map. */
#include <math.h>
#include <string.h>

#include <criterion/criterion.h>

#include "judge.h"

/* shadow_coord() and shadow_lit() at n points, with a 2x1 shadow map whose
 * left half stores map[0] and right half map[1]: out[i] = (coord, lit). */
static void run_points(const float map_left_right[2], const mat4 light_view_proj, float bias, const vec3 *points, int n,
                       vec4 *out) {
    judge_probe_t p;
    judge_probe_begin(&p, "probe_shadow.frag");
    img_t map = {0};
    cr_assert(img_alloc(&map, 2, 1, 1));
    map.data[0] = map_left_right[0];
    map.data[1] = map_left_right[1];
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
    run_points((float[2]){1.0f, 1.0f}, m, 0.0f, pts, 6, got);
    for (int i = 0; i < 6; i++) {
        vec3 want;
        expected_coord(m, pts[i], want);
        float err = fmaxf(fabsf(got[i][0] - want[0]), fmaxf(fabsf(got[i][1] - want[1]), fabsf(got[i][2] - want[2])));
        cr_expect(err < 1e-4f,
                  "%s: shadow_coord(%.1f, %.1f, %.1f) = (%.4f, %.4f, %.4f), expected (%.4f, %.4f, %.4f) — "
                  "transform by u_light_view_proj, divide by w, then map [-1,1] to [0,1]",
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

Test(shadow_test, coords_perspective, .timeout = 30) {
    mat4 view, proj, m;
    glm_lookat((vec3){3, 7, 4}, (vec3){0, 0.5f, 0}, (vec3){0, 1, 0}, view);
    glm_perspective(glm_rad(70.0f), 1.0f, 0.5f, 30.0f, proj);
    glm_mat4_mul(proj, view, m);
    check_coords(m, "perspective (spot) light");
}

Test(shadow_test, depth_comparison, .timeout = 30) {
    /* Identity matrix: a point's coordinate is simply p * 0.5 + 0.5, so the
     * points below choose the map texel and the depth directly. The map
     * stores 0.3 on the left half and 1.0 on the right. */
    mat4 id = GLM_MAT4_IDENTITY_INIT;
    /* z = 2 d - 1 gives depth d. */
    vec3 pts[] = {
        {-0.5f, 0, 2 * 0.5f - 1},   /* left, depth 0.5 behind 0.3: shadow */
        {-0.5f, 0, 2 * 0.2f - 1},   /* left, depth 0.2 in front: lit */
        {0.5f, 0, 2 * 0.9f - 1},    /* right, depth 0.9 in front of 1.0: lit */
        {-0.5f, 0, 2 * 0.305f - 1}, /* left, 0.305 within the bias of 0.01: lit */
        {-0.5f, 0, 2 * 0.32f - 1},  /* left, 0.32 beyond the bias: shadow */
        {-1.6f, 0, 2 * 0.5f - 1},   /* outside the map (s < 0): lit */
        {0.5f, 1.4f, 2 * 0.9f - 1}, /* outside the map (t > 1): lit */
    };
    const float want[] = {0, 1, 1, 1, 0, 1, 1};
    const char *why[] = {
        "behind the stored depth", "in front of the stored depth", "in front of the stored depth", "within the bias",
        "beyond the bias",         "outside the map (s < 0)",      "outside the map (t > 1)"};
    vec4 got[8];
    run_points((float[2]){0.3f, 1.0f}, id, 0.01f, pts, 7, got);
    for (int i = 0; i < 7; i++)
        cr_expect(fabsf(got[i][3] - want[i]) < 1e-3f,
                  "shadow_lit() = %.2f for a point %s, expected %.0f — compare the point's depth with the stored "
                  "depth plus u_bias, and count points outside the map as lit",
                  got[i][3], why[i], want[i]);
}
