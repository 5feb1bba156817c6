/* The runner: command-line parsing, bad input refused with a message before
 * anything opens, contexts and their checks, shaders built and reloaded,
 * and headless rendering of a tiny lab. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <criterion/criterion.h>

#include "shadelab/app.h"
#include "shadelab/gl.h"
#include "shadelab/log.h"
#include "shadelab/mesh.h"

#define TESTLAB SHADELAB_TEST_DATA_DIR "/testlab"

/* ---- a tiny lab ---------------------------------------------------------- */

static const par_def_t params[] = {
    {"red", PAR_FLOAT, .def = 1.0f, .min = 0.0f, .max = 1.0f, .help = "red channel"},
    {"broken", PAR_BOOL, .def = 0, .help = "load a shader that does not compile"},
};
static const dbg_view_def_t views[] = {{"flat", "a flat colour"}, {"blue", "blue"}};
static const cam_preset_t presets[] = {{"front", "", {0, 0, 0}, 0, 0, 5}, {"side", "", {0, 0, 0}, 90, 0, 5}};
static shd_t prog;

static bool init(app_t *app) {
    return app_shader(app, &prog, "fullscreen.vert", par_b(app_params(app), "broken") ? "broken.frag" : "color.frag",
                      NULL);
}
static void frame(app_t *app) {
    shd_use(&prog);
    if (app_baseline_begin(app)) { /* drawn only by --bench */
        shd_set_vec3(&prog, "u_color", (float[3]){0.5f, 0.5f, 0.5f});
        mesh_draw_fullscreen();
        app_baseline_end(app);
    }
    if (app_benching(app)) { /* work done only to be timed */
        app_extra_pass_begin(app, "timed only");
        mesh_draw_fullscreen();
        app_pass_end(app);
    }
    app_pass_begin(app, "flat colour");
    float blue = app_view(app) == 1;
    shd_set_vec3(&prog, "u_color", (float[3]){blue ? 0 : par_f(app_params(app), "red"), 0, blue});
    mesh_draw_fullscreen();
    app_pass_end(app);
}
static void cleanup(app_t *app) {
    (void)app;
    shd_destroy(&prog);
}

static const lab_world_t test_world = {
    .name = "00_test",
    .title = "test",
    .params = params,
    .param_count = 2,
    .views = views,
    .view_count = 2,
    .presets = presets,
    .preset_count = 2,
    .uses_model = true,
    .uses_env = true,
    .lab_dir = TESTLAB,
    .root_dir = SHADELAB_ROOT_DIR,
};

static const lab_def_t test_lab = {
    .world = &test_world,
    .init = init,
    .frame = frame,
    .cleanup = cleanup,
    .variant = &(const lab_variant_t){.dir = TESTLAB},
};

/* ---- command line --------------------------------------------------------- */

static bool parse(app_opts_t *o, const char *line) {
    static char buf[512]; /* opts keeps pointers into it */
    char *argv[32] = {"lab"};
    int argc = 1;
    snprintf(buf, sizeof buf, "%s", line);
    for (char *t = strtok(buf, " "); t && argc < 32; t = strtok(NULL, " ")) argv[argc++] = t;
    log_clear_error();
    return app_parse_args(o, argc, argv);
}

Test(args, common_options) {
    app_opts_t o;
    cr_assert(parse(&o, "--headless --size 320x200 --view all --out /tmp/x --set red=0.5 --set broken=off "
                        "--camera side --model m.gltf --env e.exr --env-layout ball --bench 10 --quiet"));
    cr_expect_eq(o.backend, CTX_HEADLESS);
    cr_expect(o.width == 320 && o.height == 200);
    cr_expect_str_eq(o.view, "all");
    cr_expect_str_eq(o.out_dir, "/tmp/x");
    cr_expect_eq(o.set_count, 2);
    cr_expect_str_eq(o.sets[1], "broken=off");
    cr_expect_str_eq(o.camera, "side");
    cr_expect_str_eq(o.model, "m.gltf");
    cr_expect_str_eq(o.env, "e.exr");
    cr_expect_str_eq(o.env_layout, "ball");
    cr_expect_eq(o.bench, 10);
    cr_expect(o.quiet);
}

Test(args, equals_form) {
    app_opts_t o;
    cr_assert(parse(&o, "--view=blue --size=64x64 --backend=egl"));
    cr_expect_str_eq(o.view, "blue");
    cr_expect_eq(o.backend, CTX_EGL);
}

static void expect_bad_args(const char *line, const char *mention) {
    app_opts_t o;
    cr_expect(!parse(&o, line), "\"%s\" was accepted", line);
    cr_expect(strstr(log_last_error(), mention) != NULL, "message for \"%s\" should mention \"%s\": %s", line, mention,
              log_last_error());
}

Test(args, errors) {
    expect_bad_args("--frobnicate", "unknown option \"--frobnicate\"");
    expect_bad_args("--size 100", "WIDTHxHEIGHT");
    expect_bad_args("--size 4x4", "16..8192");
    expect_bad_args("--size 100x100x", "WIDTHxHEIGHT");
    expect_bad_args("--set", "needs a value");
    expect_bad_args("--bench zero", "number of frames");
    expect_bad_args("--backend vulkan", "unknown backend");
}

/* ---- app_open refuses bad input ------------------------------------------ */

static void expect_open_fails(app_opts_t o, const char *mention) {
    o.backend = CTX_HEADLESS;
    o.quiet = true;
    log_clear_error();
    app_t *app = app_open(&test_lab, &o);
    cr_expect(app == NULL, "the lab opened although it should refuse (expected: %s)", mention);
    app_close(app);
    cr_expect(strstr(log_last_error(), mention) != NULL, "the message should mention \"%s\": %s", mention,
              log_last_error());
}

Test(open, unknown_parameter) { expect_open_fails((app_opts_t){.sets = {"green=1"}, .set_count = 1}, "red, broken"); }
Test(open, out_of_range) { expect_open_fails((app_opts_t){.sets = {"red=2"}, .set_count = 1}, "0..1"); }
Test(open, unknown_view) { expect_open_fails((app_opts_t){.view = "green"}, "flat, blue, or all"); }
Test(open, unknown_preset) { expect_open_fails((app_opts_t){.camera = "top"}, "front, side"); }
Test(open, missing_model) {
    expect_open_fails((app_opts_t){.model = "/nonexistent/bunny.gltf"}, "/nonexistent/bunny.gltf");
}
Test(open, missing_env) {
    expect_open_fails((app_opts_t){.env = "/nonexistent/sky.exr"}, "--env /nonexistent/sky.exr");
}
Test(open, unknown_env_layout) {
    expect_open_fails((app_opts_t){.env_layout = "cubemap"}, "latlong, ball, angular, cross_h or cross_v");
}
Test(open, model_for_a_lab_without_models) {
    lab_world_t plain_world = test_world;
    plain_world.uses_model = false;
    lab_def_t plain = test_lab;
    plain.world = &plain_world;
    log_clear_error();
    app_t *app = app_open(&plain, &(app_opts_t){.backend = CTX_HEADLESS, .model = "x.gltf", .quiet = true});
    cr_expect(app == NULL);
    app_close(app);
    cr_expect(strstr(log_last_error(), "takes no model") != NULL, "%s", log_last_error());
}
Test(open, shader_error_names_file_and_line) {
    expect_open_fails((app_opts_t){.sets = {"broken=on"}, .set_count = 1}, "broken.frag:4:");
}

/* ---- contexts ------------------------------------------------------------ */

static void check_backend(ctx_backend_t b) {
    ctx_t *c = ctx_create(&(ctx_desc_t){.backend = b, .width = 64, .height = 32});
    cr_assert(c, "%s context: %s", ctx_backend_name(b), log_last_error());
    int w, h;
    ctx_size(c, &w, &h);
    cr_expect(w == 64 && h == 32);
    GLint major = 0, minor = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    cr_expect(major * 10 + minor >= 33, "GL %d.%d < 3.3", major, minor);
    glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    img_t img = {0};
    cr_assert(ctx_read_rgba(c, &img));
    cr_expect_float_eq(img_px(&img, 10, 10)[1], 1.0f, 1e-6f);
    img_free(&img);
    ctx_destroy(c);
}

Test(ctx, osmesa) { check_backend(CTX_OSMESA); }
Test(ctx, egl) { check_backend(CTX_EGL); }

static void check_no_stencil_refused(ctx_backend_t b) {
    log_clear_error();
    ctx_t *c = ctx_create(&(ctx_desc_t){.backend = b, .width = 16, .height = 16, .stencil_bits = CTX_NO_STENCIL});
    cr_expect(c == NULL, "a context without stencil bits was accepted");
    ctx_destroy(c);
    cr_expect(strstr(log_last_error(), "0 stencil bits") != NULL, "%s", log_last_error());
}

Test(ctx, osmesa_without_stencil_is_refused) { check_no_stencil_refused(CTX_OSMESA); }
Test(ctx, egl_without_stencil_is_refused) { check_no_stencil_refused(CTX_EGL); }

Test(ctx, window_without_display_says_so) {
    unsetenv("DISPLAY");
    unsetenv("WAYLAND_DISPLAY");
    log_clear_error();
    ctx_t *c = ctx_create(&(ctx_desc_t){.backend = CTX_WINDOW});
    cr_expect(c == NULL);
    ctx_destroy(c);
    cr_expect(strstr(log_last_error(), "--headless") != NULL, "%s", log_last_error());
}

/* ---- rendering and reload ------------------------------------------------ */

Test(render, views_and_parameters) {
    app_t *app = app_open(
        &test_lab,
        &(app_opts_t){
            .backend = CTX_HEADLESS, .width = 32, .height = 16, .sets = {"red=0.5"}, .set_count = 1, .quiet = true});
    cr_assert(app, "%s", log_last_error());
    img_t img = {0};
    cr_assert(app_render(app, 0, &img));
    cr_expect_float_eq(img_px(&img, 5, 5)[0], 0.5f, 0.01f, "red=0.5 should render half red");
    img_free(&img);
    cr_assert(app_render(app, app_find_view(app, "blue"), &img));
    cr_expect_float_eq(img_px(&img, 5, 5)[2], 1.0f, 0.01f);
    img_free(&img);
    cr_expect(app_set(app, "red=0.25"));
    cr_expect(!app_set(app, "red=7"));
    cr_expect(app_set_camera(app, "side"));
    cr_expect(!app_set_camera(app, "nowhere"));
    /* An observer not turned is the camera; turned, it stays as far from the target times its zoom. */
    app_camera_t same, turned;
    app_observer(app, 0.0f, 0.0f, 1.0f, &same);
    for (int k = 0; k < 16; k++)
        cr_expect_float_eq(((float *)same.view_proj)[k], ((const float *)app_camera(app)->view_proj)[k], 1e-5f);
    app_observer(app, 90.0f, 10.0f, 2.0f, &turned);
    const cam_t *cam = app_cam(app);
    cr_expect_float_eq(glm_vec3_distance(turned.eye, (float *)cam->target), 2.0f * cam->distance, 1e-4f);
    cr_expect(glm_vec3_distance(turned.eye, same.eye) > 0.5f * cam->distance, "the observer stands elsewhere");
    app_close(app);
}

/* app_variant: one program per set of defines, compiled once; a failed one
 * is not compiled again (nor its error logged again) on the next call. */
static app_variants_t variants;
static bool variant_init(app_t *app) {
    memset(&variants, 0, sizeof variants);
    variants.vs = "fullscreen.vert";
    variants.fs = "variant.frag";
    return app_variant(app, &variants, "#define LEVEL %d\n", 0) != NULL;
}
static void variant_frame(app_t *app) {
    const shd_t *s = app_variant(app, &variants, "#define LEVEL %d\n", (int)(2.0f * par_f(app_params(app), "red")));
    if (!s) return;
    shd_use(s);
    mesh_draw_fullscreen();
}
static void variant_cleanup(app_t *app) {
    (void)app;
    app_variants_destroy(&variants);
}

Test(render, variants_compile_once_per_defines) {
    const lab_def_t lab = {.world = &test_world,
                           .init = variant_init,
                           .frame = variant_frame,
                           .cleanup = variant_cleanup,
                           .variant = &(const lab_variant_t){.dir = TESTLAB}};
    app_t *app = app_open(&lab, &(app_opts_t){.backend = CTX_HEADLESS, .width = 8, .height = 8, .quiet = true});
    cr_assert(app, "%s", log_last_error());
    for (int level = 0; level <= 2; level++) {
        char set[32];
        snprintf(set, sizeof set, "red=%g", level / 2.0);
        cr_assert(app_set(app, set));
        img_t img = {0};
        cr_assert(app_render(app, 0, &img));
        cr_expect_float_eq(img_px(&img, 4, 4)[0], level / 2.0f, 0.01f, "LEVEL %d drew %f", level,
                           img_px(&img, 4, 4)[0]);
        img_free(&img);
    }
    cr_expect_eq(variants.count, 3, "three sets of defines, three programs (not %d)", variants.count);
    const shd_t *again = app_variant(app, &variants, "#define LEVEL %d\n", 1);
    cr_expect(again && again == &variants.v[1].shd, "the same defines give the same program");
    cr_expect_eq(variants.count, 3);
    log_clear_error();
    cr_expect_null(app_variant(app, &variants, "#define LEVEL %d\n", 3), "LEVEL 3 does not compile");
    cr_expect(strstr(log_last_error(), "variant.frag") != NULL, "the error names the file: %s", log_last_error());
    cr_expect(variants.v[3].shd.error[0], "the failed variant keeps its error for the window");
    log_clear_error();
    cr_expect_null(app_variant(app, &variants, "#define LEVEL %d\n", 3));
    cr_expect_str_empty(log_last_error(), "a failed variant is not compiled again");
    cr_expect_eq(variants.count, 4);
    for (int k = variants.count; k < APP_VARIANTS_MAX; k++)
        cr_assert(app_variant(app, &variants, "#define LEVEL 0\n#define UNUSED %d\n", k));
    cr_expect_null(app_variant(app, &variants, "#define LEVEL 0\n#define UNUSED %d\n", -1), "past the limit");
    cr_expect(strstr(log_last_error(), "more than") != NULL, "%s", log_last_error());
    log_clear_error();
    cr_expect_null(app_variant(app, &variants, "#define LEVEL 0\n#define UNUSED %d\n", -2));
    cr_expect_str_empty(log_last_error(), "the limit is said once, not on every call");
    app_close(app);
}

Test(render, reload_keeps_last_good_program) {
    char dir[] = "/tmp/shadelab_reload_XXXXXX";
    cr_assert(mkdtemp(dir));
    char path[128];
    snprintf(path, sizeof path, "%s/c.frag", dir);
    FILE *f = fopen(path, "w");
    fputs("#version 330 core\nout vec4 o;\nvoid main() { o = vec4(1.0); }\n", f);
    fclose(f);
    ctx_t *c = ctx_create(&(ctx_desc_t){.backend = CTX_HEADLESS, .width = 8, .height = 8});
    cr_assert(c);
    shd_t s;
    char common[512];
    snprintf(common, sizeof common, "%s/common/shaders", SHADELAB_ROOT_DIR);
    cr_assert(shd_create(&s, &(shd_desc_t){.vs = "fullscreen.vert", .fs = "c.frag", .dirs = {dir, common}}));
    unsigned good = s.id;
    sleep(1); /* file times have a resolution of a second */
    f = fopen(path, "w");
    fputs("#version 330 core\nout vec4 o;\nvoid main() { o = vec4(oops); }\n", f);
    fclose(f);
    cr_expect(!shd_reload(&s), "a broken file must not replace the program");
    cr_expect_eq(s.id, good, "the last good program stays");
    cr_expect(strstr(s.error, "c.frag:3:") != NULL, "the error names the file and line: %s", s.error);
    sleep(1);
    f = fopen(path, "w");
    fputs("#version 330 core\nout vec4 o;\nvoid main() { o = vec4(0.5); }\n", f);
    fclose(f);
    cr_expect(shd_reload(&s), "a fixed file is picked up");
    cr_expect_str_empty(s.error);
    shd_destroy(&s);
    ctx_destroy(c);
}

Test(render, headless_run_writes_views_and_contact_sheet) {
    char dir[] = "/tmp/shadelab_run_XXXXXX";
    cr_assert(mkdtemp(dir));
    char *argv[] = {"lab", "--headless", "--quiet", "--size", "64x32", "--out", dir};
    cr_assert_eq(app_main(&test_lab, 7, argv), 0);
    const char *files[] = {"flat.png", "blue.png", "contact_sheet.png"};
    for (int i = 0; i < 3; i++) {
        char path[256];
        snprintf(path, sizeof path, "%s/%s", dir, files[i]);
        img_t img = {0};
        cr_expect(img_read(&img, path), "%s was not written", path);
        img_free(&img);
    }
}

/* --bench prints each pass, the frame with and without the baseline pass
 * (what only the benchmark draws), the frame rate a student would see and
 * the cost of an empty pass. */
Test(render, bench_prints_the_frame_as_shown_and_its_rate) {
    char path[] = "/tmp/shadelab_bench_XXXXXX";
    int fd = mkstemp(path);
    cr_assert(fd >= 0);
    fflush(stdout);
    int saved = dup(STDOUT_FILENO);
    dup2(fd, STDOUT_FILENO);
    char *argv[] = {"lab", "--headless", "--quiet", "--size", "64x32", "--bench", "5"};
    int rc = app_main(&test_lab, 7, argv);
    fflush(stdout);
    dup2(saved, STDOUT_FILENO);
    close(saved);
    cr_assert_eq(rc, 0);
    char text[4096] = {0};
    lseek(fd, 0, SEEK_SET);
    cr_assert(read(fd, text, sizeof text - 1) > 0);
    close(fd);
    unlink(path);
    double base = -1, pass = -1, with = -1, shown = -1, fps = -1, empty = -1, extra = -1;
    bool extra_marked = false;
    for (char *line = strtok(text, "\n"); line; line = strtok(NULL, "\n")) {
        sscanf(line, " baseline: lit, no shadows %lf", &base);
        sscanf(line, " flat colour %lf", &pass);
        if (sscanf(line, " timed only %lf", &extra) == 1)
            extra_marked = strstr(line, "only while benchmarking") != NULL;
        sscanf(line, " frame, with the baseline %lf", &with);
        sscanf(line, " frame as shown %lf %*f %lf fps", &shown, &fps);
        sscanf(line, " empty pass: clear and wait %lf", &empty);
    }
    cr_expect(base > 0 && pass > 0 && empty >= 0, "every pass is timed: %f %f %f", base, pass, empty);
    cr_expect(shown > 0 && with >= shown, "the frame without the baseline is no longer than with it: %f %f", shown,
              with);
    cr_expect(extra > 0 && extra_marked, "a pass timed only while benchmarking is listed and marked");
    cr_expect(fabs(fps - 1000.0 / shown) < 0.051 * fps, "fps is the frame as shown's rate: %f for %f ms", fps, shown);
}

Test(render, main_exit_codes) {
    char *bad[] = {"lab", "--headless", "--set", "red=9"};
    cr_expect_eq(app_main(&test_lab, 4, bad), 1, "bad --set exits non-zero");
    char *unknown[] = {"lab", "--what"};
    cr_expect_eq(app_main(&test_lab, 2, unknown), 2, "unknown options exit 2");
    char *help[] = {"lab", "--help"};
    cr_expect_eq(app_main(&test_lab, 2, help), 0);
}

/* A program with a geometry stage: it runs between the two others, and its
 * errors name its own file and line. */
Test(render, geometry_stage_runs_and_names_its_errors) {
    char dir[] = "/tmp/shadelab_geom_XXXXXX";
    cr_assert(mkdtemp(dir));
    char path[128];
    snprintf(path, sizeof path, "%s/tint.geom", dir);
    FILE *f = fopen(path, "w");
    fputs("#version 330 core\nlayout(triangles) in;\nlayout(triangle_strip, max_vertices = 3) out;\n"
          "out vec3 g_colour;\nvoid main() {\n    for (int i = 0; i < 3; i++) {\n"
          "        gl_Position = gl_in[i].gl_Position;\n        g_colour = vec3(0.25, 0.5, 0.75);\n"
          "        EmitVertex();\n    }\n    EndPrimitive();\n}\n",
          f);
    fclose(f);
    snprintf(path, sizeof path, "%s/tint.frag", dir);
    f = fopen(path, "w");
    fputs("#version 330 core\nin vec3 g_colour;\nout vec4 o;\nvoid main() { o = vec4(g_colour, 1.0); }\n", f);
    fclose(f);
    ctx_t *c = ctx_create(&(ctx_desc_t){.backend = CTX_HEADLESS, .width = 8, .height = 8});
    cr_assert(c);
    char common[512];
    snprintf(common, sizeof common, "%s/common/shaders", SHADELAB_ROOT_DIR);
    shd_t s;
    cr_assert(
        shd_create(&s,
                   &(shd_desc_t){.vs = "fullscreen.vert", .gs = "tint.geom", .fs = "tint.frag", .dirs = {dir, common}}),
        "%s", s.error);
    glViewport(0, 0, 8, 8);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    shd_use(&s);
    mesh_draw_fullscreen();
    unsigned char px[4];
    glReadPixels(4, 4, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    cr_expect(abs(px[0] - 64) <= 1 && abs(px[1] - 128) <= 1 && abs(px[2] - 191) <= 1,
              "the geometry stage's colour should reach the frame: got %d %d %d", px[0], px[1], px[2]);
    shd_destroy(&s);
    snprintf(path, sizeof path, "%s/tint.geom", dir);
    f = fopen(path, "w");
    fputs("#version 330 core\nlayout(triangles) in;\nlayout(triangle_strip, max_vertices = 3) out;\n"
          "void main() { EmitVertex(oops); }\n",
          f);
    fclose(f);
    cr_expect(!shd_create(
        &s, &(shd_desc_t){.vs = "fullscreen.vert", .gs = "tint.geom", .fs = "tint.frag", .dirs = {dir, common}}));
    cr_expect(strstr(s.error, "tint.geom:4:") != NULL, "the error names the geometry file and line: %s", s.error);
    ctx_destroy(c);
}

Test(render, error_in_included_file_names_that_file) {
    ctx_t *c = ctx_create(&(ctx_desc_t){.backend = CTX_HEADLESS, .width = 8, .height = 8});
    cr_assert(c);
    char common[512];
    snprintf(common, sizeof common, "%s/common/shaders", SHADELAB_ROOT_DIR);
    shd_t s;
    log_clear_error();
    cr_expect(!shd_create(
        &s, &(shd_desc_t){.vs = "fullscreen.vert", .fs = "broken_include.frag", .dirs = {TESTLAB "/shaders", common}}));
    cr_expect(strstr(s.error, "broken_part.glsl:3:") != NULL, "the error should point at broken_part.glsl:3: %s",
              s.error);
    cr_expect(strstr(s.error, "u_not_declared") != NULL, "%s", s.error);
    ctx_destroy(c);
}

/* ---- the world alone -------------------------------------------------------- */

/* A world with a scene: a box, hidden while "red" is 0. */
static bool box_scene(app_t *app, scene_t *scene) {
    (void)app;
    mesh_cpu_t m;
    mat4 id = GLM_MAT4_IDENTITY_INIT;
    return mesh_box(&m, NULL) && scene_add(scene, "box", &m, id, (vec3){1, 1, 1}, true);
}
static void hide_when_dark(app_t *app, scene_t *scene) {
    scene->objects[0].hidden = par_f(app_params(app), "red") == 0.0f;
    app_cam(app)->znear = 0.25f;
}

Test(world, scene_camera_and_no_drawing) {
    lab_world_t w = test_world;
    w.build_scene = box_scene;
    w.update_world = hide_when_dark;
    app_t *app = app_open_world(
        &w,
        &(app_opts_t){.width = 64, .height = 32, .camera = "side", .sets = {"red=0"}, .set_count = 1, .quiet = true});
    cr_assert(app, "%s", log_last_error());
    cr_expect(app_lab(app) == NULL && app_world(app) == &w);
    cr_assert(app_scene(app) && app_scene(app)->count == 1, "the world's scene was not built");
    cr_expect(app_scene(app)->objects[0].hidden, "update_world was not applied");
    cr_expect_str_eq(app_preset_name(app), "side");
    /* The camera is the preset's, with the range update_world set. */
    cam_t cam = {0};
    cam_from_preset(&cam, &presets[1]);
    cam.znear = 0.25f;
    mat4 view, proj;
    cam_view(&cam, view);
    cam_proj(&cam, 2.0f, proj);
    const app_camera_t *c = app_camera(app);
    for (int i = 0; i < 16; i++) {
        float v = ((float *)view)[i], p = ((float *)proj)[i];
        cr_expect(fabsf(((float *)c->view)[i] - v) <= 1e-5f * (1.0f + fabsf(v)), "view[%d]", i);
        cr_expect(fabsf(((float *)c->proj)[i] - p) <= 1e-5f * (1.0f + fabsf(p)), "proj[%d]: %.9g, expected %.9g", i,
                  ((float *)c->proj)[i], p);
    }
    log_clear_error();
    cr_expect(!app_render(app, 0, NULL), "a world-only app drew a view");
    cr_expect(strstr(log_last_error(), "world-only") != NULL, "%s", log_last_error());
    app_close(app);
}

Test(world, bad_options_are_refused_as_by_the_lab) {
    log_clear_error();
    app_t *app = app_open_world(&test_world, &(app_opts_t){.sets = {"red=2"}, .set_count = 1, .quiet = true});
    cr_expect(app == NULL);
    app_close(app);
    cr_expect(strstr(log_last_error(), "0..1") != NULL, "%s", log_last_error());
}

/* A parameter's key may not be one the kit uses (a view's digit, H, P, R,
 * D, C) or another parameter's: the lab is refused, naming the key. */
Test(world, parameter_keys_must_be_free) {
    static const char keys[][2] = {{'C', 0}, {'3', 0}, {'X', 'X'}};
    for (int k = 0; k < 3; k++) {
        par_def_t defs[2] = {params[0], params[1]};
        defs[0].key = keys[k][0];
        defs[1].key = keys[k][1];
        lab_world_t w = test_world;
        w.params = defs;
        app_t *app = app_open_world(&w, &(app_opts_t){.width = 16, .height = 16, .quiet = true});
        cr_expect(app == NULL, "key '%c' was accepted", keys[k][0]);
        cr_expect(strstr(log_last_error(), "key '") != NULL, "the refusal names the key: %s", log_last_error());
        app_close(app);
    }
    par_def_t defs[2] = {params[0], params[1]};
    defs[0].key = 'X', defs[1].key = 'Y';
    lab_world_t w = test_world;
    w.params = defs;
    app_t *app = app_open_world(&w, &(app_opts_t){.width = 16, .height = 16, .quiet = true});
    cr_expect(app != NULL, "two free keys were refused: %s", log_last_error());
    app_close(app);
}
