/* Lab 02 — graded unit tests of the bias functions, from their definitions:
 * shadow_bias() and shadow_lookup_point() (shaders/bias.glsl) on the GPU at
 * known normals and light directions, shadow_texel_world() and
 * depth_pass_state() (student.c) in C. */
#include <math.h>

#include <criterion/criterion.h>

#include "lab.h"
#include "oracle.h"
#include "probe.h"
#include "shadelab/gl.h"
#include "shadelab/log.h"

extern const lab_def_t lab_def;

typedef struct bias_case_t {
    vec3 n, l, p;
} bias_case_t;

/* Runs the probe with the given uniforms; out[i] = (lookup point, bias). */
static void run_bias(const bias_settings_t *b, float texel_world, const bias_case_t *cases, int n, vec4 *out) {
    probe_t p;
    probe_open(&p, &lab_def, "probe_bias.frag");
    probe_use(&p);
    const shd_t *s = &p.prog;
    shd_set_float(s, "u_bias_constant", b->constant);
    shd_set_float(s, "u_bias_slope", b->slope);
    shd_set_float(s, "u_bias_slope_max", b->slope_max);
    shd_set_float(s, "u_normal_offset", b->normal_offset);
    shd_set_float(s, "u_texel_world", texel_world);
    vec3 ns[PROBE_CASES], ls[PROBE_CASES], ps[PROBE_CASES];
    for (int i = 0; i < n; i++) {
        glm_vec3_normalize_to((float *)cases[i].n, ns[i]);
        glm_vec3_normalize_to((float *)cases[i].l, ls[i]);
        glm_vec3_copy((float *)cases[i].p, ps[i]);
    }
    glUniform3fv(glGetUniformLocation(s->id, "u_n"), n, (const float *)ns);
    glUniform3fv(glGetUniformLocation(s->id, "u_l"), n, (const float *)ls);
    glUniform3fv(glGetUniformLocation(s->id, "u_p"), n, (const float *)ps);
    probe_run(&p, n, out);
    probe_close(&p);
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
    mat4 proj;
    glm_ortho(-5.0f, 5.0f, -4.0f, 4.0f, 1.0f, 20.0f, proj);
    float got = shadow_texel_world(proj, 1000);
    cr_expect(fabsf(got - 0.01f) < 1e-6f,
              "an orthographic map 10 x 8 world units wide at 1000 texels: expected 0.01 per texel, got %g", got);
    glm_ortho(-1.0f, 2.0f, 0.0f, 6.0f, 0.5f, 9.0f, proj);
    got = shadow_texel_world(proj, 512);
    cr_expect(fabsf(got - 6.0f / 512.0f) < 1e-6f, "a 3 x 6 map at 512 texels: expected %g, got %g", 6.0f / 512.0f, got);
}

Test(depth_pass, gl_state, .timeout = 30) {
    ctx_t *c = ctx_create(&(ctx_desc_t){.backend = CTX_HEADLESS, .width = 8, .height = 8});
    cr_assert(c, "%s", log_last_error());
    depth_pass_state(&(bias_settings_t){.offset_factor = 2.5f, .offset_units = 7.0f, .cull_front = true});
    GLfloat factor = 0, units = 0;
    GLint mode = 0;
    glGetFloatv(GL_POLYGON_OFFSET_FACTOR, &factor);
    glGetFloatv(GL_POLYGON_OFFSET_UNITS, &units);
    glGetIntegerv(GL_CULL_FACE_MODE, &mode);
    cr_expect(glIsEnabled(GL_POLYGON_OFFSET_FILL), "polygon offset must be enabled (GL_POLYGON_OFFSET_FILL)");
    cr_expect(factor == 2.5f && units == 7.0f, "glPolygonOffset(%g, %g), expected (2.5, 7)", factor, units);
    cr_expect(glIsEnabled(GL_CULL_FACE) && mode == GL_FRONT, "with cull_front, front faces must be culled");
    depth_pass_state(&(bias_settings_t){.offset_units = 4.0f});
    glGetFloatv(GL_POLYGON_OFFSET_UNITS, &units);
    cr_expect(glIsEnabled(GL_POLYGON_OFFSET_FILL) && units == 4.0f,
              "with only offset_units set, polygon offset must still be enabled with units 4");
    depth_pass_state(&(bias_settings_t){.offset_factor = 1.5f});
    glGetFloatv(GL_POLYGON_OFFSET_FACTOR, &factor);
    cr_expect(glIsEnabled(GL_POLYGON_OFFSET_FILL) && factor == 1.5f,
              "with only offset_factor set, polygon offset must still be enabled with factor 1.5");
    depth_pass_state(&(bias_settings_t){0});
    cr_expect(!glIsEnabled(GL_POLYGON_OFFSET_FILL), "with no offset, GL_POLYGON_OFFSET_FILL must be disabled");
    cr_expect(!glIsEnabled(GL_CULL_FACE), "without cull_front, culling must be disabled");
    ctx_destroy(c);
}
