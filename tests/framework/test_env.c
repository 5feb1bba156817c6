/* env (framework half): layouts from shapes, loading and its refusals,
 * the shipped maps, the display transform on the CPU against the shader's,
 * the cube upload's face order and rows, and the sky box. */
#define _XOPEN_SOURCE 700 /* mkdtemp, nftw */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <criterion/criterion.h>

#include "shadelab/ctx.h"
#include "shadelab/env.h"
#include "shadelab/gl.h"
#include "shadelab/log.h"
#include "shadelab/mesh.h"
#include "tmpdir.h"

static void setup(void) {
    log_set_quiet(true);
    tmpdir_create("env");
}
static void teardown(void) { tmpdir_remove(); }
TestSuite(env, .init = setup, .fini = teardown);

Test(env, layout_names_parse_back) {
    for (int i = 0; i < ENV_LAYOUT_COUNT; i++) {
        env_layout_t l;
        cr_assert(env_layout_parse(env_layout_name((env_layout_t)i), &l));
        cr_expect_eq(l, i);
    }
    env_layout_t l = ENV_LATLONG;
    cr_expect(!env_layout_parse("cubemap", &l) && l == ENV_LATLONG);
    cr_expect(!env_layout_parse(NULL, &l));
}

Test(env, layout_from_shape) {
    struct {
        int w, h;
        env_layout_t requested, want;
    } ok[] = {
        {1024, 512, ENV_AUTO, ENV_LATLONG}, {256, 256, ENV_AUTO, ENV_BALL},       {256, 256, ENV_ANGULAR, ENV_ANGULAR},
        {256, 256, ENV_BALL, ENV_BALL},     {512, 384, ENV_AUTO, ENV_CROSS_H},    {384, 512, ENV_AUTO, ENV_CROSS_V},
        {2, 1, ENV_LATLONG, ENV_LATLONG},   {512, 384, ENV_CROSS_H, ENV_CROSS_H},
    };
    char why[256];
    for (size_t i = 0; i < sizeof ok / sizeof ok[0]; i++) {
        env_layout_t got = ENV_AUTO;
        cr_expect(env_layout_infer(ok[i].w, ok[i].h, ok[i].requested, &got, why, sizeof why), "%dx%d as %s: %s",
                  ok[i].w, ok[i].h, env_layout_name(ok[i].requested), why);
        cr_expect_eq(got, ok[i].want, "%dx%d as %s gave %s", ok[i].w, ok[i].h, env_layout_name(ok[i].requested),
                     env_layout_name(got));
    }
    struct {
        int w, h;
        env_layout_t requested;
    } bad[] = {{1000, 600, ENV_AUTO},
               {1024, 512, ENV_BALL},
               {256, 256, ENV_LATLONG},
               {510, 384, ENV_CROSS_H},
               {0, 0, ENV_AUTO}};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        env_layout_t got = ENV_AUTO;
        cr_expect(!env_layout_infer(bad[i].w, bad[i].h, bad[i].requested, &got, why, sizeof why), "%dx%d as %s",
                  bad[i].w, bad[i].h, env_layout_name(bad[i].requested));
        if (bad[i].w > 0)
            cr_expect(strstr(why, "2:1") && strstr(why, "4:3"), "the message names the accepted shapes: %s", why);
    }
}

static void write_image(const char *name, int w, int h, int channels, float value) {
    img_t img = {0};
    cr_assert(img_alloc(&img, w, h, channels));
    for (int i = 0; i < w * h * channels; i++) img.data[i] = value;
    cr_assert(img_write(&img, tmp_path(name)), "%s", log_last_error());
    img_free(&img);
}

Test(env, shipped_maps_load_as_latlong) {
    for (int i = 0; i < ENV_SHIPPED_COUNT; i++) {
        char path[512];
        snprintf(path, sizeof path, "%s/assets/env/%s.exr", SHADELAB_ROOT_DIR, env_shipped[i]);
        env_image_t e;
        cr_assert(env_load(&e, &(env_desc_t){.path = path}), "%s: %s", path, log_last_error());
        cr_expect_eq(e.layout, ENV_LATLONG, "%s", path);
        cr_expect(e.img.width == 2 * e.img.height && e.img.channels == 3);
        double sum = 0;
        for (int k = 0; k < e.img.width * e.img.height * 3; k++) {
            cr_assert(isfinite(e.img.data[k]) && e.img.data[k] >= 0, "%s: texel value %g", path, e.img.data[k]);
            sum += e.img.data[k];
        }
        cr_expect(sum > 0, "%s is black", path);
        env_free(&e);
    }
}

Test(env, bad_files_are_refused_with_a_message) {
    const char *files[] = {SHADELAB_TEST_DATA_DIR "/truncated.exr", SHADELAB_TEST_DATA_DIR "/garbage.hdr",
                           SHADELAB_TEST_DATA_DIR "/does_not_exist.exr", SHADELAB_TEST_DATA_DIR "/cube.gltf"};
    for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
        env_image_t e;
        cr_expect(!env_load(&e, &(env_desc_t){.path = files[i]}), "%s was accepted", files[i]);
        cr_expect(strstr(log_last_error(), files[i]) && strstr(log_last_error(), "check the path"),
                  "the message names the file and the fix: %s", log_last_error());
        cr_expect(e.img.data == NULL);
    }
    write_image("wide.exr", 30, 7, 3, 1.0f);
    env_image_t e;
    cr_expect(!env_load(&e, &(env_desc_t){.path = tmp_path("wide.exr")}));
    cr_expect(strstr(log_last_error(), "30x7") && strstr(log_last_error(), "2:1"),
              "the message says the shape and the accepted ones: %s", log_last_error());
    write_image("square.exr", 8, 8, 3, 1.0f);
    cr_expect(!env_load(&e, &(env_desc_t){.path = tmp_path("square.exr"), .layout = ENV_LATLONG}));
    cr_expect(strstr(log_last_error(), "latlong"), "%s", log_last_error());
}

Test(env, nonfinite_texels_are_refused_and_counted) {
    img_t img = {0};
    cr_assert(img_alloc(&img, 16, 8, 3));
    img.data[5] = NAN;
    img.data[40] = INFINITY;
    img.data[41] = -INFINITY;
    env_image_t e;
    cr_expect(!env_from_image(&e, &img, ENV_AUTO, "test map", 0));
    cr_expect(strstr(log_last_error(), "test map") && strstr(log_last_error(), "3 texel channels"), "%s",
              log_last_error());
    cr_expect(e.img.data == NULL);
    img_free(&img);
}

Test(env, negative_texels_are_clamped_and_counted) {
    img_t img = {0};
    cr_assert(img_alloc(&img, 16, 8, 3));
    for (int i = 0; i < 16 * 8 * 3; i++) img.data[i] = 0.5f;
    img.data[3 * 7 + 1] = -0.25f;
    img.data[3 * 9] = -1e-6f, img.data[3 * 9 + 2] = -2.0f; /* one texel, two channels */
    env_image_t e;
    cr_assert(env_from_image(&e, &img, ENV_AUTO, "test map", 0), "%s", log_last_error());
    cr_expect_eq(e.negatives, 2);
    cr_expect(img_px(&e.img, 7, 0)[1] == 0 && img_px(&e.img, 9, 0)[0] == 0 && img_px(&e.img, 9, 0)[2] == 0);
    cr_expect(img_px(&e.img, 9, 0)[1] == 0.5f, "the texel's other channel is kept");
    env_free(&e);
    img_free(&img);
}

Test(env, grey_nonfinite_texels_are_counted_once) {
    img_t img = {0};
    cr_assert(img_alloc(&img, 8, 4, 1));
    img.data[3] = NAN;
    env_image_t e;
    cr_expect(!env_from_image(&e, &img, ENV_AUTO, "grey map", 0));
    cr_expect(strstr(log_last_error(), "1 texel channel is"), "%s", log_last_error());
    img_free(&img);
}

Test(env, maps_that_cannot_be_halved_are_refused) {
    img_t img = {0};
    cr_assert(img_alloc(&img, 10 * 4, 10 * 3, 3)); /* a cross of 10-texel faces: halved once, 5 (odd) */
    env_image_t e;
    cr_expect(!env_from_image(&e, &img, ENV_AUTO, "small cross", 16));
    cr_expect(strstr(log_last_error(), "small cross") && strstr(log_last_error(), "odd"), "%s", log_last_error());
    cr_assert(env_from_image(&e, &img, ENV_AUTO, "small cross", 20), "%s", log_last_error());
    cr_expect(e.img.width == 20 && e.img.height == 15 && e.halvings == 1 && e.layout == ENV_CROSS_H);
    env_free(&e);
    img_free(&img);
}

Test(env, grey_becomes_rgb_and_large_maps_are_halved) {
    img_t img = {0};
    cr_assert(img_alloc(&img, 64, 32, 1));
    for (int y = 0; y < 32; y++)
        for (int x = 0; x < 64; x++) img_px(&img, x, y)[0] = (float)(x % 2); /* stripes that average to 0.5 */
    env_image_t e;
    cr_assert(env_from_image(&e, &img, ENV_AUTO, "grey", 16), "%s", log_last_error());
    cr_expect(e.img.width == 16 && e.img.height == 8 && e.img.channels == 3 && e.halvings == 2, "%dx%dx%d, %d halvings",
              e.img.width, e.img.height, e.img.channels, e.halvings);
    for (int i = 0; i < 16 * 8 * 3; i++) cr_assert_float_eq(e.img.data[i], 0.5f, 1e-6f);
    cr_expect_eq(e.layout, ENV_LATLONG, "the layout is inferred before halving");
    env_free(&e);
    img_free(&img);
}

/* ---- on a GL context ---------------------------------------------------------------- */

static ctx_t *ctx;
static void gl_setup(void) {
    log_set_quiet(true);
    ctx = ctx_create(&(ctx_desc_t){.backend = CTX_HEADLESS, .width = 64, .height = 64});
    cr_assert(ctx, "%s", log_last_error());
}
static void gl_teardown(void) { ctx_destroy(ctx); }
TestSuite(env_gl, .init = gl_setup, .fini = gl_teardown);

static const char *const shader_dirs[SHD_MAX_DIRS] = {SHADELAB_ROOT_DIR "/common/shaders"};

/* Six faces, each texel encoding (face, x, y) of the img_t. */
static void coded_faces(int n, img_t faces[6]) {
    for (int f = 0; f < 6; f++) {
        cr_assert(img_alloc(&faces[f], n, n, 3));
        for (int y = 0; y < n; y++)
            for (int x = 0; x < n; x++) {
                float *p = img_px(&faces[f], x, y);
                p[0] = (float)f, p[1] = (float)x, p[2] = (float)y;
            }
    }
}

Test(env_gl, cube_upload_keeps_faces_and_rows) {
    img_t faces[6];
    coded_faces(8, faces);
    tex_t cube;
    cr_assert(env_cube_upload(&cube, faces), "%s", log_last_error());
    for (int f = 0; f < 6; f++) {
        img_t back = {0};
        cr_assert(tex_read(&cube, f, &back));
        for (int y = 0; y < 8; y++)
            for (int x = 0; x < 8; x++) {
                const float *p = img_px(&back, x, y);
                cr_assert(p[0] == f && p[1] == x && p[2] == y, "face %d texel (%d, %d) reads back as (%g, %g, %g)", f,
                          x, y, p[0], p[1], p[2]);
            }
        img_free(&back);
        img_free(&faces[f]);
    }
    /* Row 0 of a face image is at t = 1: GL's first row (t = 0) is its last. */
    GLint levels = 0;
    glBindTexture(GL_TEXTURE_CUBE_MAP, cube.id);
    glGetTexParameteriv(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, &levels);
    cr_expect_eq(levels, GL_LINEAR_MIPMAP_LINEAR, "the cube map is mip-mapped");
    float first[8 * 8 * 3];
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glGetTexImage(GL_TEXTURE_CUBE_MAP_POSITIVE_X + 2, 0, GL_RGB, GL_FLOAT, first);
    cr_expect(first[0] == 2 && first[1] == 0 && first[2] == 7, "GL's first texel of +Y is (%g, %g, %g)", first[0],
              first[1], first[2]);
    tex_destroy(&cube);
    img_t uneven[6];
    coded_faces(4, uneven);
    img_free(&uneven[3]);
    cr_assert(img_alloc(&uneven[3], 4, 3, 3));
    cr_expect(!env_cube_upload(&cube, uneven) && strstr(log_last_error(), "face 3"), "%s", log_last_error());
    for (int f = 0; f < 6; f++) img_free(&uneven[f]);
    /* Given levels: each level as uploaded, and the chain ends at the last. */
    img_t levels3[3][6];
    for (int k = 0; k < 3; k++) {
        coded_faces(8 >> k, levels3[k]);
        for (int f = 0; f < 6; f++)
            for (int i = 0; i < levels3[k][f].width * levels3[k][f].height * 3; i++) levels3[k][f].data[i] += 100 * k;
    }
    cr_assert(env_cube_upload_levels(&cube, (const img_t(*)[6])levels3, 3), "%s", log_last_error());
    glBindTexture(GL_TEXTURE_CUBE_MAP, cube.id);
    GLint max_level = -1;
    glGetTexParameteriv(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAX_LEVEL, &max_level);
    cr_expect_eq(max_level, 2, "the chain ends at the last level given");
    float level2[2 * 2 * 3];
    glGetTexImage(GL_TEXTURE_CUBE_MAP_POSITIVE_X + 4, 2, GL_RGB, GL_FLOAT, level2);
    cr_expect(level2[0] == 204 && level2[1] == 200 && level2[2] == 201, "level 2 of +Z starts (%g, %g, %g)", level2[0],
              level2[1], level2[2]);
    tex_destroy(&cube);
    img_free(&levels3[1][2]);
    cr_assert(img_alloc(&levels3[1][2], 3, 3, 3));
    cr_expect(!env_cube_upload_levels(&cube, (const img_t(*)[6])levels3, 3) && strstr(log_last_error(), "level 1"),
              "a level of the wrong size is refused: %s", log_last_error());
    for (int k = 0; k < 3; k++)
        for (int f = 0; f < 6; f++) img_free(&levels3[k][f]);
}

/* The shader's display transform on a row of radiance values against env_display(). */
Test(env_gl, display_shader_matches_the_cpu) {
    static const char frag[] =
        "#version 330 core\n#include \"env_display.glsl\"\nuniform sampler2D u_in;\n"
        "out vec4 o;\nvoid main() { o = vec4(env_display(texelFetch(u_in, ivec2(gl_FragCoord.xy), "
        "0).rgb), 1.0); }\n";
    FILE *f = fopen(tmp_path("probe.frag"), "w");
    cr_assert(f);
    fputs(frag, f);
    fclose(f);
    shd_t prog;
    char dir[256];
    snprintf(dir, sizeof dir, "%s", tmpdir);
    cr_assert(shd_create(&prog, &(shd_desc_t){.vs = "fullscreen.vert",
                                              .fs = "probe.frag",
                                              .dirs = {dir, SHADELAB_ROOT_DIR "/common/shaders"}}),
              "%s", prog.error);
    img_t in = {0};
    cr_assert(img_alloc(&in, 32, 1, 3));
    for (int i = 0; i < 32 * 3; i++) in.data[i] = 0.02f * powf(1.35f, (float)(i % 32)) * (1.0f + 0.1f * (float)(i % 3));
    tex_t src, dst;
    cr_assert(
        tex_create(&src, &(tex_desc_t){.width = 32, .height = 1, .format = GL_RGB32F, .nearest = true, .image = &in}));
    cr_assert(tex_create(&dst, &(tex_desc_t){.width = 32, .height = 1, .format = GL_RGBA32F, .nearest = true}));
    fbo_t fbo;
    cr_assert(fbo_create(&fbo, &(fbo_desc_t){.color = &dst}));
    for (int t = 0; t < ENV_TONEMAP_COUNT; t++) {
        float exposure = -1.5f + 1.25f * (float)t;
        fbo_bind(&fbo);
        shd_use(&prog);
        tex_bind(&src, 0);
        shd_set_int(&prog, "u_in", 0);
        env_display_uniforms(&prog, exposure, (env_tonemap_t)t);
        mesh_draw_fullscreen();
        img_t out = {0};
        cr_assert(tex_read(&dst, 0, &out));
        for (int x = 0; x < 32; x++) {
            vec3 want;
            env_display(img_px(&in, x, 0), exposure, (env_tonemap_t)t, want);
            for (int c = 0; c < 3; c++)
                cr_expect_float_eq(img_px(&out, x, 0)[c], want[c], 2e-4f,
                                   "tone map %d, exposure %g, radiance %g: "
                                   "the shader gives %g, env_display %g",
                                   t, exposure, img_px(&in, x, 0)[c], img_px(&out, x, 0)[c], want[c]);
        }
        img_free(&out);
    }
    /* The tone maps differ where they should: clamp clips, the others do not. */
    vec3 bright = {4.0f, 4.0f, 4.0f}, a, b, c;
    env_display(bright, 0.0f, ENV_TONEMAP_CLAMP, a);
    env_display(bright, 0.0f, ENV_TONEMAP_REINHARD, b);
    env_display(bright, 0.0f, ENV_TONEMAP_FILMIC, c);
    cr_expect(a[0] == 1.0f && b[0] < 0.95f && c[0] > b[0] && c[0] <= 1.0f, "clamp %g, Reinhard %g, filmic %g", a[0],
              b[0], c[0]);
    fbo_destroy(&fbo);
    tex_destroy(&src), tex_destroy(&dst);
    shd_destroy(&prog);
    img_free(&in);
}

/* The sky box shows, at each pixel, the face its view direction falls on,
 * and stays behind what was drawn before. */
Test(env_gl, sky_box_looks_up_the_view_direction) {
    img_t faces[6];
    for (int f = 0; f < 6; f++) {
        cr_assert(img_alloc(&faces[f], 4, 4, 3));
        for (int i = 0; i < 16; i++) faces[f].data[3 * i] = 0.1f * (float)(f + 1);
    }
    tex_t cube;
    cr_assert(env_cube_upload(&cube, faces));
    env_sky_t sky;
    cr_assert(env_sky_create(&sky, shader_dirs), "%s", log_last_error());
    tex_t colour, depth;
    cr_assert(tex_create(&colour, &(tex_desc_t){.width = 64, .height = 64, .format = GL_RGBA32F}));
    cr_assert(tex_create(&depth, &(tex_desc_t){.kind = TEX_DEPTH, .width = 64, .height = 64}));
    fbo_t fbo;
    cr_assert(fbo_create(&fbo, &(fbo_desc_t){.color = &colour, .depth = &depth}));
    fbo_bind(&fbo);
    glClearColor(0, 0, 0, 0);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    /* Something drawn first in the top-right quarter, at depth 0.5. */
    glEnable(GL_SCISSOR_TEST);
    glScissor(32, 32, 32, 32);
    glClearDepth(0.5);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    /* Looking along -z, 90 degrees: the centre is on -Z (face 5). */
    mat4 view, proj, vp, inv;
    glm_lookat((vec3){0, 0, 0}, (vec3){0, 0, -1}, (vec3){0, 1, 0}, view);
    glm_perspective(glm_rad(90.0f), 1.0f, 0.1f, 10.0f, proj);
    glm_mat4_mul(proj, view, vp);
    glm_mat4_inv(vp, inv);
    glDepthFunc(GL_GREATER);
    glActiveTexture(GL_TEXTURE3);
    env_sky_draw(&sky, &(env_sky_draw_t){.cube = &cube, .inv_view_proj = (const float *)inv, .unit = 2});
    GLint func = 0, active = 0;
    glGetIntegerv(GL_DEPTH_FUNC, &func);
    glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
    cr_expect(func == GL_GREATER && active == GL_TEXTURE3 && !glIsEnabled(GL_TEXTURE_CUBE_MAP_SEAMLESS),
              "the sky restores the depth function (0x%x), the active unit (0x%x) and seamless filtering", func,
              active);
    glDepthFunc(GL_LESS);
    img_t out = {0};
    cr_assert(tex_read(&colour, 0, &out));
    float centre = img_px(&out, 20, 44)[0], want = powf(0.6f, 1.0f / 2.2f);
    cr_expect_float_eq(centre, want, 1e-3f, "straight ahead the sky shows -Z's %g, got %g", want, centre);
    cr_expect(img_px(&out, 48, 16)[0] == 0.0f, "the sky covers what was drawn before it (%g)", img_px(&out, 48, 16)[0]);
    img_free(&out);
    /* Looking up: +Y (face 2). */
    glm_lookat((vec3){0, 0, 0}, (vec3){0, 1, 0}, (vec3){0, 0, -1}, view);
    glm_mat4_mul(proj, view, vp);
    glm_mat4_inv(vp, inv);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    env_sky_draw(&sky, &(env_sky_draw_t){.cube = &cube, .inv_view_proj = (const float *)inv, .exposure = 1.0f});
    cr_assert(tex_read(&colour, 0, &out));
    want = powf(0.3f * 2.0f, 1.0f / 2.2f);
    cr_expect_float_eq(img_px(&out, 32, 32)[0], want, 1e-3f, "looking up at exposure 1 the sky shows %g, got %g", want,
                       img_px(&out, 32, 32)[0]);
    img_free(&out);
    fbo_destroy(&fbo);
    tex_destroy(&colour), tex_destroy(&depth), tex_destroy(&cube);
    env_sky_destroy(&sky);
    for (int f = 0; f < 6; f++) img_free(&faces[f]);
}
