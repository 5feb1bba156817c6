/* Lab 09 — graded tests, from the definitions: the law of reflection and
 * the inverse transpose written out in double precision, ray-box exits,
 * analytic ray-sphere and ray-ellipsoid hits for the mirror renders,
 * Embree's barycentrics for the per-vertex interpolation, the OpenGL
 * cube-map table (the kit's env_cube_dir) for the face cameras, and a ray
 * cast of the test scene for the rendered cube. The student's C and GLSL
 * come back from the producer as data. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <criterion/criterion.h>

#include "cases.h"
#include "judge.h"
#include "oracle.h"
#include "shadelab/env.h"
#include "shadelab/mesh.h"
#include "shadelab/rt.h"
#include "world.h"

/* The outputs of mirror.frag (lab.h, which the judge does not include). */
enum { OUT_RADIANCE = 1, OUT_REFLECTION = 2 };

static const char *const face_names[6] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};

/* ---- small helpers ----------------------------------------------------------------- */

static unsigned rng;
static double rnd(void) {
    rng = rng * 1664525u + 1013904223u;
    return (double)(rng >> 8) / 16777216.0;
}
static void random_unit(double d[3]) {
    double z = 2 * rnd() - 1, phi = 6.283185307179586 * rnd(), r = sqrt(1 - z * z);
    d[0] = r * cos(phi), d[1] = r * sin(phi), d[2] = z;
}
static double dot3(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
static void normalize3(double a[3]) {
    double l = sqrt(dot3(a, a));
    for (int k = 0; k < 3; k++) a[k] /= l;
}
/* The angle between a and b in radians; pi when b is zero or not finite. */
static double angle_to(const double a[3], const float b[3]) {
    double bb[3] = {b[0], b[1], b[2]}, bl = sqrt(dot3(bb, bb));
    if (!(bl > 0) || !isfinite(bl)) return 3.14159265358979;
    double c[3] = {a[1] * bb[2] - a[2] * bb[1], a[2] * bb[0] - a[0] * bb[2], a[0] * bb[1] - a[1] * bb[0]};
    return atan2(sqrt(dot3(c, c)), dot3(a, bb));
}

/* The definition: r = 2 (n.v) n - v, with the README's rule for a normal
 * facing away (n.v < 0): v is first replaced by its part along the
 * surface, normalised. */
static void ref_mirror(const double v_in[3], const double n[3], double r[3]) {
    double v[3] = {v_in[0], v_in[1], v_in[2]}, nv = dot3(n, v);
    if (nv < 0) {
        for (int k = 0; k < 3; k++) v[k] -= nv * n[k];
        normalize3(v);
        nv = 0;
    }
    for (int k = 0; k < 3; k++) r[k] = 2 * nv * n[k] - v[k];
}

/* ---- the GLSL functions through the probe ------------------------------------------ */

typedef struct probe_uniforms_t {
    float matrix[9], box_min[3], box_max[3], probe[3], centre[3], half[3];
} probe_uniforms_t;

/* Runs reflect.glsl's function `mode` on n pairs (a, b): out[i] its result. */
static void run_probe(int mode, const float (*pairs)[4], int n, const probe_uniforms_t *u, float (*out)[4]) {
    wire_t in = {0}, res;
    wire_add(&in, "pairs", WIRE_BYTES, pairs, sizeof(float[4]) * 2 * (size_t)n);
    wire_add(&in, "mode", WIRE_BYTES, &mode, sizeof mode);
    probe_uniforms_t zero = {{0}};
    if (!u) u = &zero;
    wire_add(&in, "matrix", WIRE_BYTES, u->matrix, sizeof u->matrix);
    wire_add(&in, "box_min", WIRE_BYTES, u->box_min, sizeof u->box_min);
    wire_add(&in, "box_max", WIRE_BYTES, u->box_max, sizeof u->box_max);
    wire_add(&in, "probe", WIRE_BYTES, u->probe, sizeof u->probe);
    wire_add(&in, "centre", WIRE_BYTES, u->centre, sizeof u->centre);
    wire_add(&in, "half", WIRE_BYTES, u->half, sizeof u->half);
    judge_produce("functions", &in, &res);
    judge_get(&res, "results", out, sizeof(float[4]) * (size_t)n);
    wire_free(&in), wire_free(&res);
}

static void set_pair(float (*pairs)[4], int i, const double a[3], const double b[3]) {
    for (int k = 0; k < 3; k++) pairs[2 * i][k] = (float)a[k], pairs[2 * i + 1][k] = (float)b[k];
    pairs[2 * i][3] = pairs[2 * i + 1][3] = 0;
}

/* Pairs (v, n) of unit vectors: canonical ones first (normal incidence, 45
 * degrees, grazing), then random; facing_away: n.v < 0 instead. */
static int mirror_inputs(float (*pairs)[4], bool facing_away) {
    int n = 0;
    static const double canon[][2][3] = {
        {{0, 1, 0}, {0, 1, 0}},         {{0.70710678, 0.70710678, 0}, {0, 1, 0}},
        {{1, 0, 0}, {0, 0, 1}},         {{0, 0.6, 0.8}, {0, 0, 1}},
        {{0.6, 0, 0.8}, {0.8, 0, 0.6}}, {{0, 0, 1}, {1, 0, 0}},
        {{-0.6, 0, -0.8}, {0, 0, 1}},   {{0, -0.70710678, 0.70710678}, {0, 1, 0}},
    };
    for (int i = 0; i < (int)(sizeof canon / sizeof canon[0]); i++) {
        double v[3], nn[3];
        memcpy(v, canon[i][0], sizeof v);
        memcpy(nn, canon[i][1], sizeof nn);
        if ((dot3(v, nn) < 0) == facing_away || dot3(v, nn) == 0) set_pair(pairs, n++, v, nn);
    }
    rng = facing_away ? 99u : 7u;
    while (n < 400) {
        double v[3], nn[3];
        random_unit(v), random_unit(nn);
        double d = dot3(v, nn);
        if (fabs(d) < 1e-3 || fabs(d) > 0.999 || (d < 0) != facing_away) continue;
        set_pair(pairs, n++, v, nn);
    }
    return n;
}

static void check_mirror(int mode, bool facing_away, const char *fn) {
    float(*pairs)[4] = malloc(sizeof(float[4]) * 2 * 400), (*out)[4] = malloc(sizeof(float[4]) * 400);
    cr_assert(pairs && out);
    int n = mirror_inputs(pairs, facing_away);
    run_probe(mode, pairs, n, NULL, out);
    for (int i = 0; i < n; i++) {
        double v[3] = {pairs[2 * i][0], pairs[2 * i][1], pairs[2 * i][2]};
        double nn[3] = {pairs[2 * i + 1][0], pairs[2 * i + 1][1], pairs[2 * i + 1][2]}, r[3];
        ref_mirror(v, nn, r);
        double len =
            sqrt((double)out[i][0] * out[i][0] + (double)out[i][1] * out[i][1] + (double)out[i][2] * out[i][2]);
        double err = angle_to(r, out[i]);
        if (err > 1e-3 || !(fabs(len - 1) < 1e-3))
            cr_assert_fail("%s(v = (%.3f, %.3f, %.3f), n = (%.3f, %.3f, %.3f)) gave (%.4f, %.4f, %.4f), length %.4f; "
                           "the definition%s: (%.4f, %.4f, %.4f), unit length (%.2g rad apart)",
                           fn, v[0], v[1], v[2], nn[0], nn[1], nn[2], out[i][0], out[i][1], out[i][2], len,
                           facing_away ? " with the README's rule for n.v < 0" : " r = 2(n.v)n - v", r[0], r[1], r[2],
                           err);
    }
    free(pairs), free(out);
}

Test(reflect, formula_matches_definition) { check_mirror(PROBE_MIRROR, false, "mirror_direction"); }
Test(reflect, builtin_matches_definition) { check_mirror(PROBE_MIRROR_BUILTIN, false, "mirror_direction_builtin"); }
Test(reflect, normals_facing_away_follow_the_rule) {
    check_mirror(PROBE_MIRROR, true, "mirror_direction");
    check_mirror(PROBE_MIRROR_BUILTIN, true, "mirror_direction_builtin");
}

/* world_normal(M, n) = normalize(M n); view_vector(eye, p) = normalize(eye - p). */
Test(normals, world_normal_and_view_vector) {
    enum { N = 64 };
    float pairs[2 * N][4], out[N][4];
    probe_uniforms_t u = {{0.9f, 0.3f, -0.2f, -0.4f, 1.7f, 0.1f, 0.25f, -0.5f, 0.6f}};
    rng = 5u;
    double want[N][3];
    for (int i = 0; i < N; i++) {
        double n[3], zero[3] = {0, 0, 0}, s = 0.2 + 2 * rnd();
        random_unit(n);
        for (int k = 0; k < 3; k++) n[k] *= s; /* any length in */
        set_pair(pairs, i, n, zero);
        for (int r = 0; r < 3; r++) {
            want[i][r] = 0;
            for (int c = 0; c < 3; c++) want[i][r] += u.matrix[c * 3 + r] * n[c]; /* column-major */
        }
    }
    run_probe(PROBE_WORLD_NORMAL, pairs, N, &u, out);
    for (int i = 0; i < N; i++) {
        double len =
            sqrt((double)out[i][0] * out[i][0] + (double)out[i][1] * out[i][1] + (double)out[i][2] * out[i][2]);
        if (angle_to(want[i], out[i]) > 1e-3 || fabs(len - 1) > 1e-3)
            cr_assert_fail("world_normal(M, (%.3f, %.3f, %.3f)) gave (%.4f, %.4f, %.4f) of length %.4f: expected the "
                           "direction of M n, (%.4f, %.4f, %.4f), as a unit vector",
                           pairs[2 * i][0], pairs[2 * i][1], pairs[2 * i][2], out[i][0], out[i][1], out[i][2], len,
                           want[i][0], want[i][1], want[i][2]);
    }
    for (int i = 0; i < N; i++) {
        double eye[3] = {4 * rnd() - 2, 4 * rnd() - 2, 4 * rnd() - 2},
               p[3] = {4 * rnd() - 2, 4 * rnd() - 2, 4 * rnd() - 2};
        set_pair(pairs, i, eye, p);
        for (int k = 0; k < 3; k++) want[i][k] = eye[k] - p[k];
    }
    run_probe(PROBE_VIEW_VECTOR, pairs, N, NULL, out);
    for (int i = 0; i < N; i++) {
        double len =
            sqrt((double)out[i][0] * out[i][0] + (double)out[i][1] * out[i][1] + (double)out[i][2] * out[i][2]);
        if (angle_to(want[i], out[i]) > 1e-3 || fabs(len - 1) > 1e-3)
            cr_assert_fail("view_vector(eye = (%.2f, %.2f, %.2f), p = (%.2f, %.2f, %.2f)) gave (%.4f, %.4f, %.4f) of "
                           "length %.4f: v points from the surface towards the eye, unit length",
                           pairs[2 * i][0], pairs[2 * i][1], pairs[2 * i][2], pairs[2 * i + 1][0], pairs[2 * i + 1][1],
                           pairs[2 * i + 1][2], out[i][0], out[i][1], out[i][2], len);
    }
}

/* normal_matrix(M) = N: N M3^T = k I with k > 0 exactly when N is a
 * positive multiple of the inverse transpose. */
Test(normals, normal_matrix_is_inverse_transpose) {
    enum { N = 40 };
    mat4 models[N];
    rng = 11u;
    for (int i = 0; i < N; i++) {
        vec3 axis = {(float)rnd() - 0.5f, (float)rnd() - 0.5f, (float)rnd() - 0.5f};
        glm_vec3_normalize(axis);
        glm_translate_make(models[i], (vec3){(float)(8 * rnd() - 4), (float)(8 * rnd() - 4), (float)(8 * rnd() - 4)});
        glm_rotate(models[i], (float)(6.28 * rnd()), axis);
        vec3 s = {(float)(0.2 + 3 * rnd()), (float)(0.2 + 3 * rnd()), (float)(0.2 + 3 * rnd())};
        if (i == 0) glm_vec3_fill(s, 1.5f); /* uniform */
        if (i == 1) s[0] = 4.0f, s[1] = 0.25f, s[2] = 1.0f;
        glm_scale(models[i], s);
    }
    wire_t in = {0}, res;
    wire_add(&in, "models", WIRE_BYTES, models, sizeof models);
    judge_produce("normal_matrix", &in, &res);
    float got[N][9];
    judge_get(&res, "normals", got, sizeof got);
    for (int i = 0; i < N; i++) {
        /* P = N M3^T: P_rc = sum_j N_rj M_cj (column-major storage: N_rj = got[j * 3 + r], M_cj = model[j][c]). */
        double p[3][3], k = 0;
        for (int c = 0; c < 3; c++)
            for (int r = 0; r < 3; r++) {
                p[c][r] = 0;
                for (int j = 0; j < 3; j++) p[c][r] += (double)got[i][j * 3 + r] * models[i][j][c];
            }
        k = (p[0][0] + p[1][1] + p[2][2]) / 3;
        double off = 0;
        for (int c = 0; c < 3; c++)
            for (int r = 0; r < 3; r++) off = fmax(off, fabs(p[c][r] - (r == c ? k : 0)));
        if (!(k > 0) || !(off < 1e-3 * fabs(k)))
            cr_assert_fail("normal_matrix() of a model with scale (%.2f, %.2f, %.2f) gave a matrix N with N M^T = "
                           "[%.3f %.3f %.3f; %.3f %.3f %.3f; %.3f %.3f %.3f] (M the model's upper 3x3): a normal stays "
                           "perpendicular to every transformed tangent only when that is a positive multiple of I",
                           glm_vec3_norm(models[i][0]), glm_vec3_norm(models[i][1]), glm_vec3_norm(models[i][2]),
                           p[0][0], p[1][0], p[2][0], p[0][1], p[1][1], p[2][1], p[0][2], p[1][2], p[2][2]);
    }
    wire_free(&in), wire_free(&res);
}

/* ---- box projection ------------------------------------------------------------------ */

/* Where p + t r leaves the box [lo, hi] (p inside), in double. */
static void ref_exit(const double p[3], const double r[3], const double lo[3], const double hi[3], double out[3]) {
    double t = INFINITY;
    for (int k = 0; k < 3; k++) {
        if (r[k] > 0) t = fmin(t, (hi[k] - p[k]) / r[k]);
        if (r[k] < 0) t = fmin(t, (lo[k] - p[k]) / r[k]);
    }
    for (int k = 0; k < 3; k++) out[k] = p[k] + t * r[k];
}

static void random_r(int i, double r[3]) {
    static const double axes[][3] = {{1, 0, 0},  {-1, 0, 0},    {0, 1, 0},      {0, -1, 0},    {0, 0, 1},
                                     {0, 0, -1}, {0.6, 0.8, 0}, {0, -0.6, 0.8}, {-0.8, 0, 0.6}};
    if (i < 9) {
        memcpy(r, axes[i], sizeof(double[3]));
        return;
    }
    random_unit(r);
    double s = 0.3 + 2 * rnd(); /* any length */
    for (int k = 0; k < 3; k++) r[k] *= s;
}

static void check_box(bool oriented) {
    enum { N = 300 };
    float(*pairs)[4] = malloc(sizeof(float[4]) * 2 * N), (*out)[4] = malloc(sizeof(float[4]) * N);
    double(*want)[3] = malloc(sizeof(double[3]) * N);
    cr_assert(pairs && out && want);
    probe_uniforms_t u = {{0}};
    double lo[3] = {-3.0, -0.5, -2.0}, hi[3] = {4.0, 6.0, 1.5}, probe[3] = {0.3, 1.2, -0.4};
    double rot[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, centre[3] = {0.5, 2.0, -0.6}, half[3] = {3.5, 2.5, 1.75};
    if (oriented) { /* a box turned 30 degrees about y and tilted 10 about x: columns are its axes */
        double a = 0.5235987756, b = 0.1745329252;
        double ry[3][3] = {{cos(a), 0, -sin(a)}, {0, 1, 0}, {sin(a), 0, cos(a)}};
        double rx[3][3] = {{1, 0, 0}, {0, cos(b), sin(b)}, {0, -sin(b), cos(b)}};
        for (int c = 0; c < 3; c++)
            for (int r = 0; r < 3; r++) {
                rot[c][r] = 0;
                for (int k = 0; k < 3; k++) rot[c][r] += ry[k][r] * rx[c][k];
            }
    }
    for (int c = 0; c < 3; c++) {
        for (int r = 0; r < 3; r++) u.matrix[c * 3 + r] = (float)rot[c][r];
        u.box_min[c] = (float)lo[c], u.box_max[c] = (float)hi[c], u.probe[c] = (float)probe[c];
        u.centre[c] = (float)centre[c], u.half[c] = (float)half[c];
    }
    rng = oriented ? 31u : 17u;
    for (int i = 0; i < N; i++) {
        double p[3], pl[3], r[3], rl[3], hit[3];
        random_r(i, r);
        for (int k = 0; k < 3; k++) pl[k] = -0.95 + 1.9 * rnd(); /* inside, in [-1, 1]^3 of the box */
        if (oriented) {
            double hl[3], lo2[3], hi2[3], hitl[3];
            for (int k = 0; k < 3; k++) hl[k] = pl[k] * half[k], lo2[k] = -half[k], hi2[k] = half[k];
            for (int k = 0; k < 3; k++) { /* world from box: p = centre + R hl; r's box coordinates R^T r */
                p[k] = centre[k] + rot[0][k] * hl[0] + rot[1][k] * hl[1] + rot[2][k] * hl[2];
                rl[k] = rot[k][0] * r[0] + rot[k][1] * r[1] + rot[k][2] * r[2];
            }
            ref_exit(hl, rl, lo2, hi2, hitl);
            for (int k = 0; k < 3; k++)
                hit[k] = centre[k] + rot[0][k] * hitl[0] + rot[1][k] * hitl[1] + rot[2][k] * hitl[2];
        } else {
            for (int k = 0; k < 3; k++) p[k] = lo[k] + (hi[k] - lo[k]) * (0.5 + 0.5 * pl[k]);
            ref_exit(p, r, lo, hi, hit);
        }
        set_pair(pairs, i, p, r);
        for (int k = 0; k < 3; k++) want[i][k] = hit[k] - probe[k];
    }
    run_probe(oriented ? PROBE_BOX_ORIENTED : PROBE_BOX, pairs, N, &u, out);
    const char *fn = oriented ? "box_project_oriented" : "box_project";
    for (int i = 0; i < N; i++) {
        double err = angle_to(want[i], out[i]);
        if (err > 2e-3)
            cr_assert_fail("%s(p = (%.3f, %.3f, %.3f), r = (%.3f, %.3f, %.3f)) gave the direction (%.4f, %.4f, %.4f); "
                           "the ray leaves the box at (%.4f, %.4f, %.4f), seen from the probe along (%.4f, %.4f, "
                           "%.4f) (%.3g rad apart)",
                           fn, pairs[2 * i][0], pairs[2 * i][1], pairs[2 * i][2], pairs[2 * i + 1][0],
                           pairs[2 * i + 1][1], pairs[2 * i + 1][2], out[i][0], out[i][1], out[i][2],
                           want[i][0] + probe[0], want[i][1] + probe[1], want[i][2] + probe[2], want[i][0], want[i][1],
                           want[i][2], err);
    }
    free(pairs), free(out), free(want);
}

Test(box, projection_finds_where_the_ray_leaves) { check_box(false); }
Test(box, oriented_box_projection) { check_box(true); }

/* ---- the mirror, rendered ------------------------------------------------------------ */

#define MIRROR_PX 200

/* A camera looking at the mirror from `eye`, square, 40 degrees. */
static void mirror_camera(const vec3 eye, mat4 view_proj) {
    mat4 view, proj;
    glm_lookat((float *)eye, (float *)lab09_mirror_centre, (vec3){0, 1, 0}, view);
    glm_perspective(glm_rad(40.0f), 1.0f, 0.1f, 50.0f, proj);
    glm_mat4_mul(proj, view, view_proj);
}

/* The mirror alone as the producer renders it: the lab opened with the
 * sets (and spin=0), the camera's view_proj and eye, output (OUT_*). The
 * judge's app is returned open in *app for its world. */
static void render_mirror(const char *const *sets, const mat4 view_proj, const vec3 eye, int output, app_t **app,
                          img_t *img) {
    *app = judge_open(MIRROR_PX, MIRROR_PX, NULL, sets);
    wire_t in = {0}, out;
    judge_lab_request(*app, &in);
    judge_add_view(&in, view_proj, eye, MIRROR_PX, MIRROR_PX);
    wire_add(&in, "output", WIRE_BYTES, &output, sizeof output);
    judge_produce_limited("mirror", &in, 10.0, &out);
    judge_get_image(&out, "image", MIRROR_PX, MIRROR_PX, img);
    wire_free(&in), wire_free(&out);
}

/* The analytic mirror: the sphere of radius LAB09_MIRROR_RADIUS placed by
 * `model` (the ellipsoid: a scaled one) hit by pixel (x, y)'s ray. True
 * with the reflected direction r (unit) when it is hit. */
static bool analytic_reflection(const mat4 model, const mat4 inv_view_proj, const vec3 eye, int x, int y, double r[3]) {
    vec3 far;
    rt_unproject(inv_view_proj, x, y, 1.0f, MIRROR_PX, MIRROR_PX, far);
    mat4 inv;
    glm_mat4_inv((vec4 *)model, inv);
    double d[3] = {far[0] - eye[0], far[1] - eye[1], far[2] - eye[2]};
    normalize3(d);
    /* Into object space: o' = M^-1 eye, d' = M^-1 d (a vector). */
    double o2[3], d2[3];
    for (int k = 0; k < 3; k++) {
        o2[k] = inv[3][k], d2[k] = 0;
        for (int c = 0; c < 3; c++) o2[k] += inv[c][k] * eye[c], d2[k] += inv[c][k] * d[c];
    }
    double R = LAB09_MIRROR_RADIUS, a = dot3(d2, d2), b = 2 * dot3(o2, d2), c = dot3(o2, o2) - R * R;
    double disc = b * b - 4 * a * c;
    if (disc < 0) return false;
    double t = (-b - sqrt(disc)) / (2 * a);
    if (t <= 0) return false;
    double p[3] = {o2[0] + t * d2[0], o2[1] + t * d2[1], o2[2] + t * d2[2]}, n[3], v[3];
    /* The world normal: M^-T times the object normal p / R. */
    for (int k = 0; k < 3; k++) n[k] = inv[k][0] * p[0] + inv[k][1] * p[1] + inv[k][2] * p[2];
    normalize3(n);
    for (int k = 0; k < 3; k++) v[k] = -d[k];
    ref_mirror(v, n, r);
    normalize3(r);
    return true;
}

/* Compares the mirror render (the direction cube: colour = r * 0.5 +
 * 0.5) with the analytic one, away from a one-pixel rim. */
static void check_against_analytic(const char *what, const char *const *sets, const vec3 eye, const char *report) {
    mat4 vp, inv;
    mirror_camera(eye, vp);
    glm_mat4_inv(vp, inv);
    app_t *app;
    img_t img = {0};
    render_mirror(sets, vp, eye, OUT_RADIANCE, &app, &img);
    const float(*model)[4] = app_scene(app)->objects[LAB09_MIRROR].model;
    static double r[MIRROR_PX][MIRROR_PX][3];
    static bool hit[MIRROR_PX][MIRROR_PX];
    for (int y = 0; y < MIRROR_PX; y++)
        for (int x = 0; x < MIRROR_PX; x++) hit[y][x] = analytic_reflection(model, inv, eye, x, y, r[y][x]);
    img_t expected = {0}, diff = {0};
    cr_assert(img_alloc(&expected, MIRROR_PX, MIRROR_PX, 3) && img_alloc(&diff, MIRROR_PX, MIRROR_PX, 3));
    int counted = 0, wrong = 0, missing = 0;
    double worst = 0;
    int wx = 0, wy = 0;
    for (int y = 0; y < MIRROR_PX; y++)
        for (int x = 0; x < MIRROR_PX; x++) {
            float *e = img_px(&expected, x, y), *g = img_px(&img, x, y);
            for (int k = 0; k < 3; k++) e[k] = hit[y][x] ? (float)(0.5 + 0.5 * r[y][x][k]) : 0.0f;
            bool inner = hit[y][x];
            for (int dy = -1; dy <= 1 && inner; dy++)
                for (int dx = -1; dx <= 1 && inner; dx++) {
                    int xx = x + dx, yy = y + dy;
                    inner = xx >= 0 && yy >= 0 && xx < MIRROR_PX && yy < MIRROR_PX && hit[yy][xx];
                }
            if (!inner) continue;
            counted++;
            double err = 0;
            for (int k = 0; k < 3; k++) err = fmax(err, fabs((double)g[k] - e[k]));
            if (g[3] < 0.5f) missing++, err = 1;
            img_px(&diff, x, y)[0] = (float)fmin(1, err * 10);
            if (err > 0.02) wrong++;
            if (err > worst) worst = err, wx = x, wy = y;
        }
    cr_assert(counted > 2000, "test setup: the mirror covers %d pixels", counted);
    double share = (double)wrong / counted;
    if (share > 0.01) {
        report_image(report, "expected", &expected);
        report_image(report, "actual", &img);
        report_image(report, "difference", &diff);
        double *rr = r[wy][wx];
        cr_assert_fail("%s: %.1f%% of the mirror's %d pixels (a 1-pixel rim left out) differ from the analytic mirror "
                       "by more than 0.02 (at most 1%% may), %d of them not drawn at all; worst at pixel (%d, %d): "
                       "the reflection there is (%.3f, %.3f, %.3f), so the colour should be r * 0.5 + 0.5 = (%.3f, "
                       "%.3f, %.3f), the render has (%.3f, %.3f, %.3f). See %s",
                       what, 100 * share, counted, missing, wx, wy, rr[0], rr[1], rr[2], 0.5 + 0.5 * rr[0],
                       0.5 + 0.5 * rr[1], 0.5 + 0.5 * rr[2], img_px(&img, wx, wy)[0], img_px(&img, wx, wy)[1],
                       img_px(&img, wx, wy)[2], report_path(report, "difference"));
    }
    img_free(&img), img_free(&expected), img_free(&diff);
    app_close(app);
}

static const char *const sphere_sets[] = {
    "spin=0", "object=sphere", "density=fine", "shading=per_pixel", "source=environment", NULL};

Test(mirror, sphere_matches_ray_cast) {
    check_against_analytic("the mirror sphere, per pixel", sphere_sets, (vec3){2.2f, 1.6f, 1.9f}, "mirror__sphere");
    static const char *const builtin[] = {
        "spin=0", "object=sphere", "density=fine", "shading=per_pixel", "builtin=1", "source=environment", NULL};
    check_against_analytic("the mirror sphere with builtin=1", builtin, (vec3){-1.4f, 2.4f, 1.2f},
                           "mirror__sphere_builtin");
}

Test(mirror, scaled_object_matches_analytic) {
    static const char *const sets[] = {
        "spin=0", "object=ellipsoid", "density=fine", "shading=per_pixel", "source=environment", NULL};
    check_against_analytic("the ellipsoid (a sphere scaled 1.6 x 0.6 x 1)", sets, (vec3){2.0f, 1.9f, 1.6f},
                           "mirror__ellipsoid");
}

/* The per-vertex oracle: r at the triangle's three vertices (from the
 * world-space vertex normals and the eye), interpolated by the
 * barycentrics of the pixel's ray hit. */
static void per_vertex_truth(app_t *app, const mat4 inv_vp, const vec3 eye, double (*truth)[3], bool *hit) {
    const scene_object_t *o = &app_scene(app)->objects[LAB09_MIRROR];
    mesh_cpu_t m = {0};
    cr_assert(mesh_alloc(&m, o->mesh.vertex_count, o->mesh.index_count));
    memcpy(m.positions, o->mesh.positions, sizeof(vec3) * (size_t)m.vertex_count);
    memcpy(m.normals, o->mesh.normals, sizeof(vec3) * (size_t)m.vertex_count);
    memcpy(m.indices, o->mesh.indices, sizeof(uint32_t) * (size_t)m.index_count);
    mesh_transform(&m, o->model);
    rt_scene_t *rt = rt_create(&m);
    cr_assert(rt);
    for (int y = 0; y < MIRROR_PX; y++)
        for (int x = 0; x < MIRROR_PX; x++) {
            vec3 far, d;
            rt_unproject(inv_vp, x, y, 1.0f, MIRROR_PX, MIRROR_PX, far);
            glm_vec3_sub(far, (float *)eye, d);
            glm_vec3_normalize(d);
            rt_hit_t h;
            int i = y * MIRROR_PX + x;
            hit[i] = rt_trace(rt, eye, d, 0.0f, INFINITY, &h);
            if (!hit[i]) continue;
            const uint32_t *idx = m.indices + 3 * h.triangle;
            double w[3] = {1.0 - h.barycentric[0] - h.barycentric[1], h.barycentric[0], h.barycentric[1]};
            for (int k = 0; k < 3; k++) truth[i][k] = 0;
            for (int c = 0; c < 3; c++) {
                const float *pv = m.positions[idx[c]], *nv = m.normals[idx[c]];
                double v[3] = {eye[0] - pv[0], eye[1] - pv[1], eye[2] - pv[2]}, n[3] = {nv[0], nv[1], nv[2]}, r[3];
                normalize3(v);
                ref_mirror(v, n, r);
                for (int k = 0; k < 3; k++) truth[i][k] += w[c] * r[k];
            }
        }
    rt_destroy(rt);
    mesh_free(&m);
}

/* The share of inner mirror pixels whose direction is within tol of the
 * truth (interpolated per-vertex r), and the mean angle, in degrees. */
static double agreement(const img_t *img, const double (*truth)[3], const bool *hit, double tol_deg, double *mean_deg) {
    int counted = 0, good = 0;
    double sum = 0;
    for (int y = 1; y < MIRROR_PX - 1; y++)
        for (int x = 1; x < MIRROR_PX - 1; x++) {
            int i = y * MIRROR_PX + x;
            if (!hit[i] || !hit[i - 1] || !hit[i + 1] || !hit[i - MIRROR_PX] || !hit[i + MIRROR_PX]) continue;
            const float *g = img_px((img_t *)img, x, y);
            double a = g[3] < 0.5f ? 180.0 : angle_to(truth[i], g) * 57.29577951308232;
            counted++;
            sum += a;
            if (a <= tol_deg) good++;
        }
    *mean_deg = counted ? sum / counted : 180.0;
    return counted ? (double)good / counted : 0.0;
}

Test(mirror, per_vertex_interpolates_vertex_reflections) {
    vec3 eye = {1.8f, 1.7f, 2.1f};
    mat4 vp, inv;
    mirror_camera(eye, vp);
    glm_mat4_inv(vp, inv);
    double(*truth)[3] = malloc(sizeof(double[3]) * MIRROR_PX * MIRROR_PX);
    bool *hit = malloc(sizeof(bool) * MIRROR_PX * MIRROR_PX);
    cr_assert(truth && hit);
    static const char *const coarse_vertex[] = {
        "spin=0", "object=sphere", "density=coarse", "shading=per_vertex", "source=environment", NULL};
    static const char *const coarse_pixel[] = {
        "spin=0", "object=sphere", "density=coarse", "shading=per_pixel", "source=environment", NULL};
    static const char *const fine_vertex[] = {
        "spin=0", "object=sphere", "density=fine", "shading=per_vertex", "source=environment", NULL};
    app_t *app;
    img_t img = {0};
    double mean;
    /* Coarse, per vertex: exactly the interpolated vertex reflections. */
    render_mirror(coarse_vertex, vp, eye, OUT_REFLECTION, &app, &img);
    per_vertex_truth(app, inv, eye, truth, hit);
    double share = agreement(&img, (const double(*)[3])truth, hit, 0.25, &mean);
    cr_expect(share >= 0.98,
              "shading=per_vertex on the coarse sphere (12 x 6): only %.1f%% of the pixels carry the reflection "
              "interpolated from the vertices (within 0.25 degrees; mean %.2f degrees off); in per-vertex mode r is "
              "computed in the vertex stage from that vertex's normal and view vector, and near the silhouette those "
              "normals face away from the eye: the README's rule for n.v < 0",
              100 * share, mean);
    img_free(&img);
    app_close(app);
    /* Coarse, per pixel: far from it (the normal is interpolated, not r). */
    render_mirror(coarse_pixel, vp, eye, OUT_REFLECTION, &app, &img);
    agreement(&img, (const double(*)[3])truth, hit, 0.25, &mean);
    cr_expect(mean > 1.0,
              "shading=per_pixel on the coarse sphere agrees with the per-vertex interpolation (mean %.2f degrees "
              "apart): per pixel, r comes from the interpolated normal at the pixel itself",
              mean);
    img_free(&img);
    app_close(app);
    /* Fine, per vertex: again exactly its interpolation. */
    render_mirror(fine_vertex, vp, eye, OUT_REFLECTION, &app, &img);
    per_vertex_truth(app, inv, eye, truth, hit);
    share = agreement(&img, (const double(*)[3])truth, hit, 0.25, &mean);
    cr_expect(share >= 0.98,
              "shading=per_vertex on the fine sphere (96 x 48): %.1f%% of the pixels within 0.25 "
              "degrees of the interpolated vertex reflections (mean %.2f)",
              100 * share, mean);
    app_close(app);
    /* Fine, per pixel: the two modes agree (the vertices are close enough
     * that interpolating r or n makes no visible difference). */
    static const char *const fine_pixel[] = {
        "spin=0", "object=sphere", "density=fine", "shading=per_pixel", "source=environment", NULL};
    img_t pixel = {0};
    render_mirror(fine_pixel, vp, eye, OUT_REFLECTION, &app, &pixel);
    double sum = 0, worst = 0;
    int both = 0;
    for (int i = 0; i < MIRROR_PX * MIRROR_PX; i++) {
        const float *a = &img.data[4 * i], *b = &pixel.data[4 * i];
        if (a[3] < 0.5f || b[3] < 0.5f) continue;
        double da[3] = {a[0], a[1], a[2]}, deg = angle_to(da, b) * 57.29577951308232;
        sum += deg, both++;
        worst = fmax(worst, deg);
    }
    cr_assert(both > 2000, "test setup: the fine sphere covers %d pixels in both modes", both);
    cr_expect(sum / both < 0.15,
              "on the fine sphere the per-vertex and per-pixel reflections are %.3f degrees apart on average (at "
              "most %.2f; 0.15 allowed): with vertices this close both modes must agree",
              sum / both, worst);
    img_free(&img), img_free(&pixel);
    app_close(app);
    free(truth), free(hit);
}

/* ---- the dynamic cube map ------------------------------------------------------------ */

/* Each face's camera puts centre + d (d through (s, t) of that face, by
 * the table) at NDC (2s - 1, 2t - 1), in front, within the depth range. */
Test(dynamic, face_cameras_match_the_cube_table) {
    vec3 centre = {0.7f, 1.1f, -0.4f};
    float near = 0.05f, far = 30.0f;
    wire_t in = {0}, res;
    wire_add(&in, "centre", WIRE_BYTES, centre, sizeof centre);
    wire_add(&in, "near", WIRE_BYTES, &near, sizeof near);
    wire_add(&in, "far", WIRE_BYTES, &far, sizeof far);
    judge_produce("face_cameras", &in, &res);
    mat4 views[6], projs[6];
    judge_get(&res, "views", views, sizeof views);
    judge_get(&res, "projs", projs, sizeof projs);
    for (int f = 0; f < 6; f++) {
        mat4 vp;
        glm_mat4_mul(projs[f], views[f], vp);
        for (int i = 0; i <= 4; i++)
            for (int j = 0; j <= 4; j++) {
                vec2 st = {0.1f + 0.2f * (float)i, 0.1f + 0.2f * (float)j};
                vec3 d;
                env_cube_dir(f, st, d);
                float major = fmaxf(fabsf(d[0]), fmaxf(fabsf(d[1]), fabsf(d[2])));
                for (int k = 0; k < 3; k++) { /* at view depths 2, just past near, just short of far */
                    float dist = (k == 0 ? 2.0f : k == 1 ? near * 1.5f : far * 0.9f) / major;
                    vec4 p = {centre[0] + dist * d[0], centre[1] + dist * d[1], centre[2] + dist * d[2], 1}, q;
                    glm_mat4_mulv(vp, p, q);
                    float x = q[0] / q[3], y = q[1] / q[3], z = q[2] / q[3];
                    if (!(q[3] > 0) || !(fabsf(x - (2 * st[0] - 1)) < 2e-3f) || !(fabsf(y - (2 * st[1] - 1)) < 2e-3f) ||
                        !(z > -1.0f && z < 1.0f))
                        cr_assert_fail(
                            "cube_face_camera(%d = %s): the point at distance %g along the direction the table puts at "
                            "(s, t) = (%.1f, %.1f) of that face lands at NDC (%.3f, %.3f, depth %.3f, w %.3f); it "
                            "must land at (%.1f, %.1f), in front (w > 0), within the depth range: which way the "
                            "camera looks, and its right (+s) and up (+t) per the table's sc and tc for that face, "
                            "with a 90-degree square frustum",
                            f, face_names[f], dist, st[0], st[1], x, y, z, q[3], 2 * st[0] - 1, 2 * st[1] - 1);
                }
            }
    }
    wire_free(&in), wire_free(&res);
}

/* The test scene rendered into a cube through the student's cameras:
 * every texel against a ray cast from the centre along its direction. */
Test(dynamic, objects_appear_on_their_faces) {
    app_t *app = judge_open(64, 64, NULL, (const char *const[]){"spin=0", NULL});
    wire_t in = {0}, res;
    judge_lab_request(app, &in);
    judge_produce_limited("cube_faces", &in, 10.0, &res);
    scene_t scene = {.cpu_only = true};
    cr_assert(cube_test_scene(&scene));
    rt_scene_t *rt = rt_create_scene(&scene, false);
    cr_assert(rt);
    const int n = CUBE_TEST_SIZE;
    for (int f = 0; f < 6; f++) {
        char name[8];
        snprintf(name, sizeof name, "face%d", f);
        img_t face = {0}, expected = {0};
        judge_get_image(&res, name, n, n, &face);
        cr_assert(img_alloc(&expected, n, n, 3));
        int wrong = 0;
        for (int y = 0; y < n; y++)
            for (int x = 0; x < n; x++) {
                vec2 st = {((float)x + 0.5f) / (float)n, 1.0f - ((float)y + 0.5f) / (float)n};
                vec3 d, want;
                env_cube_dir(f, st, d);
                rt_hit_t hit;
                if (rt_trace(rt, cube_test_centre, d, 0.0f, INFINITY, &hit))
                    lab09_shade(hit.albedo, hit.position, hit.normal, want);
                else
                    glm_vec3_copy((float *)cube_test_clear, want);
                glm_vec3_copy(want, img_px(&expected, x, y));
                float e = 0;
                for (int k = 0; k < 3; k++) e = fmaxf(e, fabsf(img_px(&face, x, y)[k] - want[k]));
                if (e > 0.03f) wrong++;
            }
        if (wrong > n * n / 20) {
            char report[64];
            snprintf(report, sizeof report, "dynamic__face_%d", f);
            report_image(report, "expected", &expected);
            report_image(report, "actual", &face);
            cr_assert_fail("face %d (%s) of the cube rendered through cube_face_camera(): %d of its %d texels show "
                           "something else than what lies along their direction from the centre (a ray cast along "
                           "the table's direction of each texel). Compare %s with %s: a face turned, mirrored or "
                           "swapped with another shows here",
                           f, face_names[f], wrong, n * n, report_path(report, "expected"),
                           report_path(report, "actual"));
        }
        img_free(&face), img_free(&expected);
    }
    rt_destroy(rt);
    scene_destroy(&scene);
    wire_free(&in), wire_free(&res);
    app_close(app);
}
