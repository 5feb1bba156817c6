/* Lab 02 — graded unit tests of the bias functions, from their definitions:
 * shadow_bias() and shadow_lookup_point() (shaders/bias.glsl) on the GPU at
 * known normals and light directions, shadow_texel_world() and
 * depth_pass_state() (student.c) in C. */
#include <math.h>

#include <criterion/criterion.h>

#include "cases.h"
#include "judge.h"
#include "shadelab/gl.h"
#include "student.h"

typedef struct bias_case_t {
    vec3 n, l, p;
} bias_case_t;

/* Runs the probe with the given uniforms; out[i] = (lookup point, bias). */
static void run_bias(const bias_settings_t *b, float texel_world, const bias_case_t *cases, int n, vec4 *out) {
    judge_probe_t p;
    judge_probe_begin(&p, "probe_bias.frag");
    judge_probe_float(&p, "u_bias_constant", b->constant);
    judge_probe_float(&p, "u_bias_slope", b->slope);
    judge_probe_float(&p, "u_bias_slope_max", b->slope_max);
    judge_probe_float(&p, "u_normal_offset", b->normal_offset);
    judge_probe_float(&p, "u_texel_world", texel_world);
    vec3 ns[16], ls[16], ps[16];
    cr_assert(n <= 16);
    for (int i = 0; i < n; i++) {
        glm_vec3_normalize_to((float *)cases[i].n, ns[i]);
        glm_vec3_normalize_to((float *)cases[i].l, ls[i]);
        glm_vec3_copy((float *)cases[i].p, ps[i]);
    }
    judge_probe_vec(&p, "u_n", 3, (const float *)ns, n);
    judge_probe_vec(&p, "u_l", 3, (const float *)ls, n);
    judge_probe_vec(&p, "u_p", 3, (const float *)ps, n);
    judge_probe_run(&p, n, out);
}

/* Light at an angle theta (degrees) from the normal +y. */
static void light_at(float theta_deg, vec3 l) {
    float t = glm_rad(theta_deg);
    l[0] = sinf(t), l[1] = cosf(t), l[2] = 0.0f;
}

Test(bias, constant, .timeout = 30) {
    bias_settings_t b = {.constant = 0.004f};
    bias_case_t c[3] = {{{0, 1, 0}, {0, 1, 0}}, {{0, 1, 0}, {0}}, {{1, 0, 0}, {1, 1, 0}}};
    light_at(70.0f, c[1].l);
    vec4 out[3];
    run_bias(&b, 0.0f, c, 3, out);
    for (int i = 0; i < 3; i++)
        cr_expect(fabsf(out[i][3] - 0.004f) < 1e-6f,
                  "with only u_bias_constant = 0.004 set, shadow_bias() = %g (case %d), expected 0.004", out[i][3], i);
}

Test(bias, slope_scaled, .timeout = 30) {
    const float k = 0.002f, max = 0.01f, cst = 0.0005f;
    bias_settings_t b = {.constant = cst, .slope = k, .slope_max = max};
    const float angles[] = {0.0f, 30.0f, 45.0f, 60.0f, 80.0f, 89.9f};
    bias_case_t c[8] = {0};
    for (int i = 0; i < 6; i++) {
        glm_vec3_copy((vec3){0, 1, 0}, c[i].n);
        light_at(angles[i], c[i].l);
    }
    /* Light behind the surface. */
    glm_vec3_copy((vec3){0, 1, 0}, c[6].n);
    glm_vec3_copy((vec3){0.3f, -1, 0}, c[6].l);
    vec4 out[8];
    run_bias(&b, 0.0f, c, 7, out);
    for (int i = 0; i < 6; i++) {
        float want = fminf(fmaxf(k * tanf(glm_rad(angles[i])), 0.0f), max) + cst;
        cr_expect(fabsf(out[i][3] - want) < 2e-6f + 1e-3f * want,
                  "shadow_bias() at %g° between normal and light = %g, expected clamp(%g * tan, 0, %g) + %g = %g",
                  angles[i], out[i][3], k, max, cst, want);
    }
    cr_expect(fabsf(out[6][3] - (max + cst)) < 2e-6f,
              "with the light behind the surface, shadow_bias() = %g, expected the clamp %g + %g", out[6][3], max, cst);
}

Test(bias, normal_offset_lookup, .timeout = 30) {
    bias_settings_t b = {.normal_offset = 1.5f};
    const float texel = 0.02f;
    bias_case_t c[3] = {
        {{0, 1, 0}, {0, 1, 0}, {1, 2, 3}},
        {{1, 0, 0}, {1, 1, 0}, {-0.5f, 0.25f, 4}},
        {{0, 0, -1}, {0, 1, 0}, {0, 0, 0}},
    };
    vec4 out[3];
    run_bias(&b, texel, c, 3, out);
    for (int i = 0; i < 3; i++) {
        vec3 n, want;
        glm_vec3_normalize_to(c[i].n, n);
        glm_vec3_scale(n, 1.5f * texel, want);
        glm_vec3_add(c[i].p, want, want);
        cr_expect(glm_vec3_distance(out[i], want) < 1e-5f,
                  "shadow_lookup_point() = (%g, %g, %g), expected p + n * 1.5 texels * %g = (%g, %g, %g)", out[i][0],
                  out[i][1], out[i][2], texel, want[0], want[1], want[2]);
    }
    /* No offset: the point itself. */
    bias_settings_t none = {0};
    run_bias(&none, texel, c, 1, out);
    cr_expect(glm_vec3_distance(out[0], c[0].p) < 1e-6f, "with u_normal_offset = 0 the lookup point must be p");
}

Test(texel, world_size_of_a_texel) {
    mat4 projs[2];
    glm_ortho(-5.0f, 5.0f, -4.0f, 4.0f, 1.0f, 20.0f, projs[0]);
    glm_ortho(-1.0f, 2.0f, 0.0f, 6.0f, 0.5f, 9.0f, projs[1]);
    const int sizes[2] = {1000, 512};
    wire_t in = {0}, out;
    wire_add(&in, "projs", WIRE_BYTES, projs, sizeof projs);
    wire_add(&in, "sizes", WIRE_BYTES, sizes, sizeof sizes);
    judge_produce("texel", &in, &out);
    float got[2];
    judge_get(&out, "texels", got, sizeof got);
    cr_expect(fabsf(got[0] - 0.01f) < 1e-6f,
              "an orthographic map 10 x 8 world units wide at 1000 texels: expected 0.01 per texel, got %g", got[0]);
    cr_expect(fabsf(got[1] - 6.0f / 512.0f) < 1e-6f, "a 3 x 6 map at 512 texels: expected %g, got %g", 6.0f / 512.0f,
              got[1]);
}

Test(depth_pass, gl_state, .timeout = 30) {
    /* One call after the other in one context, as the lab makes them. */
    const bias_settings_t settings[4] = {
        {.offset_factor = 2.5f, .offset_units = 7.0f, .cull_front = true},
        {.offset_units = 4.0f},
        {.offset_factor = 1.5f},
        {0},
    };
    wire_t in = {0}, out;
    wire_add(&in, "settings", WIRE_BYTES, settings, sizeof settings);
    judge_produce("depth_state", &in, &out);
    depth_state_t st[4];
    judge_get(&out, "states", st, sizeof st);
    cr_expect(st[0].offset_fill, "polygon offset must be enabled (GL_POLYGON_OFFSET_FILL)");
    cr_expect(st[0].factor == 2.5f && st[0].units == 7.0f, "glPolygonOffset(%g, %g), expected (2.5, 7)", st[0].factor,
              st[0].units);
    cr_expect(st[0].cull && st[0].cull_mode == GL_FRONT, "with cull_front, front faces must be culled");
    cr_expect(st[1].offset_fill && st[1].units == 4.0f,
              "with only offset_units set, polygon offset must still be enabled with units 4");
    cr_expect(st[2].offset_fill && st[2].factor == 1.5f,
              "with only offset_factor set, polygon offset must still be enabled with factor 1.5");
    cr_expect(!st[3].offset_fill, "with no offset, GL_POLYGON_OFFSET_FILL must be disabled");
    cr_expect(!st[3].cull, "without cull_front, culling must be disabled");
}
