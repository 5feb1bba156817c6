/* app — the lab runner.
 *
 * A lab declares itself as data with LAB_MAIN(...) and writes only what is
 * particular to its topic: init, frame, cleanup. The app owns main(), the
 * common command line, the context, parameters, camera, debug views, the UI,
 * screenshots, hot reload, headless output and --bench.
 *
 * Tests drive the same lab through app_open()/app_render() without main():
 * a lab's lab.c compiled with LAB_NO_MAIN defines only its lab_def_t. */
#ifndef SHADELAB_APP_H
#define SHADELAB_APP_H

#include <stdbool.h>
#include <stdio.h>

#include <cglm/cglm.h>

#include "shadelab/cam.h"
#include "shadelab/ctx.h"
#include "shadelab/dbg.h"
#include "shadelab/img.h"
#include "shadelab/par.h"
#include "shadelab/scene.h"
#include "shadelab/shd.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct app_t app_t;

/* What a lab shows, apart from how it draws it: its parameters, views and
 * camera presets, and the scene it builds from them. A lab declares it in
 * world.c with LAB_WORLD(...). The graded tests' judges link the world
 * alone — no passes, no student code — to know the scene, cameras and
 * lights their oracles need (app_open_world). */
typedef struct lab_world_t {
    const char *name;    /* "01_shadow_mapping" */
    const char *title;   /* "Shadow mapping" */
    const char *summary; /* one line for --help and the lab table */
    const par_def_t *params;
    int param_count;
    const dbg_view_def_t *views;
    int view_count;
    const cam_preset_t *presets; /* the first is the default camera */
    int preset_count;
    bool uses_model, uses_env; /* whether --model / --env mean anything to this lab */
    /* Optional: builds the lab's scene from its parameters and --model
     * (app_params, app_model_path, app_asset). The lab's init calls it
     * through app_build_scene; a world-only app calls it itself. */
    bool (*build_scene)(app_t *app, scene_t *scene);
    /* Optional: applies the parameters that change the built world (objects
     * shown or hidden, the camera's range): before every frame, and once in
     * a world-only app. */
    void (*update_world)(app_t *app, scene_t *scene);
    /* Filled in by LAB_WORLD from the build: where the lab's files live. */
    const char *lab_dir, *root_dir;
} lab_world_t;

/* Which build of the lab this is: the student's files (the stubs or a
 * submission), the solution's, or a known bug's. Each build defines one
 * (cmake/shadelab_lab.cmake generates it), so that the lab's own objects are
 * compiled once and shared by all of them. */
typedef struct lab_variant_t {
    const char *dir;  /* where this variant's student files live (its shaders/ first on the search path) */
    bool is_solution; /* the reference solution's build */
} lab_variant_t;

/* How a lab draws its world: the passes, in lab.c with LAB_MAIN(...). */
typedef struct lab_def_t {
    const lab_world_t *world;
    bool (*init)(app_t *app);  /* create resources; false = failed (message logged) */
    void (*frame)(app_t *app); /* render app_view(app) into the target */
    void (*cleanup)(app_t *app);
    void (*ui)(app_t *app);                /* optional lines in the panel (window mode) */
    void (*report)(app_t *app, FILE *out); /* optional: --report FILE writes Markdown measurements */
    /* Filled in by LAB_MAIN: the build's variant (lab_variant, defined by the build). */
    const lab_variant_t *variant;
} lab_def_t;

#define LAB_COUNT(array) ((int)(sizeof(array) / sizeof((array)[0])))

#ifndef SHADELAB_LAB_DIR
#define SHADELAB_LAB_DIR "."
#endif
#ifndef SHADELAB_ROOT_DIR
#define SHADELAB_ROOT_DIR "."
#endif

#define LAB_WORLD(...)                                                                                                 \
    const lab_world_t lab_world = {__VA_ARGS__, .lab_dir = SHADELAB_LAB_DIR, .root_dir = SHADELAB_ROOT_DIR}
#define LAB_DEF(...)                                                                                                   \
    extern const lab_world_t lab_world;                                                                                \
    extern const lab_variant_t lab_variant;                                                                            \
    const lab_def_t lab_def = {.world = &lab_world, __VA_ARGS__, .variant = &lab_variant}
#ifdef LAB_NO_MAIN
#define LAB_MAIN(...) LAB_DEF(__VA_ARGS__)
#else
#define LAB_MAIN(...)                                                                                                  \
    LAB_DEF(__VA_ARGS__);                                                                                              \
    int main(int argc, char **argv) { return app_main(&lab_def, argc, argv); }
#endif

/* The common command line (see `--help`). */
typedef struct app_opts_t {
    ctx_backend_t backend; /* --headless / --backend NAME; default auto */
    int width, height;     /* --size WxH; default 960x540 */
    const char *view;      /* --view NAME|all; default: all headless, the first in a window */
    const char *out_dir;   /* --out DIR; default out/<lab name> */
    const char *sets[64];  /* --set NAME=VALUE, in order */
    int set_count;
    const char *camera;     /* --camera PRESET */
    const char *model;      /* --model FILE.gltf */
    const char *env;        /* --env FILE.exr */
    const char *env_layout; /* --env-layout NAME (env_layout_parse); NULL: from the image's shape */
    int bench;              /* --bench N: frames to time; 0 = off */
    bool list, help, solution;
    bool quiet;         /* --quiet: only errors */
    bool hidden;        /* --hidden: invisible window (tests under Xvfb) */
    int frames;         /* --frames N: window mode quits after N frames (tests) */
    const char *report; /* --report FILE: the lab's measurements as Markdown */
} app_opts_t;

/* Parses argv into opts. Returns false with a message for an unknown option
 * or a malformed value. Lab-specific checks (names of views, presets and
 * parameters) happen in app_open(). */
bool app_parse_args(app_opts_t *opts, int argc, char **argv);
void app_print_help(const lab_world_t *world);
void app_print_list(const lab_world_t *world);

int app_main(const lab_def_t *lab, int argc, char **argv);

/* Creates the context and runs the lab's init with the options applied.
 * Returns NULL (message logged) on any bad input. */
app_t *app_open(const lab_def_t *lab, const app_opts_t *opts);
/* The lab's world without its passes, for the judges: the options are
 * checked as app_open checks them, a headless context is made, the scene is
 * built (build_scene, update_world) and the camera set; nothing is drawn and
 * nothing of lab.c or the student's code runs. app_render refuses. */
app_t *app_open_world(const lab_world_t *world, const app_opts_t *opts);
void app_close(app_t *app);

/* Renders one frame of view `view` and reads it back (RGBA). */
bool app_render(app_t *app, int view, img_t *out);
/* The target's colour as it is now (RGBA, top row first). */
bool app_read_color(app_t *app, img_t *out);
/* After app_render: the target's depth buffer as 1-channel [0,1] window depth,
 * top row first. */
bool app_read_depth(app_t *app, img_t *out);

/* After app_render: the target's stencil values (0..255 as floats), top row first. */
bool app_read_stencil(app_t *app, img_t *out);

int app_find_view(const app_t *app, const char *name); /* -1 if none */
bool app_set(app_t *app, const char *assignment);      /* "name=value" */
bool app_set_camera(app_t *app, const char *preset);

/* The name of the reference image for a view under the current camera preset
 * and parameters: "<preset>__<view>", then "__name=value" for each parameter
 * that differs from its default. References live in tests/golden/<lab>/. */
void app_reference_name(const app_t *app, int view, char *out, int size);

/* ---- for labs ---------------------------------------------------------- */

const lab_def_t *app_lab(const app_t *app); /* NULL in a world-only app */
const lab_world_t *app_world(const app_t *app);
/* The camera preset in use (NULL when the lab has none). */
const char *app_preset_name(const app_t *app);
/* Builds the world's scene into `scene` (world->build_scene) and makes it
 * the app's (app_set_scene): the first step of a lab's init. */
bool app_build_scene(app_t *app, scene_t *scene);
par_set_t *app_params(app_t *app);
dbg_t *app_dbg(app_t *app);
int app_view(const app_t *app);
const char *app_view_name(const app_t *app);
bool app_is_window(const app_t *app);
/* True in a window while the lab's own image is shown (not the reference or
 * the difference): window-only extras such as insets go in then. */
bool app_show_extras(const app_t *app);
void app_size(const app_t *app, int *width, int *height);
double app_time(const app_t *app);
/* A monotonic clock in seconds, for CPU timings a lab shows itself. */
double app_clock_seconds(void);
/* Optional files from --model / --env (NULL when not given). */
const char *app_model_path(const app_t *app);
const char *app_env_path(const app_t *app);
/* --env-layout's name (checked by app_open), or NULL. */
const char *app_env_layout(const app_t *app);
/* Where images go: --out, or out/<lab name>; created if missing. */
const char *app_out_dir(app_t *app);

/* Median milliseconds per frame of `frames` renders of `view` (glFinish
 * around each), for a lab's --report. */
double app_time_view(app_t *app, int view, int frames);

/* An asset's path under assets/ (static buffer, valid until the next call). */
const char *app_asset(const app_t *app, const char *name);

/* The eye camera of this frame (of the preset, before any frame). */
typedef struct app_camera_t {
    mat4 view, proj, view_proj, inv_view_proj;
    vec3 eye;
    float znear, zfar;
} app_camera_t;
const app_camera_t *app_camera(const app_t *app);
/* An observer beside the camera, for views that show the camera's rays in
 * 3D: its orbit turned by dyaw degrees about the target, raised by dpitch
 * (up to 80), its distance times `zoom`, at the target's aspect. */
void app_observer(app_t *app, float dyaw, float dpitch, float zoom, app_camera_t *out);
/* Replaces this frame's projection (e.g. with an infinite far plane;
 * zfar = INFINITY then): view_proj and inv_view_proj follow, and so do the
 * oracles that unproject the depth buffer. Call at the start of frame(). */
void app_set_projection(app_t *app, const mat4 proj, float zfar);
cam_t *app_cam(app_t *app);

/* Builds a program from the lab's shader search path (variant, lab, common)
 * and registers it for hot reload in window mode. */
bool app_shader(app_t *app, shd_t *shd, const char *vs, const char *fs, const char *defines);
/* The same with a geometry stage `gs` between the two (layered rendering,
 * extrusion on the GPU). */
bool app_shader_gs(app_t *app, shd_t *shd, const char *vs, const char *gs, const char *fs, const char *defines);

/* Variants: one program compiled per set of #defines, each the first time
 * it is asked for. A view mode or an option that would be a uniform branch
 * becomes a constant, and each variant holds only what it computes: a
 * software renderer runs every side of a branch, so an "uber" shader costs
 * all its modes at once. A variant that fails to compile is not tried again
 * every frame: its error is logged once and shown in the window, and the
 * hot reload rebuilds it when its files change. Keep the struct where it
 * stays put (the lab's state): the programs are registered by address. */
#define APP_VARIANTS_MAX        32
#define APP_VARIANT_DEFINES_MAX 160
typedef struct app_variants_t {
    const char *vs, *gs, *fs; /* the sources (gs optional), set before the first call */
    int count;
    bool full_said; /* more than APP_VARIANTS_MAX were asked for, and the log said so */
    struct app_variant_t {
        char defines[APP_VARIANT_DEFINES_MAX];
        shd_t shd;
    } v[APP_VARIANTS_MAX];
} app_variants_t;

/* The variant for `defines_fmt` (printf-style, e.g. "#define MODE %d\n"),
 * compiled when first asked for; NULL, the error logged, when it did not
 * compile. */
const shd_t *app_variant(app_t *app, app_variants_t *variants, const char *defines_fmt, ...)
    __attribute__((format(printf, 3, 4)));
void app_variants_destroy(app_variants_t *variants);

/* The lab's shader search path (variant, lab, common), NULL-ended, for
 * framework calls that build their own programs (env_make_cube). */
void app_shader_dirs(const app_t *app, const char *dirs[SHD_MAX_DIRS]);
/* Binds the final target (after the lab's own passes into FBOs). */
void app_bind_target(app_t *app);

/* The lab's scene, for the oracles (tests read its world-space triangles). */
void app_set_scene(app_t *app, scene_t *scene);
scene_t *app_scene(const app_t *app);

/* A long computation's progress in the window (a bake through task_run
 * calls it as its `progress`): the label and a bar at `done` (0..1), shown
 * at once (the lab's frame is not drawn meanwhile); nothing headless. Pass
 * the app as the callback's user pointer. It draws into the window's
 * target and leaves GL state as the overlay does: call it (bake) before
 * the frame binds its own target and state, as lab 11 does. */
void app_progress(void *app, const char *label, float done);

/* Named pass timings for --bench (CPU time around glFinish). */
void app_pass_begin(app_t *app, const char *name);
/* The same for work the lab does only to time it (lab 08's conversion,
 * redone every benchmarked frame): timed and listed, but left out of the
 * frame as shown, as the baseline is. End it with app_pass_end. */
void app_extra_pass_begin(app_t *app, const char *name);
void app_pass_end(app_t *app);
/* True while --bench times frames. */
bool app_benching(const app_t *app);
/* The pass --bench's ratios refer to: while benchmarking, begin returns true
 * and starts timing; the lab draws its scene lit, without shadows, then calls
 * end, which stops timing and clears the target for the real pass:
 *     if (app_baseline_begin(app)) { draw_plain(...); app_baseline_end(app); } */
bool app_baseline_begin(app_t *app);
void app_baseline_end(app_t *app);

#ifdef __cplusplus
}
#endif
#endif
