/* Lab 03 — graded tests of the cube-face matrices (student.c) against a CPU
 * implementation of GL's cube-map face selection and (s, t) rules (OpenGL
 * 4.5 core, §8.13, table 8.19), not against the solution; and of
 * stored_distance() (shaders/cube_shadow.glsl). */
#include <math.h>
#include <stdio.h>

#include <criterion/criterion.h>

#include "judge.h"
#include "student.h"

static const char *names[6] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};

/* GL's rule: the face of the major axis, and (s, t) in [0, 1] on it. */
static int gl_face(const vec3 r, float *s, float *t) {
    float ax = fabsf(r[0]), ay = fabsf(r[1]), az = fabsf(r[2]), sc, tc, ma;
    int face;
    if (ax >= ay && ax >= az) {
        face = r[0] > 0 ? 0 : 1;
        sc = r[0] > 0 ? -r[2] : r[2];
        tc = -r[1];
        ma = ax;
    } else if (ay >= az) {
        face = r[1] > 0 ? 2 : 3;
        sc = r[0];
        tc = r[1] > 0 ? r[2] : -r[2];
        ma = ay;
    } else {
        face = r[2] > 0 ? 4 : 5;
        sc = r[2] > 0 ? r[0] : -r[0];
        tc = -r[1];
        ma = az;
    }
    *s = (sc / ma + 1.0f) * 0.5f;
    *t = (tc / ma + 1.0f) * 0.5f;
    return face;
}

/* Two lights, with three distinct non-zero coordinates each, so that a view
 * that drops or misplaces the translation shows. */
#define FACE_LIGHTS 2
static const vec3 face_lights[FACE_LIGHTS] = {{0.3f, 2.0f, 0.4f}, {-1.9f, 3.4f, -2.6f}};
/* The near and far distances each light's faces are checked at. */
static const float face_near[FACE_LIGHTS] = {0.05f, 0.3f}, face_far[FACE_LIGHTS] = {20.0f, 9.0f};

/* (near, far) pairs for cube_face_proj(): the lab's default, and others far
 * from it, so that a hard-coded near or far distance shows. */
#define PROJ_PAIRS 5
static const float proj_near[PROJ_PAIRS] = {0.05f, 0.1f, 0.5f, 0.013f, 0.02f};
static const float proj_far[PROJ_PAIRS] = {20.0f, 30.0f, 7.5f, 43.0f, 50.0f};

/* The student's face views for `count` lights (6 per light, face order) and
 * projections for `pairs` (near, far) pairs, in one producer run. */
static void face_matrices(const vec3 *lights, int count, const float *nears, const float *fars, int pairs,
                          mat4 *views, mat4 *projs) {
    wire_t in = {0}, out;
    wire_add(&in, "lights", WIRE_BYTES, lights, sizeof(vec3) * (size_t)count);
    wire_add(&in, "nears", WIRE_BYTES, nears, sizeof(float) * (size_t)pairs);
    wire_add(&in, "fars", WIRE_BYTES, fars, sizeof(float) * (size_t)pairs);
    judge_produce("faces", &in, &out);
    judge_get(&out, "views", views, 6 * sizeof(mat4) * (size_t)count);
    judge_get(&out, "projs", projs, sizeof(mat4) * (size_t)pairs);
    wire_free(&in), wire_free(&out);
}

/* Where the face's rendering puts direction r from `light`: NDC (x, y) ->
 * (s, t) with t = 0 at the bottom row, the first row of the face's texture. */
static bool rendered_st(const vec3 light, const mat4 view, const mat4 proj, const vec3 r, float *s, float *t,
                        float *depth) {
    mat4 vp;
    glm_mat4_mul((vec4 *)proj, (vec4 *)view, vp);
    vec4 c;
    glm_mat4_mulv(vp, (vec4){light[0] + r[0], light[1] + r[1], light[2] + r[2], 1.0f}, c);
    if (c[3] <= 0.0f) return false;
    *s = (c[0] / c[3] + 1.0f) * 0.5f;
    *t = (c[1] / c[3] + 1.0f) * 0.5f;
    *depth = c[2] / c[3];
    return true;
}

/* What a mismatch most likely means: a mirror (s -> 1 - s) or flip comes
 * from the up vector; anything else from the projection. */
static const char *diagnosis(float s, float t, float s_gl, float t_gl) {
    bool s_ok = fabsf(s - s_gl) < 1e-3f, t_ok = fabsf(t - t_gl) < 1e-3f;
    bool s_mirror = fabsf(s - (1.0f - s_gl)) < 1e-3f, t_mirror = fabsf(t - (1.0f - t_gl)) < 1e-3f;
    bool swapped = fabsf(s - t_gl) < 1e-3f && fabsf(t - s_gl) < 1e-3f;
    if ((s_ok || s_mirror) && (t_ok || t_mirror)) {
        if (!s_ok && !t_ok)
            return "both axes are mirrored (the image is turned by 180°): check the up vector in cube_face_view()";
        return !s_ok ? "s is mirrored: check the up vector in cube_face_view()"
                     : "t is flipped: check the up vector in cube_face_view() (or a flip in cube_face_proj())";
    }
    if (swapped) return "s and t are swapped (turned by 90°): check the up vector in cube_face_view()";
    return "the position is off in a way no up vector explains: check cube_face_proj() (90°, aspect 1) and the "
           "look-at target in cube_face_view()";
}

static void check_direction(int face, const vec3 light, const mat4 view, const mat4 proj, const vec3 r,
                            const char *what) {
    float s_gl, t_gl, s, t, depth;
    int f = gl_face(r, &s_gl, &t_gl);
    cr_assert_eq(f, face, "test setup: %s belongs to face %s", what, names[f]);
    cr_assert(rendered_st(light, view, proj, r, &s, &t, &depth),
              "face %s, light at (%.1f, %.1f, %.1f): direction %s (%.2f, %.2f, %.2f) is behind the face's camera — "
              "does cube_face_view() look from light_pos along the face's axis?",
              names[face], light[0], light[1], light[2], what, r[0], r[1], r[2]);
    cr_expect(fabsf(s - s_gl) < 1e-3f && fabsf(t - t_gl) < 1e-3f,
              "face %s, light at (%.1f, %.1f, %.1f): direction %s (%.2f, %.2f, %.2f) is rendered at (s, t) = "
              "(%.3f, %.3f) of the face, but GL's cube-map sampling looks for it at (%.3f, %.3f) — %s",
              names[face], light[0], light[1], light[2], what, r[0], r[1], r[2], s, t, s_gl, t_gl,
              diagnosis(s, t, s_gl, t_gl));
    cr_expect(depth > -1.0f && depth < 1.0f,
              "face %s: a point at distance %.2f from the light falls outside near..far (cube_face_proj())",
              names[face], glm_vec3_norm((float *)r));
}

static void check_face(int face) {
    mat4 views[FACE_LIGHTS][6], projs[FACE_LIGHTS];
    face_matrices(face_lights, FACE_LIGHTS, face_near, face_far, FACE_LIGHTS, &views[0][0], projs);
    /* The axis, the four corners (ma = 1, the other two ±1 × 0.999), and a
     * few points in between, away from the diagonals (no ties). */
    vec3 axis = {0}, r;
    axis[face / 2] = face % 2 ? -1.0f : 1.0f;
    int a = (face / 2 + 1) % 3, b = (face / 2 + 2) % 3;
    for (int l = 0; l < FACE_LIGHTS; l++) {
        const float *light = face_lights[l];
        check_direction(face, light, views[l][face], projs[l], axis, "the axis");
        const float corner = 0.999f;
        for (int i = 0; i < 4; i++) {
            glm_vec3_copy(axis, r);
            r[a] = i & 1 ? corner : -corner;
            r[b] = i & 2 ? corner : -corner;
            char what[32];
            snprintf(what, sizeof what, "corner %d", i);
            check_direction(face, light, views[l][face], projs[l], r, what);
        }
        const float mids[3][2] = {{0.5f, -0.2f}, {-0.7f, 0.3f}, {0.1f, 0.8f}};
        for (int i = 0; i < 3; i++) {
            glm_vec3_scale(axis, 2.0f, r);
            r[a] = 2.0f * mids[i][0];
            r[b] = 2.0f * mids[i][1];
            check_direction(face, light, views[l][face], projs[l], r, "inside");
        }
    }
}

Test(faces, positive_x) { check_face(0); }
Test(faces, negative_x) { check_face(1); }
Test(faces, positive_y) { check_face(2); }
Test(faces, negative_y) { check_face(3); }
Test(faces, positive_z) { check_face(4); }
Test(faces, negative_z) { check_face(5); }

/* NDC depth of a point `dist` in front of the camera (eye z = -dist). */
static float ndc_depth(const mat4 proj, float dist) {
    vec4 c;
    glm_mat4_mulv((vec4 *)proj, (vec4){0.0f, 0.0f, -dist, 1.0f}, c);
    return c[2] / c[3];
}

Test(faces, projection_covers_one_face) {
    mat4 views[6], projs[PROJ_PAIRS];
    face_matrices(face_lights, 1, proj_near, proj_far, PROJ_PAIRS, views, projs);
    for (int k = 0; k < PROJ_PAIRS; k++) {
        float n = proj_near[k], f = proj_far[k];
        /* A 90° square frustum: a point at 45° off the axis lands on the
         * edge, at any distance. */
        for (int i = 0; i < 2; i++) {
            float z = i ? 0.5f * (n + f) : 1.0f;
            vec4 c;
            glm_mat4_mulv(projs[k], (vec4){z, -z, -z, 1.0f}, c);
            cr_expect(c[3] > 0.0f && fabsf(c[0] / c[3] - 1.0f) < 1e-4f && fabsf(c[1] / c[3] + 1.0f) < 1e-4f,
                      "cube_face_proj(%g, %g): a direction 45° off the axis must land on the face's corner NDC "
                      "(1, -1), got (%.3f, %.3f): use a 90° field of view (in radians) and aspect 1",
                      n, f, c[0] / c[3], c[1] / c[3]);
        }
        float at_near = ndc_depth(projs[k], n), at_far = ndc_depth(projs[k], f);
        cr_expect(fabsf(at_near + 1.0f) < 1e-3f,
                  "cube_face_proj(znear = %g, zfar = %g): a point at distance znear gets NDC depth %.4f, not -1: "
                  "the near plane must be at znear",
                  n, f, at_near);
        cr_expect(fabsf(at_far - 1.0f) < 1e-3f,
                  "cube_face_proj(znear = %g, zfar = %g): a point at distance zfar gets NDC depth %.4f, not 1: the "
                  "far plane must be at zfar",
                  n, f, at_far);
        /* Between the planes the depth of a perspective projection grows as
         * 1/distance (a linear one would be a wrong frustum). */
        float mid = 2.0f * n * f / (n + f), at_mid = ndc_depth(projs[k], mid);
        cr_expect(fabsf(at_mid) < 1e-3f,
                  "cube_face_proj(znear = %g, zfar = %g): a point at distance %g gets NDC depth %.4f, but a "
                  "perspective frustum from znear to zfar puts it at 0",
                  n, f, mid, at_mid);
    }
}

Test(distance, stored_distance_is_normalised, .timeout = 30) {
    judge_probe_t p;
    judge_probe_begin(&p, "probe_distance.frag");
    const vec3 light = {1.0f, 2.0f, -0.5f};
    const float far = 16.0f;
    judge_probe_vec(&p, "u_light_pos", 3, light, 1);
    judge_probe_float(&p, "u_far", far);
    /* One point close to the light; the rest at distances up to far. */
    vec3 pts[4] = {{1.2f, 2.1f, -0.6f}, {4, 2, -0.5f}, {1, -6, -0.5f}, {-2, 5, 2.5f}};
    judge_probe_vec(&p, "u_points", 3, (const float *)pts, 4);
    vec4 out[4];
    judge_probe_run(&p, 4, out);
    for (int i = 0; i < 4; i++) {
        float want = glm_vec3_distance(pts[i], (float *)light) / far;
        cr_expect(fabsf(out[i][0] - want) < 1e-5f,
                  "stored_distance(%.1f, %.1f, %.1f) = %g, expected |p - light| / far = %g", pts[i][0], pts[i][1],
                  pts[i][2], out[i][0], want);
    }
}
