/* Lab 08 — graded tests, from the definitions: the judge's own mappings
 * written from REFERENCE.md (the lat-long and mirror-ball formulas, the
 * OpenGL specification's cube-map table) in double precision, GL's own
 * samplerCube for the face selection, and the judge's own conversion of
 * a test pattern and a real map to a cube, face by face. The student's C
 * and GLSL come back from the producer as data. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <criterion/criterion.h>

#include "cases.h"
#include "judge.h"
#include "oracle.h"
#include "shadelab/env.h"
#include "shadelab/gl.h"
#include "shadelab/log.h"
#include "shadelab/mesh.h"
#include "world.h"

static const double PI = 3.14159265358979323846;
static const char *const face_names[6] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};

/* ---- the definitions ----------------------------------------------------------------- */

static void ref_latlong(const double d[3], double uv[2]) {
    double len = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    uv[0] = 0.5 + atan2(d[0], -d[2]) / (2 * PI);
    uv[1] = acos(fmax(-1.0, fmin(1.0, d[1] / len))) / PI;
}

static void ref_latlong_dir(const double uv[2], double d[3]) {
    double phi = 2 * PI * (uv[0] - 0.5), theta = PI * uv[1];
    d[0] = sin(theta) * sin(phi), d[1] = cos(theta), d[2] = -sin(theta) * cos(phi);
}

static void ref_ball(const double d[3], double uv[2]) {
    double len = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    double n[3] = {d[0] / len, d[1] / len, d[2] / len + 1.0};
    double m = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    uv[0] = 0.5 + 0.5 * n[0] / m, uv[1] = 0.5 - 0.5 * n[1] / m;
}

/* The view ray (0, 0, -1) reflected off the ball's normal at (u, v). */
static bool ref_ball_dir(const double uv[2], double d[3]) {
    double x = 2 * uv[0] - 1, y = 1 - 2 * uv[1], r2 = x * x + y * y;
    if (r2 > 1) return false;
    double n[3] = {x, y, sqrt(1 - r2)}, v[3] = {0, 0, -1}, vn = -n[2];
    for (int k = 0; k < 3; k++) d[k] = v[k] - 2 * vn * n[k];
    return true;
}

/* The spec's table (REFERENCE.md, "Cube maps"): major axis, sc, tc, ma. */
static const struct {
    int axis, sign;       /* the major axis and its sign */
    int sc_axis, sc_sign; /* sc = sc_sign * r[sc_axis] */
    int tc_axis, tc_sign; /* tc = tc_sign * r[tc_axis] */
} table[6] = {
    {0, +1, 2, -1, 1, -1}, {0, -1, 2, +1, 1, -1}, {1, +1, 0, +1, 2, +1},
    {1, -1, 0, +1, 2, -1}, {2, +1, 0, +1, 1, -1}, {2, -1, 0, -1, 1, -1},
};

static void ref_face_st(int face, const double d[3], double st[2]) {
    double ma = fabs(d[table[face].axis]);
    st[0] = 0.5 * (table[face].sc_sign * d[table[face].sc_axis] / ma + 1);
    st[1] = 0.5 * (table[face].tc_sign * d[table[face].tc_axis] / ma + 1);
}

/* The faces the table allows for d: the major axis with its sign, both
 * where two magnitudes tie exactly (the spec leaves ties open). */
static int ref_faces(const double d[3], int faces[3]) {
    double a[3] = {fabs(d[0]), fabs(d[1]), fabs(d[2])}, m = fmax(a[0], fmax(a[1], a[2]));
    int n = 0;
    for (int k = 0; k < 3; k++)
        if (a[k] == m) faces[n++] = 2 * k + (d[k] < 0);
    return n;
}

static void ref_cube_dir(int face, const double st[2], double d[3]) {
    double sc = 2 * st[0] - 1, tc = 2 * st[1] - 1;
    d[table[face].axis] = table[face].sign;
    d[table[face].sc_axis] = table[face].sc_sign * sc;
    d[table[face].tc_axis] = table[face].tc_sign * tc;
    double len = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (int k = 0; k < 3; k++) d[k] /= len;
}

static double angle(const double a[3], const float b[3]) {
    double bl = sqrt((double)b[0] * b[0] + (double)b[1] * b[1] + (double)b[2] * b[2]);
    if (!(bl > 0)) return PI;
    double c[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    return atan2(sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]), dot);
}

/* ---- inputs ------------------------------------------------------------------------------ */

static unsigned rng;
static double rnd(void) {
    rng = rng * 1664525u + 1013904223u;
    return (double)(rng >> 8) / 16777216.0;
}
static void random_dir(double d[3]) {
    double z = 2 * rnd() - 1, phi = 2 * PI * rnd(), r = sqrt(1 - z * z);
    d[0] = r * cos(phi), d[1] = r * sin(phi), d[2] = z;
}

/* Directions: the six axes, their diagonals (exact ties), points just off
 * every edge and corner of the cube, then random ones. */
static int test_dirs(float (*out)[4], int random_count) {
    int n = 0;
    for (int k = 0; k < 6; k++) {
        float d[4] = {0};
        d[k / 2] = k % 2 ? -1.0f : 1.0f;
        memcpy(out[n++], d, sizeof d);
    }
    for (int i = 0; i < 27; i++) {
        int c[3] = {i % 3 - 1, i / 3 % 3 - 1, i / 9 - 1};
        if (!c[0] && !c[1] && !c[2]) continue;
        for (int nudge = 0; nudge < 4; nudge++) { /* on the edge or corner, and a hair off it each way */
            float d[4] = {(float)c[0], (float)c[1], (float)c[2], 0};
            if (nudge) d[(nudge - 1) % 3] *= 1.0f + 1e-4f * (float)(nudge == 3 ? -1 : 1);
            memcpy(out[n++], d, sizeof d);
        }
    }
    rng = 2024u;
    for (int i = 0; i < random_count; i++) {
        double d[3];
        random_dir(d);
        float s = (float)(0.3 + 2.0 * rnd()); /* any length */
        out[n][0] = (float)d[0] * s, out[n][1] = (float)d[1] * s, out[n][2] = (float)d[2] * s, out[n][3] = 0;
        n++;
    }
    return n;
}

static void to_double(const float *f, double d[3]) { d[0] = f[0], d[1] = f[1], d[2] = f[2]; }

/* ---- the C functions --------------------------------------------------------------------- */

#define RANDOM_DIRS 10000
typedef struct c_results_t {
    wire_t out;
    float (*dirs)[4], (*uvs)[4];
    int nd, nu;
    const float (*latlong)[4], (*latlong_dir)[4], (*ball)[4], (*ball_dir)[4], (*cube)[4], (*cube_dir)[4];
} c_results_t;

/* The student's C functions on the test directions and on (u, v) points:
 * uvs[i] = random (u, v) in [0, 1]^2 and, for cube_dir, a face in z. */
static void c_results(c_results_t *r) {
    memset(r, 0, sizeof *r);
    r->dirs = calloc(RANDOM_DIRS + 256, sizeof *r->dirs);
    r->uvs = calloc(4096, sizeof *r->uvs);
    cr_assert(r->dirs && r->uvs);
    r->nd = test_dirs(r->dirs, RANDOM_DIRS);
    rng = 77u;
    r->nu = 4096;
    for (int i = 0; i < r->nu; i++)
        r->uvs[i][0] = (float)rnd(), r->uvs[i][1] = (float)rnd(), r->uvs[i][2] = (float)(i % 6);
    wire_t in = {0};
    wire_add(&in, "dirs", WIRE_BYTES, r->dirs, sizeof *r->dirs * (size_t)r->nd);
    wire_add(&in, "uvs", WIRE_BYTES, r->uvs, sizeof *r->uvs * (size_t)r->nu);
    judge_produce("c_functions", &in, &r->out);
    wire_free(&in);
    int n;
    judge_get_array(&r->out, "latlong", sizeof(float[4]), &r->latlong, &n);
    cr_assert_eq(n, r->nd);
    judge_get_array(&r->out, "latlong_dir", sizeof(float[4]), &r->latlong_dir, &n);
    judge_get_array(&r->out, "ball", sizeof(float[4]), &r->ball, &n);
    judge_get_array(&r->out, "ball_dir", sizeof(float[4]), &r->ball_dir, &n);
    judge_get_array(&r->out, "cube", sizeof(float[4]), &r->cube, &n);
    judge_get_array(&r->out, "cube_dir", sizeof(float[4]), &r->cube_dir, &n);
    cr_assert_eq(n, r->nu);
}

static void c_free(c_results_t *r) {
    wire_free(&r->out);
    free(r->dirs), free(r->uvs);
}

/* u differs by whole turns only at the poles (any u is right there). */
static double u_error(double got, double want) {
    double e = fabs(got - want);
    return fmin(e, fabs(e - 1.0));
}

static void check_latlong_forward(const char *who, const float (*dirs)[4], const float (*got)[4], int n) {
    for (int i = 0; i < n; i++) {
        double d[3], want[2];
        to_double(dirs[i], d);
        ref_latlong(d, want);
        double len = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        bool pole = fabs(d[1]) / len > 0.99999;
        double eu = pole ? 0 : u_error(got[i][0], want[0]), ev = fabs(got[i][1] - want[1]);
        if (!(eu <= 2e-4 && ev <= 2e-4)) /* written so that NaN fails */
            cr_assert_fail("%s(%g, %g, %g) gave (u, v) = (%.5f, %.5f), the definition (%.5f, %.5f): u = 1/2 + "
                           "atan2(x, -z) / 2pi (the centre column looks along -z, u = 3/4 along +x), v = theta / pi "
                           "from +y (v = 0 looks up)",
                           who, d[0], d[1], d[2], got[i][0], got[i][1], want[0], want[1]);
    }
}

Test(latlong, forward_matches_definition, .timeout = 60) {
    c_results_t r;
    c_results(&r);
    check_latlong_forward("dir_to_latlong", (const float(*)[4])r.dirs, r.latlong, r.nd);
    c_free(&r);
}

static void check_latlong_inverse(const char *who, const float (*uvs)[4], const float (*got)[4], int n) {
    for (int i = 0; i < n; i++) {
        double uv[2] = {uvs[i][0], uvs[i][1]}, want[3];
        if (uv[1] < 0.01 || uv[1] > 0.99) continue; /* by the poles, where float precision ends */
        ref_latlong_dir(uv, want);
        double e = angle(want, got[i]);
        double len =
            sqrt((double)got[i][0] * got[i][0] + (double)got[i][1] * got[i][1] + (double)got[i][2] * got[i][2]);
        if (!(e <= 1e-4 && fabs(len - 1) <= 1e-4))
            cr_assert_fail("%s(%.4f, %.4f) gave (%g, %g, %g), %.2g rad from the definition's (%.4f, %.4f, %.4f) "
                           "(length %g; it must be a unit vector)",
                           who, uv[0], uv[1], got[i][0], got[i][1], got[i][2], e, want[0], want[1], want[2], len);
    }
}

Test(latlong, inverse_round_trip, .timeout = 60) {
    c_results_t r;
    c_results(&r);
    check_latlong_inverse("latlong_to_dir", (const float(*)[4])r.uvs, r.latlong_dir, r.nu);
    c_free(&r);
}

static void check_ball_forward(const char *who, const float (*dirs)[4], const float (*got)[4], int n) {
    for (int i = 0; i < n; i++) {
        double d[3], want[2];
        to_double(dirs[i], d);
        double len = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        if (d[2] / len < -0.95) continue; /* near the rim, where float precision ends */
        ref_ball(d, want);
        if (!(fabs(got[i][0] - want[0]) <= 2e-4 && fabs(got[i][1] - want[1]) <= 2e-4))
            cr_assert_fail("%s(%g, %g, %g) gave (%.5f, %.5f), the definition (%.5f, %.5f): n = normalize(d + "
                           "(0, 0, 1)), (u, v) = (1/2 + n.x / 2, 1/2 - n.y / 2) (image up is +y)",
                           who, d[0], d[1], d[2], got[i][0], got[i][1], want[0], want[1]);
    }
}

Test(ball, forward_matches_definition, .timeout = 60) {
    c_results_t r;
    c_results(&r);
    check_ball_forward("dir_to_ball", (const float(*)[4])r.dirs, r.ball, r.nd);
    c_free(&r);
}

static void check_ball_inverse(const char *who, const float (*uvs)[4], const float (*got)[4], int n, bool glsl) {
    int inside = 0;
    for (int i = 0; i < n; i++) {
        double uv[2] = {uvs[i][0], uvs[i][1]}, want[3];
        double r2 = (2 * uv[0] - 1) * (2 * uv[0] - 1) + (1 - 2 * uv[1]) * (1 - 2 * uv[1]);
        if (fabs(r2 - 1) < 1e-3) continue; /* on the rim */
        bool in = ref_ball_dir(uv, want);
        bool said = glsl ? (got[i][0] != 0 || got[i][1] != 0 || got[i][2] != 0) : got[i][3] != 0;
        if (in != said)
            cr_assert_fail("%s(%.4f, %.4f): the point is %s the ball's disc, but %s", who, uv[0], uv[1],
                           in ? "inside" : "outside",
                           glsl ? (in ? "a zero vector came back" : "a direction came back")
                                : (in ? "it returned false" : "it returned true"));
        if (!in || r2 > 0.98) continue; /* the last rim is too steep for float */
        inside++;
        double e = angle(want, got[i]);
        double len = sqrt((double)got[i][0] * got[i][0] + (double)got[i][1] * got[i][1] + (double)got[i][2] * got[i][2]);
        if (!(e <= 2e-4 && fabs(len - 1) <= 1e-4))
            cr_assert_fail("%s(%.4f, %.4f) gave (%g, %g, %g), %.2g rad from the definition's (%.4f, %.4f, %.4f) "
                           "(length %g; a unit vector): the view ray (0, 0, -1) reflected off the ball's normal",
                           who, uv[0], uv[1], got[i][0], got[i][1], got[i][2], e, want[0], want[1], want[2], len);
    }
    cr_assert(inside > n / 2, "test setup: %d points inside", inside);
}

Test(ball, inverse_and_disc, .timeout = 60) {
    c_results_t r;
    c_results(&r);
    check_ball_inverse("ball_to_dir", (const float(*)[4])r.uvs, r.ball_dir, r.nu, false);
    c_free(&r);
}

/* (face, s, t) against the table at every test direction. */
static void check_faces(const char *who, const float (*dirs)[4], const float (*got)[4], int n) {
    for (int i = 0; i < n; i++) {
        double d[3];
        to_double(dirs[i], d);
        int faces[3], nf = ref_faces(d, faces), face = (int)got[i][2], which = -1;
        for (int k = 0; k < nf; k++)
            if (faces[k] == face) which = k;
        if (which < 0)
            cr_assert_fail("%s(%g, %g, %g) picked face %d (%s); the largest |component| with its sign is face %s%s",
                           who, d[0], d[1], d[2], face, face >= 0 && face < 6 ? face_names[face] : "none",
                           face_names[faces[0]], nf > 1 ? " (or another of the tied ones)" : "");
        double st[2];
        ref_face_st(face, d, st);
        if (!(fabs(got[i][0] - st[0]) <= 1e-4 && fabs(got[i][1] - st[1]) <= 1e-4))
            cr_assert_fail("%s(%g, %g, %g) on face %s gave (s, t) = (%.5f, %.5f), the table (%.5f, %.5f): %s%s "
                           "divided by |ma|, then (x + 1) / 2",
                           who, d[0], d[1], d[2], face_names[face], got[i][0], got[i][1], st[0], st[1],
                           fabs(got[i][0] - st[0]) > 1e-4 ? "s from sc = " : "t from tc = ",
                           fabs(got[i][0] - st[0]) > 1e-4 ? (table[face].sc_sign > 0 ? "+r" : "-r")
                                                          : (table[face].tc_sign > 0 ? "+r" : "-r"));
    }
}

Test(cube, face_and_st_match_the_spec_table, .timeout = 60) {
    c_results_t r;
    c_results(&r);
    check_faces("cube_face", (const float(*)[4])r.dirs, r.cube, r.nd);
    c_free(&r);
}

static void check_cube_dirs(const char *who, const float (*in)[4], const float (*got)[4], int n) {
    for (int i = 0; i < n; i++) {
        int face = (int)in[i][2];
        double st[2] = {in[i][0], in[i][1]}, want[3];
        ref_cube_dir(face, st, want);
        double e = angle(want, got[i]);
        double len =
            sqrt((double)got[i][0] * got[i][0] + (double)got[i][1] * got[i][1] + (double)got[i][2] * got[i][2]);
        if (!(e <= 1e-4 && fabs(len - 1) <= 1e-4))
            cr_assert_fail("%s(%s, s %.4f, t %.4f) gave (%g, %g, %g), %.2g rad from the table's (%.4f, %.4f, %.4f) "
                           "(length %g; a unit vector)",
                           who, face_names[face], st[0], st[1], got[i][0], got[i][1], got[i][2], e, want[0], want[1],
                           want[2], len);
    }
}

Test(cube, inverse_matches_the_table, .timeout = 60) {
    c_results_t r;
    c_results(&r);
    check_cube_dirs("cube_dir", (const float(*)[4])r.uvs, r.cube_dir, r.nu);
    c_free(&r);
}

/* GL itself, in the judge: a nearest-filtered cube whose texels hold
 * (face, x, y) looked up at the test directions. Where GL's texel is
 * clear (not on a texel border, not a tie), the student's cube_face and
 * (s, t) must name the same texel. */
Test(cube, selection_agrees_with_gl, .timeout = 60) {
    enum { N = 16 };
    c_results_t r;
    c_results(&r);
    app_t *app = judge_open(64, 64, NULL, NULL);
    img_t faces[6];
    for (int f = 0; f < 6; f++) {
        cr_assert(img_alloc(&faces[f], N, N, 3));
        for (int y = 0; y < N; y++)
            for (int x = 0; x < N; x++) {
                float *p = img_px(&faces[f], x, y);
                p[0] = (float)f, p[1] = (float)x, p[2] = (float)y;
            }
    }
    tex_t cube, input, target;
    fbo_t fbo;
    cr_assert(env_cube_upload(&cube, faces));
    glBindTexture(GL_TEXTURE_CUBE_MAP, cube.id);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    int n = r.nd > 4096 ? 4096 : r.nd;
    img_t in = {0};
    cr_assert(img_alloc(&in, n, 1, 4));
    memcpy(in.data, r.dirs, sizeof(float[4]) * (size_t)n);
    cr_assert(tex_create(&input,
                         &(tex_desc_t){.width = n, .height = 1, .format = GL_RGBA32F, .nearest = true, .image = &in}));
    cr_assert(tex_create(&target, &(tex_desc_t){.width = n, .height = 1, .format = GL_RGBA32F, .nearest = true}));
    cr_assert(fbo_create(&fbo, &(fbo_desc_t){.color = &target}));
    shd_t prog;
    cr_assert(shd_create(&prog, &(shd_desc_t){.vs = "fullscreen.vert",
                                              .fs = "gl_lookup.frag",
                                              .dirs = {SHADELAB_ROOT_DIR "/tests/08_environment_maps/shaders",
                                                       SHADELAB_ROOT_DIR "/common/shaders"}}),
              "%s", prog.error);
    fbo_bind(&fbo);
    shd_use(&prog);
    tex_bind(&input, 0);
    tex_bind(&cube, 1);
    shd_set_int(&prog, "u_in", 0);
    shd_set_int(&prog, "u_cube", 1);
    mesh_draw_fullscreen();
    img_t gl = {0};
    cr_assert(tex_read(&target, 0, &gl));
    int compared = 0;
    for (int i = 0; i < n; i++) {
        double d[3];
        to_double(r.dirs[i], d);
        int tied[3];
        if (ref_faces(d, tied) > 1) continue; /* the spec leaves ties open */
        double st[2];
        ref_face_st(tied[0], d, st);
        double fx = st[0] * N, fy = (1 - st[1]) * N; /* the face image's rows: row 0 at t = 1 */
        if (fabs(fx - round(fx)) < 0.01 || fabs(fy - round(fy)) < 0.01) continue; /* on a texel border */
        const float *g = img_px(&gl, i, 0), *s = r.cube[i];
        int sx = (int)floor(s[0] * N), sy = (int)floor((1 - s[1]) * N);
        compared++;
        if ((int)s[2] != (int)g[0] || sx != (int)g[1] || sy != (int)g[2])
            cr_assert_fail("direction (%g, %g, %g): GL's samplerCube reads face %s texel (%d, %d), but cube_face gives "
                           "face %s, (s, t) = (%.4f, %.4f), which is texel (%d, %d)",
                           d[0], d[1], d[2], face_names[(int)g[0] % 6], (int)g[1], (int)g[2],
                           (int)s[2] >= 0 && (int)s[2] < 6 ? face_names[(int)s[2]] : "none", s[0], s[1], sx, sy);
    }
    cr_assert(compared > n / 2, "test setup: only %d directions compared", compared);
    for (int f = 0; f < 6; f++) img_free(&faces[f]);
    img_free(&in), img_free(&gl);
    shd_destroy(&prog);
    fbo_destroy(&fbo);
    tex_destroy(&cube), tex_destroy(&input), tex_destroy(&target);
    app_close(app);
    c_free(&r);
}

/* ---- the GLSL functions ------------------------------------------------------------------ */

/* One GLSL function (mode) on inputs, through the producer's probe. */
static const float (*glsl_results(int mode, const float (*in)[4], int n, wire_t *out))[4] {
    wire_t req = {0};
    wire_add(&req, "inputs", WIRE_BYTES, in, sizeof(float[4]) * (size_t)n);
    wire_add(&req, "mode", WIRE_BYTES, &mode, sizeof mode);
    judge_produce("glsl_functions", &req, out);
    wire_free(&req);
    const float(*res)[4];
    int count;
    judge_get_array(out, "results", sizeof(float[4]), &res, &count);
    cr_assert_eq(count, n);
    return res;
}

static int glsl_inputs(float (*dirs)[4], float (*uvs)[4]) {
    int n = test_dirs(dirs, 4096 - 128);
    rng = 99u;
    for (int i = 0; i < 4096; i++)
        uvs[i][0] = (float)rnd(), uvs[i][1] = (float)rnd(), uvs[i][2] = (float)(i % 6), uvs[i][3] = 0;
    return n;
}

Test(glsl, latlong_follows_the_same_rules, .timeout = 60) {
    static float dirs[4096][4], uvs[4096][4];
    int n = glsl_inputs(dirs, uvs);
    wire_t a, b;
    check_latlong_forward("env_dir_to_latlong", (const float(*)[4])dirs,
                          glsl_results(PROBE_DIR_TO_LATLONG, (const float(*)[4])dirs, n, &a), n);
    check_latlong_inverse("env_latlong_to_dir", (const float(*)[4])uvs,
                          glsl_results(PROBE_LATLONG_TO_DIR, (const float(*)[4])uvs, 4096, &b), 4096);
    wire_free(&a), wire_free(&b);
}

Test(glsl, ball_follows_the_same_rules, .timeout = 60) {
    static float dirs[4096][4], uvs[4096][4];
    int n = glsl_inputs(dirs, uvs);
    wire_t a, b;
    check_ball_forward("env_dir_to_ball", (const float(*)[4])dirs,
                       glsl_results(PROBE_DIR_TO_BALL, (const float(*)[4])dirs, n, &a), n);
    check_ball_inverse("env_ball_to_dir", (const float(*)[4])uvs,
                       glsl_results(PROBE_BALL_TO_DIR, (const float(*)[4])uvs, 4096, &b), 4096, true);
    wire_free(&a), wire_free(&b);
}

Test(glsl, cube_follows_the_spec_table, .timeout = 60) {
    static float dirs[4096][4], uvs[4096][4];
    int n = glsl_inputs(dirs, uvs);
    wire_t a, b;
    check_faces("env_cube_face", (const float(*)[4])dirs, glsl_results(PROBE_CUBE_FACE, (const float(*)[4])dirs, n, &a),
                n);
    check_cube_dirs("env_cube_dir", (const float(*)[4])uvs,
                    glsl_results(PROBE_CUBE_DIR, (const float(*)[4])uvs, 4096, &b), 4096);
    wire_free(&a), wire_free(&b);
}

/* ---- the conversion ---------------------------------------------------------------------- */

/* The judge's cube from a lat-long image: every texel centre's direction
 * (face image rows from t = 1 down) looked up bilinearly, u wrapping. */
static void ref_cube(const img_t *ll, int size, img_t faces[6]) {
    for (int f = 0; f < 6; f++) {
        cr_assert(img_alloc(&faces[f], size, size, 3));
        for (int y = 0; y < size; y++)
            for (int x = 0; x < size; x++) {
                double st[2] = {(x + 0.5) / size, 1 - (y + 0.5) / size}, d[3], uv[2];
                ref_cube_dir(f, st, d);
                ref_latlong(d, uv);
                env_bilinear(ll, (float)(uv[0] * ll->width), (float)(uv[1] * ll->height), 0, 0, ll->width, ll->height,
                             true, img_px(&faces[f], x, y));
            }
    }
}

/* Mean relative error of a against b (RGB), with a transform of a's
 * texel positions: 0 as is, 1 mirrored left-right, 2 upside down, 3 turned
 * half round, 4 transposed, 5 turned a quarter clockwise, 6 anticlockwise. */
static double face_error(const img_t *a, const img_t *b, int transform) {
    int n = b->width;
    double err = 0, sum = 0;
    for (int y = 0; y < n; y++)
        for (int x = 0; x < n; x++) {
            int ax = x, ay = y;
            switch (transform) {
            case 1: ax = n - 1 - x; break;
            case 2: ay = n - 1 - y; break;
            case 3: ax = n - 1 - x, ay = n - 1 - y; break;
            case 4: ax = y, ay = x; break;
            case 5: ax = y, ay = n - 1 - x; break;
            case 6: ax = n - 1 - y, ay = x; break;
            default: break;
            }
            const float *p = img_px(a, ax, ay), *q = img_px(b, x, y);
            for (int c = 0; c < 3; c++) err += fabs(p[c] - q[c]), sum += fabs(q[c]);
        }
    return sum > 0 ? err / sum : err;
}

static const char *const transform_names[7] = {"as it is",
                                               "mirrored left-right (s reversed)",
                                               "upside down (t reversed: row 0 of a face image is at t = 1)",
                                               "turned half round",
                                               "transposed (s and t swapped)",
                                               "turned a quarter clockwise",
                                               "turned a quarter anticlockwise"};

/* The student's faces against the judge's: each within 1 % mean relative
 * error; otherwise, what the face holds instead (another face, or this
 * face mirrored or turned). */
static void check_cube(const char *name, const char *who, img_t got[6], img_t want[6]) {
    for (int f = 0; f < 6; f++) {
        double e = face_error(&got[f], &want[f], 0);
        if (e < 0.01) continue;
        double best = e;
        int best_face = f, best_t = 0;
        for (int k = 0; k < 6; k++)
            for (int t = 0; t < 7; t++) {
                double et = face_error(&got[f], &want[k], t);
                if (et < best) best = et, best_face = k, best_t = t;
            }
        report_image(name, "actual", &got[f]);
        report_image(name, "expected", &want[f]);
        if (best < 0.01)
            cr_assert_fail("%s: face %s (GL_TEXTURE_CUBE_MAP_POSITIVE_X + %d) differs from the reference by %.1f%%: "
                           "it holds face %s %s",
                           who, face_names[f], f, 100 * e, face_names[best_face], transform_names[best_t]);
        cr_assert_fail("%s: face %s (GL_TEXTURE_CUBE_MAP_POSITIVE_X + %d) differs from the reference by %.1f%% on "
                       "average (1%% allowed); it is no other face, mirrored or turned, either: does each texel hold "
                       "the panorama in the direction through the texel's centre, interpolated between the "
                       "panorama's pixels (where are their centres)?",
                       who, face_names[f], f, 100 * e);
    }
}

/* A test pattern: colour from the direction, with stripes of latitude and
 * longitude, so that every face is different and no face is symmetric. */
static void pattern(int w, img_t *ll) {
    cr_assert(img_alloc(ll, w, w / 2, 3));
    for (int y = 0; y < w / 2; y++)
        for (int x = 0; x < w; x++) {
            double uv[2] = {(x + 0.5) / w, (y + 0.5) / (w / 2)}, d[3];
            ref_latlong_dir(uv, d);
            float stripe = (float)(0.75 + 0.25 * sin(12 * PI * uv[0]) * sin(8 * PI * uv[1]));
            float *p = img_px(ll, x, y);
            for (int c = 0; c < 3; c++) p[c] = stripe * (float)(0.1 + 0.5 * (d[c] + 1));
        }
}

static void produce_cube(const char *case_name, const img_t *ll, int size, img_t faces[6]) {
    wire_t in = {0}, out;
    wire_add(&in, "width", WIRE_BYTES, &ll->width, sizeof ll->width);
    wire_add(&in, "pixels", WIRE_BYTES, ll->data, sizeof(float) * 3 * (size_t)ll->width * (size_t)ll->height);
    wire_add(&in, "size", WIRE_BYTES, &size, sizeof size);
    judge_produce(case_name, &in, &out);
    for (int f = 0; f < 6; f++) {
        char name[8];
        snprintf(name, sizeof name, "face%d", f);
        judge_get_image(&out, name, size, size, &faces[f]);
    }
    wire_free(&in), wire_free(&out);
}

/* The pattern at two sizes, then (real_map) a shipped map: its sun is
 * thousands of times brighter than its sky, too bright for the GPU's
 * filtering precision to meet 1 % (llvmpipe interpolates with 8-bit
 * weights), so the GPU is judged on the pattern alone. */
static void check_conversion(const char *case_name, const char *who, bool real_map) {
    img_t ll = {0}, got[6], want[6];
    int sizes[2] = {24, 57};
    for (int k = 0; k < (real_map ? 3 : 2); k++) {
        if (k < 2) {
            pattern(k ? 512 : 256, &ll);
        } else {
            env_image_t e;
            char path[512];
            snprintf(path, sizeof path, "%s/assets/env/%s.exr", SHADELAB_ROOT_DIR, env_shipped[1]);
            cr_assert(env_load(&e, &(env_desc_t){.path = path, .max_size = 512}), "%s", log_last_error());
            ll = e.img;
        }
        int size = k < 2 ? sizes[k] : 48;
        produce_cube(case_name, &ll, size, got);
        ref_cube(&ll, size, want);
        char name[64];
        snprintf(name, sizeof name, "%s_%d", case_name, k);
        check_cube(name, who, got, want);
        for (int f = 0; f < 6; f++) img_free(&got[f]), img_free(&want[f]);
        img_free(&ll);
    }
}

Test(convert, cpu_cube_matches_reference, .timeout = 120) { check_conversion("cube_cpu", "latlong_to_cube()", true); }

Test(convert, gpu_cube_matches_reference, .timeout = 120) {
    check_conversion("cube_gpu", "env_convert.frag with your env_map.glsl (env_cube_dir, env_dir_to_latlong)", false);
}

/* ---- going further: texel solid angles ------------------------------------------------- */

/* The solid angle of a texel by integrating the projected area numerically
 * (a fine midpoint rule): no closed form, unlike the student's. */
static double numeric_solid_angle(int size, int x, int y) {
    const int k = size == 1 ? 400 : 256; /* its own error: under 1e-6 relative */
    double sum = 0, da = 2.0 / size / k;
    for (int j = 0; j < k; j++)
        for (int i = 0; i < k; i++) {
            double a = -1 + (x + (i + 0.5) / k) * 2.0 / size, b = -1 + (y + (j + 0.5) / k) * 2.0 / size;
            sum += da * da / pow(1 + a * a + b * b, 1.5);
        }
    return sum;
}

Test(solid_angle, exact_and_sums_to_a_sixth_of_the_sphere, .timeout = 60) {
    int sizes[3] = {1, 5, 32};
    for (int s = 0; s < 3; s++) {
        int size = sizes[s], n;
        wire_t in = {0}, out;
        wire_add(&in, "size", WIRE_BYTES, &size, sizeof size);
        judge_produce("solid_angle", &in, &out);
        const double *omega;
        judge_get_array(&out, "omega", sizeof(double), &omega, &n);
        cr_assert_eq(n, size * size);
        double total = 0;
        for (int i = 0; i < n; i++) total += omega[i];
        cr_expect(fabs(total - 4 * PI / 6) < 1e-6,
                  "cube_texel_solid_angle(): the %d x %d texels of a face add up to %.10f sr, not 4 pi / 6 = %.10f",
                  size, size, total, 4 * PI / 6);
        for (int y = 0; y < size; y++)
            for (int x = 0; x < size; x++) {
                if (size == 32 && (x % 5 || y % 7)) continue;
                double want = numeric_solid_angle(size, x, y), got = omega[y * size + x];
                cr_assert(fabs(got - want) <= 1e-5 * want, /* NaN fails */
                          "cube_texel_solid_angle(%d, %d, %d) = %.8g, the texel's solid angle is %.8g (relative error "
                          "%.1e): F at the four corners, (1,1) - (0,1) - (1,0) + (0,0)",
                          size, x, y, got, want, fabs(got - want) / want);
            }
        wire_free(&in), wire_free(&out);
    }
}
