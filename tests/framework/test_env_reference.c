/* env (lab 08's answers, library shadelab_env): the mappings at known
 * directions and in round trips, the face selection against GL's own
 * samplerCube, the crosses' unfolding (neighbours on the sphere are
 * neighbours in the cross where the cells are joined), the GLSL twins
 * against the C, and the GPU conversion against the CPU one. */
#define _XOPEN_SOURCE 700 /* mkdtemp, nftw */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <criterion/criterion.h>

#include "shadelab/ctx.h"
#include "shadelab/env.h"
#include "shadelab/gl.h"
#include "shadelab/log.h"
#include "shadelab/mesh.h"
#include "tmpdir.h"

static unsigned rng = 12345u;
static float rnd(void) {
    rng = rng * 1664525u + 1013904223u;
    return (float)(rng >> 8) / 16777216.0f;
}
/* A uniformly distributed unit direction. */
static void random_dir(vec3 d) {
    float z = 2.0f * rnd() - 1.0f, phi = 6.2831853f * rnd(), r = sqrtf(1.0f - z * z);
    d[0] = r * cosf(phi), d[1] = r * sinf(phi), d[2] = z;
}
static double angle_between(const vec3 a, const vec3 b) {
    vec3 c;
    glm_vec3_cross((float *)a, (float *)b, c);
    return atan2(glm_vec3_norm(c), glm_vec3_dot((float *)a, (float *)b));
}

Test(env_ref, known_directions) {
    struct {
        vec3 d;
        vec2 latlong;
    } cases[] = {{{0, 0, -1}, {0.5f, 0.5f}},  {{1, 0, 0}, {0.75f, 0.5f}},
                 {{-1, 0, 0}, {0.25f, 0.5f}}, {{0, 1, 0}, {0.5f, 0.0f}},
                 {{0, -1, 0}, {0.5f, 1.0f}},  {{0, 0.70710678f, -0.70710678f}, {0.5f, 0.25f}}};
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        vec2 uv;
        env_dir_to_latlong(cases[i].d, uv);
        bool pole = fabsf(cases[i].d[1]) == 1.0f; /* any u is right there */
        cr_expect((pole || fabsf(uv[0] - cases[i].latlong[0]) < 1e-5f) && fabsf(uv[1] - cases[i].latlong[1]) < 1e-5f,
                  "lat-long of (%g, %g, %g): (%g, %g)", cases[i].d[0], cases[i].d[1], cases[i].d[2], uv[0], uv[1]);
    }
    vec2 uv;
    env_dir_to_latlong((vec3){0, 0, 1}, uv);
    cr_expect(fabsf(uv[0] - 0.0f) < 1e-5f || fabsf(uv[0] - 1.0f) < 1e-5f, "+z is at the left and right edges");
    env_dir_to_ball((vec3){0, 0, 1}, uv);
    cr_expect(fabsf(uv[0] - 0.5f) < 1e-6f && fabsf(uv[1] - 0.5f) < 1e-6f, "+z (towards the camera) is the centre");
    env_dir_to_ball((vec3){0, 1, 0}, uv);
    cr_expect(fabsf(uv[0] - 0.5f) < 1e-6f && fabsf(uv[1] - (0.5f - 0.5f * 0.70710678f)) < 1e-5f,
              "+y reflects at 45 degrees up the ball: (%g, %g)", uv[0], uv[1]);
    env_dir_to_angular((vec3){1, 0, 0}, uv);
    cr_expect(fabsf(uv[0] - 0.75f) < 1e-6f && fabsf(uv[1] - 0.5f) < 1e-6f, "angular: 90 degrees is half the radius");
    env_dir_to_angular((vec3){0, 1, 0}, uv);
    cr_expect(fabsf(uv[0] - 0.5f) < 1e-6f && fabsf(uv[1] - 0.25f) < 1e-6f, "angular: up is above the centre: (%g, %g)",
              uv[0], uv[1]);
    env_dir_to_angular((vec3){0.001f, 0, -1}, uv);
    cr_expect(uv[0] > 0.99f && fabsf(uv[1] - 0.5f) < 1e-3f, "angular: backwards is the rim: (%g, %g)", uv[0], uv[1]);
    env_dir_to_ball((vec3){1, 0, 0}, uv);
    cr_expect(fabsf(uv[0] - (0.5f + 0.5f * 0.70710678f)) < 1e-5f && fabsf(uv[1] - 0.5f) < 1e-6f,
              "ball: +x reflects right of the centre: (%g, %g)", uv[0], uv[1]);
    vec3 centre;
    cr_expect(env_ball_to_dir((vec2){0.5f, 0.5f}, centre) && fabsf(centre[2] - 1.0f) < 1e-6f,
              "ball: the centre looks back at the camera, +z");
    vec3 d;
    cr_expect(!env_ball_to_dir((vec2){0.02f, 0.02f}, d) && !env_angular_to_dir((vec2){0.99f, 0.99f}, d),
              "corners outside the disc map to no direction");
    /* The six face centres and the spec's table at one off-centre point each. */
    static const float axes[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (int f = 0; f < 6; f++) {
        vec2 st;
        cr_expect_eq(env_cube_face(axes[f], st), f);
        cr_expect(fabsf(st[0] - 0.5f) < 1e-6f && fabsf(st[1] - 0.5f) < 1e-6f);
    }
    vec2 st;
    cr_expect(env_cube_face((vec3){1.0f, 0.5f, 0.25f}, st) == 0 && fabsf(st[0] - 0.375f) < 1e-6f &&
                  fabsf(st[1] - 0.25f) < 1e-6f,
              "+X: s = (-rz/|rx| + 1)/2, t = (-ry/|rx| + 1)/2: (%g, %g)", st[0], st[1]);
    cr_expect(env_cube_face((vec3){0.5f, -1.0f, 0.25f}, st) == 3 && fabsf(st[0] - 0.75f) < 1e-6f &&
                  fabsf(st[1] - 0.375f) < 1e-6f,
              "-Y: s = (rx/|ry| + 1)/2, t = (-rz/|ry| + 1)/2: (%g, %g)", st[0], st[1]);
}

Test(env_ref, round_trips) {
    int n = 10000;
    double worst[4] = {0};
    for (int i = 0; i < n; i++) {
        vec3 d, back;
        vec2 uv;
        random_dir(d);
        if (fabsf(d[1]) < 0.999f) {
            env_dir_to_latlong(d, uv);
            env_latlong_to_dir(uv, back);
            worst[0] = fmax(worst[0], angle_between(d, back));
        }
        if (d[2] > -0.9f) {
            env_dir_to_ball(d, uv);
            cr_assert(env_ball_to_dir(uv, back));
            worst[1] = fmax(worst[1], angle_between(d, back));
            env_dir_to_angular(d, uv);
            cr_assert(env_angular_to_dir(uv, back));
            worst[2] = fmax(worst[2], angle_between(d, back));
        }
        vec2 st;
        int face = env_cube_face(d, st);
        cr_assert(face >= 0 && face < 6 && st[0] >= 0 && st[0] <= 1 && st[1] >= 0 && st[1] <= 1);
        env_cube_dir(face, st, back);
        worst[3] = fmax(worst[3], angle_between(d, back));
    }
    static const char *const names[4] = {"lat-long", "mirror ball", "angular", "cube"};
    for (int k = 0; k < 4; k++) cr_expect(worst[k] < 1e-4, "%s round trip: %.2e rad", names[k], worst[k]);
}

/* Sides of the cube that share an edge map to cells joined along it: a
 * point on the edge, seen from either face, is the same point of the
 * cross. Checked for every joined pair of each cross. */
Test(env_ref, crosses_join_the_faces_they_unfold) {
    /* Joined edges: (face a, face b) and a point on their common edge. */
    struct {
        env_layout_t cross;
        int a, b;
        vec3 edge; /* a direction on the edge; |major| equal for both faces */
    } joins[] = {
        {ENV_CROSS_H, 5, 2, {0.3f, 1, -1}},   {ENV_CROSS_H, 5, 3, {-0.4f, -1, -1}}, {ENV_CROSS_H, 5, 0, {1, 0.2f, -1}},
        {ENV_CROSS_H, 5, 1, {-1, -0.6f, -1}}, {ENV_CROSS_H, 0, 4, {1, 0.5f, 1}},    {ENV_CROSS_V, 5, 2, {0.3f, 1, -1}},
        {ENV_CROSS_V, 5, 3, {-0.4f, -1, -1}}, {ENV_CROSS_V, 3, 4, {0.7f, -1, 1}},   {ENV_CROSS_V, 1, 5, {-1, 0.1f, -1}},
    };
    for (size_t i = 0; i < sizeof joins / sizeof joins[0]; i++) {
        vec2 uv[2];
        for (int k = 0; k < 2; k++) {
            int face = k ? joins[i].b : joins[i].a;
            /* (s, t) on that face of the edge point, from the face's own projection. */
            vec3 d;
            glm_vec3_copy(joins[i].edge, d);
            vec2 st;
            float m = face < 2 ? fabsf(d[0]) : face < 4 ? fabsf(d[1]) : fabsf(d[2]);
            /* Nudge the point onto the face so that selection is not a tie. */
            vec3 on;
            glm_vec3_copy(d, on);
            int axis = face / 2;
            on[axis] = (face % 2 ? -1.0f : 1.0f) * m * 1.0001f;
            cr_assert_eq(env_cube_face(on, st), face);
            env_cross_uv(joins[i].cross, face, st, uv[k]);
        }
        float du = fabsf(uv[0][0] - uv[1][0]), dv = fabsf(uv[0][1] - uv[1][1]);
        cr_expect(du < 1e-3f && dv < 1e-3f,
                  "%s: faces %d and %d share the edge through (%g, %g, %g) but it lands at (%g, %g) and (%g, %g)",
                  env_layout_name(joins[i].cross), joins[i].a, joins[i].b, joins[i].edge[0], joins[i].edge[1],
                  joins[i].edge[2], uv[0][0], uv[0][1], uv[1][0], uv[1][1]);
    }
    /* Straight ahead (-z) is the middle of the second cell of the middle row. */
    vec2 uv, st;
    env_cross_uv(ENV_CROSS_H, 5, (vec2){0.5f, 0.5f}, uv);
    cr_expect(fabsf(uv[0] - 0.375f) < 1e-6f && fabsf(uv[1] - 0.5f) < 1e-6f, "(%g, %g)", uv[0], uv[1]);
    /* Seen from inside: +X is the cell right of -Z, a direction a little
     * right of straight ahead lands right of -Z's centre, and +Y's cell
     * grows to the right with +x. */
    env_cross_uv(ENV_CROSS_H, 0, (vec2){0.5f, 0.5f}, uv);
    cr_expect(fabsf(uv[0] - 0.625f) < 1e-6f && fabsf(uv[1] - 0.5f) < 1e-6f, "+X's centre at (%g, %g)", uv[0], uv[1]);
    int f5 = env_cube_face((vec3){0.2f, 0, -1}, st);
    env_cross_uv(ENV_CROSS_H, f5, st, uv);
    cr_expect(f5 == 5 && uv[0] > 0.375f, "a little right of straight ahead: u %g", uv[0]);
    vec2 left, right;
    env_cube_face((vec3){-0.3f, 1, 0}, st);
    env_cross_uv(ENV_CROSS_H, 2, st, left);
    env_cube_face((vec3){0.3f, 1, 0}, st);
    env_cross_uv(ENV_CROSS_H, 2, st, right);
    cr_expect(right[0] > left[0] && left[1] < 1.0f / 3.0f, "+Y: +x to the right (%g, %g)", left[0], right[0]);
    /* Up in the side cells is +y. */
    int face = env_cube_face((vec3){1, 0.5f, 0}, st);
    env_cross_uv(ENV_CROSS_H, face, st, uv);
    cr_expect(uv[1] < 0.5f, "+X: a direction above the horizon is above the cell's middle (v %g)", uv[1]);
}

/* A cross made from a lat-long map and looked up gives the lat-long map's values. */
Test(env_ref, lookup_agrees_across_layouts) {
    char path[512];
    snprintf(path, sizeof path, "%s/assets/env/%s.exr", SHADELAB_ROOT_DIR, env_shipped[0]);
    env_image_t ll;
    log_set_quiet(true);
    cr_assert(env_load(&ll, &(env_desc_t){.path = path}), "%s", log_last_error());
    env_layout_t layouts[] = {ENV_CROSS_H, ENV_CROSS_V, ENV_BALL, ENV_ANGULAR};
    for (size_t k = 0; k < sizeof layouts / sizeof layouts[0]; k++) {
        env_layout_t l = layouts[k];
        int w = l == ENV_CROSS_H ? 1024 : l == ENV_CROSS_V ? 768 : 1024, h = l == ENV_CROSS_H ? 768 : 1024;
        env_image_t other = {.layout = l};
        cr_assert(img_alloc(&other.img, w, h, 3));
        int n = l == ENV_CROSS_V ? w / 3 : w / 4;
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                vec3 d;
                vec2 uv = {((float)x + 0.5f) / (float)w, ((float)y + 0.5f) / (float)h};
                bool inside = true;
                if (l == ENV_BALL)
                    inside = env_ball_to_dir(uv, d);
                else if (l == ENV_ANGULAR)
                    inside = env_angular_to_dir(uv, d);
                else {
                    /* The cell's face and (s, t): find the face whose cell holds the pixel. */
                    inside = false;
                    for (int f = 0; f < 6 && !inside; f++) {
                        vec2 c;
                        env_cross_uv(l, f, (vec2){0.5f, 0.5f}, c);
                        int col = (int)(c[0] * (float)w) / n, row = (int)(c[1] * (float)h) / n;
                        if (x / n != col || y / n != row) continue;
                        /* Invert env_cross_uv on this cell by searching (s, t) at the four corners. */
                        vec2 o, sx, ty;
                        env_cross_uv(l, f, (vec2){0, 0}, o);
                        env_cross_uv(l, f, (vec2){1, 0}, sx);
                        env_cross_uv(l, f, (vec2){0, 1}, ty);
                        float a[2] = {sx[0] - o[0], sx[1] - o[1]}, b[2] = {ty[0] - o[0], ty[1] - o[1]};
                        float px = uv[0] - o[0], py = uv[1] - o[1], det = a[0] * b[1] - a[1] * b[0];
                        vec2 st = {(px * b[1] - py * b[0]) / det, (a[0] * py - a[1] * px) / det};
                        env_cube_dir(f, st, d);
                        inside = true;
                    }
                }
                if (inside) env_lookup(&ll, d, img_px(&other.img, x, y));
            }
        double err = 0, sum = 0;
        int count = 0;
        for (int i = 0; i < 2000; i++) {
            vec3 d, a, b;
            random_dir(d);
            if ((l == ENV_BALL || l == ENV_ANGULAR) && d[2] < -0.7f) continue;
            env_lookup(&ll, d, a);
            env_lookup(&other, d, b);
            for (int c = 0; c < 3; c++) err += fabs(a[c] - b[c]), sum += fabs(a[c]);
            count++;
        }
        cr_expect(err / sum < 0.05, "%s made from the lat-long map and looked up differs by %.1f%% (%d directions)",
                  env_layout_name(l), 100 * err / sum, count);
        env_free(&other);
    }
    env_free(&ll);
}

/* ---- on a GL context ---------------------------------------------------------------- */

static ctx_t *ctx;
static void gl_setup(void) {
    log_set_quiet(true);
    ctx = ctx_create(&(ctx_desc_t){.backend = CTX_HEADLESS, .width = 64, .height = 64});
    cr_assert(ctx, "%s", log_last_error());
    tmpdir_create("envref");
}
static void gl_teardown(void) {
    ctx_destroy(ctx);
    tmpdir_remove();
}
TestSuite(env_ref_gl, .init = gl_setup, .fini = gl_teardown);

static const char *const shader_dirs[SHD_MAX_DIRS] = {SHADELAB_ROOT_DIR "/common/shaders"};

/* Draws `frag` (a fragment shader in the temp dir, which reads u_in's
 * texel at its x) over n inputs; returns the outputs. */
static void run_probe(const char *frag, const float (*in)[4], int n, float (*out)[4], void (*uniforms)(shd_t *)) {
    FILE *f = fopen(tmp_path("probe.frag"), "w");
    cr_assert(f);
    fputs(frag, f);
    fclose(f);
    char dir[256];
    snprintf(dir, sizeof dir, "%s", tmpdir);
    shd_t prog;
    cr_assert(shd_create(&prog, &(shd_desc_t){.vs = "fullscreen.vert",
                                              .fs = "probe.frag",
                                              .dirs = {dir, SHADELAB_ROOT_DIR "/common/shaders"}}),
              "%s", prog.error);
    img_t img = {0};
    cr_assert(img_alloc(&img, n, 1, 4));
    memcpy(img.data, in, sizeof(float) * 4 * (size_t)n);
    tex_t src, dst;
    cr_assert(
        tex_create(&src, &(tex_desc_t){.width = n, .height = 1, .format = GL_RGBA32F, .nearest = true, .image = &img}));
    cr_assert(tex_create(&dst, &(tex_desc_t){.width = n, .height = 1, .format = GL_RGBA32F, .nearest = true}));
    fbo_t fbo;
    cr_assert(fbo_create(&fbo, &(fbo_desc_t){.color = &dst}));
    fbo_bind(&fbo);
    shd_use(&prog);
    tex_bind(&src, 0);
    shd_set_int(&prog, "u_in", 0);
    if (uniforms) uniforms(&prog);
    mesh_draw_fullscreen();
    img_t res = {0};
    cr_assert(tex_read(&dst, 0, &res));
    memcpy(out, res.data, sizeof(float) * 4 * (size_t)n);
    img_free(&res), img_free(&img);
    fbo_destroy(&fbo);
    tex_destroy(&src), tex_destroy(&dst);
    shd_destroy(&prog);
}

static int probe_mode;
static void set_mode(shd_t *p) { shd_set_int(p, "u_mode", probe_mode); }
static void set_cube(shd_t *p) { shd_set_int(p, "u_cube", 1); }

/* env_map.glsl's functions against env_reference.c's, mode by mode. */
Test(env_ref_gl, glsl_matches_c) {
    static const char frag[] =
        "#version 330 core\n#include \"env_map.glsl\"\nuniform sampler2D u_in;\nuniform int u_mode;\nout vec4 o;\n"
        "void main() {\n  vec4 a = texelFetch(u_in, ivec2(gl_FragCoord.x, 0), 0);\n"
        "  if (u_mode == 0) o = vec4(env_dir_to_latlong(a.xyz), 0, 0);\n"
        "  else if (u_mode == 1) o = vec4(env_latlong_to_dir(a.xy), 0);\n"
        "  else if (u_mode == 2) o = vec4(env_dir_to_ball(a.xyz), 0, 0);\n"
        "  else if (u_mode == 3) o = vec4(env_ball_to_dir(a.xy), 0);\n"
        "  else if (u_mode == 4) o = vec4(env_dir_to_angular(a.xyz), 0, 0);\n"
        "  else if (u_mode == 5) o = vec4(env_angular_to_dir(a.xy), 0);\n"
        "  else if (u_mode == 6) { vec2 st; int f = env_cube_face(a.xyz, st); o = vec4(st, float(f), 0); }\n"
        "  else o = vec4(env_cube_dir(int(a.z), a.xy), 0);\n}\n";
    enum { N = 256 };
    static float in[N][4], out[N][4];
    for (int mode = 0; mode < 8; mode++) {
        for (int i = 0; i < N; i++) {
            vec3 d;
            random_dir(d);
            if (mode == 2 || mode == 4) d[2] = fmaxf(d[2], -0.8f), glm_vec3_normalize(d);
            if (mode % 2 == 0)
                glm_vec3_copy(d, in[i]);
            else if (mode == 7)
                in[i][0] = rnd(), in[i][1] = rnd(), in[i][2] = (float)(i % 6);
            else
                in[i][0] = 0.1f + 0.8f * rnd(), in[i][1] = 0.1f + 0.8f * rnd(), in[i][2] = 0;
            if (mode == 3 || mode == 5) /* inside the disc */
                in[i][0] = 0.5f + 0.35f * (in[i][0] - 0.5f), in[i][1] = 0.5f + 0.35f * (in[i][1] - 0.5f);
            if (mode == 1) in[i][1] = 0.05f + 0.9f * in[i][1];
        }
        /* The special cases of each function: straight on, the rim, outside the disc. */
        static const float fixed_dirs[3][4] = {{0, 0, 1, 0}, {0.0f, 0.0f, -1.0f, 0}, {1, 0, 0, 0}};
        static const float fixed_uv[4][4] = {
            {0.5f, 0.5f, 0, 0}, {0.995f, 0.5f, 0, 0}, {0.02f, 0.02f, 0, 0}, {0.5f, 0.01f, 0, 0}};
        if (mode == 4 || mode == 6)
            for (int k = 0; k < 3; k++) memcpy(in[k], fixed_dirs[k], sizeof in[k]);
        if (mode == 3 || mode == 5)
            for (int k = 0; k < 4; k++) memcpy(in[k], fixed_uv[k], sizeof in[k]);
        probe_mode = mode;
        run_probe(frag, (const float(*)[4])in, N, out, set_mode);
        for (int i = 0; i < N; i++) {
            float want[4] = {0};
            vec2 st;
            switch (mode) {
            case 0: env_dir_to_latlong(in[i], want); break;
            case 1: env_latlong_to_dir(in[i], want); break;
            case 2: env_dir_to_ball(in[i], want); break;
            case 3: env_ball_to_dir(in[i], want); break; /* outside: GLSL gives 0, C false and leaves 0 */
            case 4: env_dir_to_angular(in[i], want); break;
            case 5: env_angular_to_dir(in[i], want); break;
            case 6: want[2] = (float)env_cube_face(in[i], st), want[0] = st[0], want[1] = st[1]; break;
            default: env_cube_dir((int)in[i][2], in[i], want); break;
            }
            for (int c = 0; c < 3; c++)
                cr_assert(fabsf(out[i][c] - want[c]) < 2e-4f,
                          "mode %d, input (%g, %g, %g): GLSL %g, C %g (component %d)", mode, in[i][0], in[i][1],
                          in[i][2], out[i][c], want[c], c);
        }
    }
}

/* GL's own cube-map selection: a nearest-filtered cube whose texels encode
 * (face, x, y) is looked up at random directions; away from the texels'
 * borders and the faces' edges GL and env_cube_face agree on the texel. */
Test(env_ref_gl, face_selection_agrees_with_gl) {
    enum { N = 512, FACE = 16 };
    static const char frag[] =
        "#version 330 core\nuniform sampler2D u_in;\nuniform samplerCube u_cube;\nout vec4 o;\n"
        "void main() { o = textureLod(u_cube, texelFetch(u_in, ivec2(gl_FragCoord.x, 0), 0).xyz, 0.0); }\n";
    img_t faces[6];
    for (int f = 0; f < 6; f++) {
        cr_assert(img_alloc(&faces[f], FACE, FACE, 3));
        for (int y = 0; y < FACE; y++)
            for (int x = 0; x < FACE; x++) {
                float *p = img_px(&faces[f], x, y);
                p[0] = (float)f, p[1] = (float)x, p[2] = (float)y;
            }
    }
    tex_t cube;
    cr_assert(env_cube_upload(&cube, faces));
    glBindTexture(GL_TEXTURE_CUBE_MAP, cube.id);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    tex_bind(&cube, 1);
    static float in[N][4], out[N][4];
    int checked = 0;
    for (int i = 0; i < N; i++) random_dir(in[i]);
    run_probe(frag, (const float(*)[4])in, N, out, set_cube);
    for (int i = 0; i < N; i++) {
        vec2 st;
        int face = env_cube_face(in[i], st);
        float fx = st[0] * FACE, fy = (1.0f - st[1]) * FACE;                            /* img_t rows: row 0 at t = 1 */
        if (fabsf(fx - roundf(fx)) < 0.02f || fabsf(fy - roundf(fy)) < 0.02f) continue; /* on a texel border */
        int x = (int)fx, y = (int)fy;
        cr_expect(out[i][0] == (float)face && out[i][1] == (float)x && out[i][2] == (float)y,
                  "direction (%g, %g, %g): GL samples face %g texel (%g, %g), env_cube_face gives face %d texel (%d, "
                  "%d)",
                  in[i][0], in[i][1], in[i][2], out[i][0], out[i][1], out[i][2], face, x, y);
        checked++;
    }
    cr_expect(checked > N * 3 / 4, "only %d directions checked", checked);
    tex_destroy(&cube);
    for (int f = 0; f < 6; f++) img_free(&faces[f]);
}

/* The direction cube holds d * 0.5 + 0.5, and env_faces_lookup() reads it
 * back in any direction from its faces. */
Test(env_ref_gl, direction_cube_and_face_lookup) {
    tex_t cube;
    cr_assert(env_direction_cube(32, &cube), "%s", log_last_error());
    img_t faces[6] = {{0}};
    for (int f = 0; f < 6; f++) cr_assert(tex_read(&cube, f, &faces[f]));
    double worst = 0;
    for (int k = 0; k < 2000; k++) {
        vec3 d, got;
        random_dir(d);
        env_faces_lookup(faces, d, got);
        for (int c = 0; c < 3; c++) worst = fmax(worst, fabs(got[c] - (0.5 * d[c] + 0.5)));
    }
    /* Bilinear within a face: exact at texel centres, off by the field's curvature between them. */
    cr_expect(worst < 0.02, "the looked-up colour is %.4f off d * 0.5 + 0.5", worst);
    for (int f = 0; f < 6; f++) img_free(&faces[f]);
    tex_destroy(&cube);
}

/* The GPU conversion (env_convert.frag) against the CPU's (env_to_cube). */
Test(env_ref_gl, gpu_conversion_matches_the_cpu) {
    char path[512];
    snprintf(path, sizeof path, "%s/assets/env/%s.exr", SHADELAB_ROOT_DIR, env_shipped[1]);
    env_image_t ll;
    cr_assert(env_load(&ll, &(env_desc_t){.path = path}), "%s", log_last_error());
    /* The same map as a mirror ball, made on the CPU, converts alike too. */
    env_image_t ball = {.layout = ENV_BALL};
    cr_assert(img_alloc(&ball.img, 512, 512, 3));
    for (int y = 0; y < 512; y++)
        for (int x = 0; x < 512; x++) {
            vec3 d;
            if (env_ball_to_dir((vec2){((float)x + 0.5f) / 512.0f, ((float)y + 0.5f) / 512.0f}, d))
                env_lookup(&ll, d, img_px(&ball.img, x, y));
        }
    env_image_t angular = {.layout = ENV_ANGULAR};
    cr_assert(img_alloc(&angular.img, 512, 512, 3));
    for (int y = 0; y < 512; y++)
        for (int x = 0; x < 512; x++) {
            vec3 d;
            if (env_angular_to_dir((vec2){((float)x + 0.5f) / 512.0f, ((float)y + 0.5f) / 512.0f}, d))
                env_lookup(&ll, d, img_px(&angular.img, x, y));
        }
    const env_image_t *maps[3] = {&ll, &ball, &angular};
    for (int m = 0; m < 3; m++) {
        tex_t cube;
        cr_assert(env_make_cube(maps[m], 64, shader_dirs, &cube), "%s", log_last_error());
        img_t cpu[6];
        cr_assert(env_to_cube(maps[m], 64, cpu));
        double err = 0, sum = 0;
        for (int f = 0; f < 6; f++) {
            img_t gpu = {0};
            cr_assert(tex_read(&cube, f, &gpu));
            for (int y = 0; y < 64; y++)
                for (int x = 0; x < 64; x++)
                    for (int c = 0; c < 3; c++) {
                        float g = img_px(&gpu, x, y)[c], w = img_px(&cpu[f], x, y)[c];
                        if (m > 0 && f == 5) continue; /* -z: the disc's rim, where both are a guess */
                        err += fabs(g - w), sum += fabs(w);
                    }
            img_free(&gpu);
            img_free(&cpu[f]);
        }
        cr_expect(err / sum < 0.01, "%s: GPU and CPU cubes differ by %.2f%% on average",
                  env_layout_name(maps[m]->layout), 100 * err / sum);
        tex_destroy(&cube);
    }
    env_free(&ball);
    env_free(&angular);
    env_free(&ll);
}

/* A smooth lat-long map (radiance = the direction + 1): the GPU and CPU
 * conversions agree texel by texel, closely enough that half a texel's
 * shift of either (about 0.01 here) would show. */
Test(env_ref_gl, gpu_conversion_is_texel_exact_on_a_smooth_map) {
    env_image_t ll = {.layout = ENV_LATLONG};
    cr_assert(img_alloc(&ll.img, 256, 128, 3));
    for (int y = 0; y < 128; y++)
        for (int x = 0; x < 256; x++) {
            vec3 d;
            env_latlong_to_dir((vec2){((float)x + 0.5f) / 256.0f, ((float)y + 0.5f) / 128.0f}, d);
            for (int c = 0; c < 3; c++) img_px(&ll.img, x, y)[c] = d[c] + 1.0f;
        }
    tex_t cube;
    cr_assert(env_make_cube(&ll, 32, shader_dirs, &cube), "%s", log_last_error());
    img_t cpu[6];
    cr_assert(env_to_cube(&ll, 32, cpu));
    float worst = 0;
    int wf = -1, wx = -1, wy = -1;
    for (int f = 0; f < 6; f++) {
        img_t gpu = {0};
        cr_assert(tex_read(&cube, f, &gpu));
        for (int y = 0; y < 32; y++)
            for (int x = 0; x < 32; x++)
                for (int c = 0; c < 3; c++) {
                    float e = fabsf(img_px(&gpu, x, y)[c] - img_px(&cpu[f], x, y)[c]);
                    if (e > worst) worst = e, wf = f, wx = x, wy = y;
                }
        img_free(&gpu);
        img_free(&cpu[f]);
    }
    cr_expect(worst < 2e-3f, "GPU and CPU differ by up to %g (face %d, texel %d, %d)", worst, wf, wx, wy);
    tex_destroy(&cube);
    env_free(&ll);
}
