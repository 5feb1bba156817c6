/* Lab 02 — graded unit tests of the bias functions, from their definitions:
 * shadow_bias() and shadow_lookup_point() (shaders/bias.glsl) on the GPU at
 * known normals and light directions, shadow_texel_world() and
 * depth_pass_state() (student.c) in C. */
#include <math.h>
#include <stdio.h>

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

/* A case with the normal n (normalised) and the light at theta degrees from
 * it, tilted towards the tangent cross(n, axis): the same angles as light_at
 * on a surface that is not the ground, so that cos(theta) must come from n. */
static bias_case_t tilted_case(vec3 n, vec3 axis, float theta_deg) {
    bias_case_t c = {0};
    vec3 t;
    glm_vec3_normalize_to(n, c.n);
    glm_vec3_cross(c.n, axis, t);
    glm_vec3_normalize(t);
    float a = glm_rad(theta_deg);
    for (int i = 0; i < 3; i++) c.l[i] = cosf(a) * c.n[i] + sinf(a) * t[i];
    return c;
}

/* The contract, in double from the vectors as they are sent (normalised):
 * clamp(k tan(theta), 0, max) + constant, and the clamp where n.l <= 0. For
 * k > 0 only: with k = 0 and the light behind, 0 * infinity has no answer. */
static double bias_reference(const bias_case_t *c, double k, double max, double cst) {
    vec3 n, l;
    glm_vec3_normalize_to((float *)c->n, n);
    glm_vec3_normalize_to((float *)c->l, l);
    double cos_theta = (double)n[0] * l[0] + (double)n[1] * l[1] + (double)n[2] * l[2];
    if (cos_theta <= 0.0) return max + cst;
    double slope = k * sqrt(fmax(1.0 - cos_theta * cos_theta, 0.0)) / cos_theta;
    return fmin(fmax(slope, 0.0), max) + cst;
}

/* Every direction of the light, the degenerate ones included: with only the
 * constant set (k = max = 0) the bias is that constant, finite, everywhere. */
Test(bias, constant, .timeout = 30) {
    const float cst = 0.004f;
    bias_settings_t b = {.constant = cst};
    bias_case_t c[7] = {
        {{0, 1, 0}, {0, 1, 0}},               /* light along the normal */
        {{0, 1, 0}, {0}},                     /* 70 degrees, below */
        {{1, 0, 0}, {1, 1, 0}},               /* 45 degrees on a wall */
        {{0, 1, 0}, {1, 0, 0}},               /* grazing: n.l = 0 exactly */
        {{0, 1, 0}, {0.3f, -1, 0}},           /* behind the surface */
        {{0.6f, 0.8f, 0}, {-0.6f, -0.8f, 0}}, /* l = -n */
        {{0, 0, 1}, {0, 0, -1}},              /* l = -n on another axis */
    };
    light_at(70.0f, c[1].l);
    const char *what[7] = {"light along n",
                           "light at 70°",
                           "light at 45° to a wall",
                           "grazing light (n.l = 0)",
                           "light behind the surface",
                           "light opposite the normal (l = -n)",
                           "l = -n = (0, 0, -1)"};
    vec4 out[7];
    run_bias(&b, 0.0f, c, 7, out);
    for (int i = 0; i < 7; i++)
        cr_expect(isfinite(out[i][3]) && fabsf(out[i][3] - cst) < 1e-6f,
                  "with only u_bias_constant = %g set (u_bias_slope = u_bias_slope_max = 0), shadow_bias() = %g for "
                  "%s, expected %g: the slope term must be 0 (and finite) for every direction",
                  cst, out[i][3], what[i], cst);
}

/* The slope term at parameters that are none of the README defaults, on the
 * ground and on tilted surfaces, unclamped and clamped, and the degenerate
 * directions (grazing, behind, opposite). */
Test(bias, slope_scaled, .timeout = 30) {
    const float k = 0.0015f, max = 0.004f, cst = 0.0007f;
    bias_settings_t b = {.constant = cst, .slope = k, .slope_max = max};
    const float angles[] = {0.0f, 30.0f, 45.0f, 60.0f, 80.0f, 89.9f};
    bias_case_t c[16] = {0};
    const char *what[16] = {0};
    char labels[16][96];
    int n = 0;
    for (int i = 0; i < 6; i++, n++) {
        glm_vec3_copy((vec3){0, 1, 0}, c[n].n);
        light_at(angles[i], c[n].l);
        snprintf(labels[n], sizeof labels[n], "the light at %g° from the normal (0, 1, 0)", angles[i]);
        what[n] = labels[n];
    }
    c[n] = (bias_case_t){{0, 1, 0}, {0.3f, -1, 0}}, what[n++] = "the light behind the surface";
    c[n] = (bias_case_t){{0, 0, 1}, {1, 0, 0}}, what[n++] = "grazing light, n.l = 0 exactly";
    c[n] = (bias_case_t){{0.6f, 0.8f, 0}, {-0.6f, -0.8f, 0}}, what[n++] = "the light opposite the normal (l = -n)";
    /* Tilted surfaces: cos(theta) is n.l, not the light's height. */
    const struct {
        vec3 n, axis;
        float theta;
    } tilted[6] = {
        {{0.6f, 0.8f, 0}, {0, 0, 1}, 20.0f},
        {{0.6f, 0.8f, 0}, {0, 0, 1}, 65.0f},
        {{-0.3f, 0.2f, -0.93f}, {1, 0, 0}, 50.0f},
        {{-0.3f, 0.2f, -0.93f}, {1, 0, 0}, 80.0f},
        {{0, 0, 1}, {1, 0, 0}, 35.0f},
        {{0, 0, 1}, {1, 0, 0}, 89.0f},
    };
    for (int i = 0; i < 6; i++, n++) {
        c[n] = tilted_case((float *)tilted[i].n, (float *)tilted[i].axis, tilted[i].theta);
        snprintf(labels[n], sizeof labels[n], "the light at %g° from the normal (%.3g, %.3g, %.3g)", tilted[i].theta,
                 c[n].n[0], c[n].n[1], c[n].n[2]);
        what[n] = labels[n];
    }
    vec4 out[16];
    run_bias(&b, 0.0f, c, n, out);
    for (int i = 0; i < n; i++) {
        double want = bias_reference(&c[i], k, max, cst);
        cr_expect(isfinite(out[i][3]) && fabs(out[i][3] - want) < 2e-6 + 1e-3 * want,
                  "shadow_bias() with %s = %g, expected clamp(%g * tan(theta), 0, %g) + %g = %g (u_bias_slope = %g, "
                  "u_bias_slope_max = %g, u_bias_constant = %g)",
                  what[i], out[i][3], k, max, cst, want, k, max, cst);
    }
}

Test(bias, normal_offset_lookup, .timeout = 30) {
    /* Neither is a README default: the offset is s texels of w each. */
    const float s = 0.7f, texel = 0.013f;
    bias_settings_t b = {.normal_offset = s};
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
        glm_vec3_scale(n, s * texel, want);
        glm_vec3_add(c[i].p, want, want);
        cr_expect(glm_vec3_distance(out[i], want) < 1e-5f,
                  "shadow_lookup_point() = (%g, %g, %g), expected p + n * %g texels * %g = (%g, %g, %g)", out[i][0],
                  out[i][1], out[i][2], s, texel, want[0], want[1], want[2]);
    }
    /* No offset: the point itself. */
    bias_settings_t none = {0};
    run_bias(&none, texel, c, 1, out);
    cr_expect(glm_vec3_distance(out[0], c[0].p) < 1e-6f,
              "with u_normal_offset = 0, shadow_lookup_point() = (%g, %g, %g), expected p = (1, 2, 3)", out[0][0],
              out[0][1], out[0][2]);
}

Test(texel, world_size_of_a_texel) {
    mat4 projs[3];
    glm_ortho(-5.0f, 5.0f, -4.0f, 4.0f, 1.0f, 20.0f, projs[0]);
    glm_ortho(-1.0f, 2.0f, 0.0f, 6.0f, 0.5f, 9.0f, projs[1]);
    glm_ortho(-7.5f, 4.5f, -2.0f, 3.0f, 2.0f, 30.0f, projs[2]);
    const int sizes[3] = {1000, 512, 2048};
    wire_t in = {0}, out;
    wire_add(&in, "projs", WIRE_BYTES, projs, sizeof projs);
    wire_add(&in, "sizes", WIRE_BYTES, sizes, sizeof sizes);
    judge_produce("texel", &in, &out);
    float got[3];
    judge_get(&out, "texels", got, sizeof got);
    cr_expect(fabsf(got[0] - 0.01f) < 1e-6f,
              "shadow_texel_world() of an orthographic map 10 x 8 world units wide at 1000 texels = %g, expected 0.01 "
              "per texel",
              got[0]);
    cr_expect(fabsf(got[1] - 6.0f / 512.0f) < 1e-6f,
              "shadow_texel_world() of a 3 x 6 map at 512 texels = %g, expected %g (the larger side over the "
              "resolution)",
              got[1], 6.0f / 512.0f);
    cr_expect(fabsf(got[2] - 12.0f / 2048.0f) < 1e-6f,
              "shadow_texel_world() of a 12 x 5 map off the light's axis at 2048 texels = %g, expected %g", got[2],
              12.0f / 2048.0f);
}

/* "offset_factor = 2.5, offset_units = 7, cull_front", or "nothing set". */
static void describe_settings(const bias_settings_t *s, char *text, size_t size) {
    int used = 0;
    text[0] = '\0';
    if (s->offset_factor != 0.0f)
        used += snprintf(text + used, size - (size_t)used, "offset_factor = %g", s->offset_factor);
    if (s->offset_units != 0.0f)
        used += snprintf(text + used, size - (size_t)used, "%soffset_units = %g", used ? ", " : "", s->offset_units);
    if (s->cull_front) used += snprintf(text + used, size - (size_t)used, "%scull_front", used ? ", " : "");
    if (!used) snprintf(text, size, "nothing set");
}

/* The culling enums the messages name. */
static const char *gl_name(int value) {
    switch (value) {
    case GL_FRONT: return "GL_FRONT";
    case GL_BACK: return "GL_BACK";
    case GL_FRONT_AND_BACK: return "GL_FRONT_AND_BACK";
    case GL_CW: return "GL_CW";
    case GL_CCW: return "GL_CCW";
    default: return "an unknown value";
    }
}

/* Whether culling, as it is left, drops the front faces (counter-clockwise,
 * the meshes' winding): GL_FRONT, or GL_BACK with the winding flipped. */
static bool culls_front_faces(const depth_state_t *st) {
    return st->cull && ((st->cull_mode == GL_FRONT && st->front_face == GL_CCW) ||
                        (st->cull_mode == GL_BACK && st->front_face == GL_CW));
}

Test(depth_pass, gl_state, .timeout = 30) {
    /* One call after the other in one context, as the lab makes them, from a
     * fresh context (no offset, no culling, GL_BACK): each call starts from
     * what the one before left, so every setting is asked for both ways. */
    const bias_settings_t settings[] = {
        {.offset_factor = 2.5f, .offset_units = 7.0f, .cull_front = true},
        {.cull_front = true}, /* culling without polygon offset (method front_faces) */
        {.offset_units = 4.0f},
        {.offset_factor = 1.5f},
        {0},
        {.cull_front = true},
        {0},
    };
    enum { N = sizeof settings / sizeof settings[0] };
    wire_t in = {0}, out;
    wire_add(&in, "settings", WIRE_BYTES, settings, sizeof settings);
    judge_produce("depth_state", &in, &out);
    depth_state_t st[N];
    judge_get(&out, "states", st, sizeof st);
    for (int i = 0; i < N; i++) {
        char asked[128];
        describe_settings(&settings[i], asked, sizeof asked);
        /* Judged by the offset the depth pass gets: enabled with (0, 0) is no offset either. */
        float factor = st[i].offset_fill ? st[i].factor : 0.0f, units = st[i].offset_fill ? st[i].units : 0.0f;
        cr_expect(factor == settings[i].offset_factor && units == settings[i].offset_units,
                  "depth_pass_state() call %d of %d (%s): the depth pass would get a polygon offset of factor %g, "
                  "units %g (offset of filled polygons %s, factor %g and units %g set), expected factor %g, units %g",
                  i + 1, N, asked, factor, units, st[i].offset_fill ? "enabled" : "disabled", st[i].factor, st[i].units,
                  settings[i].offset_factor, settings[i].offset_units);
        if (settings[i].cull_front)
            cr_expect(culls_front_faces(&st[i]),
                      "depth_pass_state() call %d of %d (%s): front faces must be culled, but face culling is %s, "
                      "culling %s with %s as the front winding",
                      i + 1, N, asked, st[i].cull ? "enabled" : "disabled", gl_name(st[i].cull_mode),
                      gl_name(st[i].front_face));
        else
            cr_expect(!st[i].cull,
                      "depth_pass_state() call %d of %d (%s): without cull_front no face may be culled, but face "
                      "culling was left on",
                      i + 1, N, asked);
    }
}
