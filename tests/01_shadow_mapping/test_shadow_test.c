/* Lab 01 — graded tests of shadow_coord() and shadow_lit() (shaders/shadow.glsl),
 * evaluated on the GPU at known points with known matrices and a known map. */
#include <math.h>
#include <string.h>

#include <criterion/criterion.h>

#include "lab.h"
#include "oracle.h"
#include "probe.h"
#include "shadelab/gl.h"
#include "shadelab/log.h"
#include "shadelab/mesh.h"
#include "shadelab/tex.h"

extern const lab_def_t lab_def;

/* The probe plus a 2x1 shadow map: left half stores map[0], right half map[1]. */
typedef struct shadow_probe_t {
    probe_t probe;
    tex_t map;
} shadow_probe_t;

static void probe_open_map(shadow_probe_t *p, const float *map_left_right) {
    probe_open(&p->probe, &lab_def, "probe_shadow.frag");
    img_t img = {0};
    img_alloc(&img, 2, 1, 1);
    img.data[0] = map_left_right[0];
    img.data[1] = map_left_right[1];
    cr_assert(
        tex_create(&p->map, &(tex_desc_t){.width = 2, .height = 1, .format = GL_R32F, .nearest = true, .image = &img}));
    img_free(&img);
}

static void run_points(shadow_probe_t *p, const mat4 light_view_proj, float bias, const vec3 *points, int n,
                       vec4 *out) {
    const shd_t *s = &p->probe.prog;
    probe_use(&p->probe);
    shd_set_mat4(s, "u_light_view_proj", (const float *)light_view_proj);
    shd_set_float(s, "u_bias", bias);
    tex_bind(&p->map, 0);
    shd_set_int(s, "u_shadow_map", 0);
    glUniform3fv(glGetUniformLocation(s->id, "u_points"), n, (const float *)points);
    probe_run(&p->probe, n, out);
}

static void probe_close_map(shadow_probe_t *p) {
    tex_destroy(&p->map);
    probe_close(&p->probe);
}

/* Expected shadow coordinate from the definition: B * M * p, divided by w. */
static void expected_coord(const mat4 m, const vec3 p, vec3 out) {
    vec4 c;
    glm_mat4_mulv((vec4 *)m, (vec4){p[0], p[1], p[2], 1.0f}, c);
    for (int k = 0; k < 3; k++) out[k] = c[k] / c[3] * 0.5f + 0.5f;
}

static void check_coords(const mat4 m, const char *what) {
    shadow_probe_t p;
    probe_open_map(&p, (float[2]){1.0f, 1.0f});
    vec3 pts[8] = {{0, 0, 0}, {1, 0.5f, -1}, {-2, 1, 0.5f}, {0.5f, -0.5f, 2}, {2.5f, 1.5f, -2}, {-1, 2, -1}};
    vec4 got[8];
    run_points(&p, m, 0.0f, pts, 6, got);
    for (int i = 0; i < 6; i++) {
        vec3 want;
        expected_coord(m, pts[i], want);
        float err = fmaxf(fabsf(got[i][0] - want[0]), fmaxf(fabsf(got[i][1] - want[1]), fabsf(got[i][2] - want[2])));
        cr_expect(err < 1e-4f,
                  "%s: shadow_coord(%.1f, %.1f, %.1f) = (%.4f, %.4f, %.4f), expected (%.4f, %.4f, %.4f) — "
                  "transform by u_light_view_proj, divide by w, then map [-1,1] to [0,1]",
                  what, pts[i][0], pts[i][1], pts[i][2], got[i][0], got[i][1], got[i][2], want[0], want[1], want[2]);
    }
    probe_close_map(&p);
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
    shadow_probe_t p;
    probe_open_map(&p, (float[2]){0.3f, 1.0f});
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
    run_points(&p, id, 0.01f, pts, 7, got);
    for (int i = 0; i < 7; i++)
        cr_expect(fabsf(got[i][3] - want[i]) < 1e-3f,
                  "shadow_lit() = %.2f for a point %s, expected %.0f — compare the point's depth with the stored "
                  "depth plus u_bias, and count points outside the map as lit",
                  got[i][3], why[i], want[i]);
    probe_close_map(&p);
}
