#include "shadelab/app.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#ifndef GLFW_INCLUDE_NONE
#define GLFW_INCLUDE_NONE
#endif
#include <GLFW/glfw3.h>

#include "shadelab/env.h"
#include "shadelab/gl.h"
#include "shadelab/log.h"
#include "shadelab/tex.h"
#include "shadelab/ui.h"

#define APP_MAX_SHADERS 128
#define APP_MAX_PASSES  16
#define APP_MAX_BENCH   4096

/* Key presses are queued by a callback: polling glfwGetKey() would miss a
 * tap that is pressed and released between two frames (slow frames under
 * software rendering). */
typedef struct input_t {
    bool pressed[GLFW_KEY_LAST + 1];
    double mouse_x, mouse_y;
    float scroll;
} input_t;

struct app_t {
    const lab_def_t *lab;     /* NULL in a world-only app */
    const lab_world_t *world; /* lab->world, or the world alone */
    app_opts_t opts;
    ctx_t *ctx;
    dbg_t *dbg;
    par_set_t params;
    cam_t cam;
    int preset;
    int view;
    app_camera_t camera;
    char dirs_storage[3][SHD_PATH_MAX];
    shd_t *shaders[APP_MAX_SHADERS];
    int shader_count;
    scene_t *scene;
    scene_t own_scene; /* a world-only app's */
    double start_time, time;
    bool lab_ready;
    /* --bench */
    const char *pass_names[APP_MAX_PASSES];
    double *pass_samples[APP_MAX_PASSES];
    bool pass_extra[APP_MAX_PASSES]; /* drawn only while benchmarking: not part of the frame as shown */
    int pass_count, sample_count, current_pass;
    double pass_start;
    bool benching;
    /* window state */
    bool show_help;
    int reference_mode; /* 0 = own image, 1 = reference, 2 = difference */
    tex_t reference, frame_copy;
    char reference_key[512];
    bool reference_found;
    bool camera_moved;               /* orbited away from the preset: references do not apply */
    char status[SHD_PATH_MAX + 160]; /* a line shown in the panel (saved screenshot, ...) */
    char asset_path[SHD_PATH_MAX];
    input_t input;
    int screenshot_count;
    char out_dir[SHD_PATH_MAX];
};

double app_clock_seconds(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

/* ---- command line -------------------------------------------------------- */

static bool parse_int(const char *s, int lo, int hi, int *out) {
    char *end;
    errno = 0;
    long v = strtol(s, &end, 10);
    if (end == s || *end || errno || v < lo || v > hi) return false;
    *out = (int)v;
    return true;
}

bool app_parse_args(app_opts_t *o, int argc, char **argv) {
    memset(o, 0, sizeof *o);
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        /* Options that take a value accept "--opt value" and "--opt=value". */
        const char *value = NULL;
        char name[64];
        const char *eq = strncmp(a, "--", 2) == 0 ? strchr(a, '=') : NULL;
        if (eq && (size_t)(eq - a) < sizeof name) {
            snprintf(name, sizeof name, "%.*s", (int)(eq - a), a);
            value = eq + 1;
        } else {
            snprintf(name, sizeof name, "%s", a);
        }
#define NEED_VALUE()                                                                                                   \
    do {                                                                                                               \
        if (!value) {                                                                                                  \
            if (i + 1 >= argc) {                                                                                       \
                log_error("option %s needs a value (see --help)", name);                                               \
                return false;                                                                                          \
            }                                                                                                          \
            value = argv[++i];                                                                                         \
        }                                                                                                              \
    } while (0)
        if (!strcmp(name, "--headless"))
            o->backend = CTX_HEADLESS;
        else if (!strcmp(name, "--help") || !strcmp(name, "-h"))
            o->help = true;
        else if (!strcmp(name, "--list"))
            o->list = true;
        else if (!strcmp(name, "--solution"))
            o->solution = true;
        else if (!strcmp(name, "--quiet"))
            o->quiet = true;
        else if (!strcmp(name, "--hidden"))
            o->hidden = true;
        else if (!strcmp(name, "--backend")) {
            NEED_VALUE();
            if (!strcmp(value, "window"))
                o->backend = CTX_WINDOW;
            else if (!strcmp(value, "osmesa"))
                o->backend = CTX_OSMESA;
            else if (!strcmp(value, "egl"))
                o->backend = CTX_EGL;
            else if (!strcmp(value, "headless"))
                o->backend = CTX_HEADLESS;
            else {
                log_error("--backend %s: unknown backend; use window, headless, osmesa or egl", value);
                return false;
            }
        } else if (!strcmp(name, "--size")) {
            NEED_VALUE();
            int w = 0, h = 0, n = 0;
            if (sscanf(value, "%dx%d%n", &w, &h, &n) != 2 || value[n] || w < 16 || h < 16 || w > 8192 || h > 8192) {
                log_error("--size %s: expected WIDTHxHEIGHT with each side in 16..8192, e.g. --size 960x540", value);
                return false;
            }
            o->width = w;
            o->height = h;
        } else if (!strcmp(name, "--view")) {
            NEED_VALUE();
            o->view = value;
        } else if (!strcmp(name, "--out")) {
            NEED_VALUE();
            o->out_dir = value;
        } else if (!strcmp(name, "--camera")) {
            NEED_VALUE();
            o->camera = value;
        } else if (!strcmp(name, "--model")) {
            NEED_VALUE();
            o->model = value;
        } else if (!strcmp(name, "--env")) {
            NEED_VALUE();
            o->env = value;
        } else if (!strcmp(name, "--env-layout")) {
            NEED_VALUE();
            o->env_layout = value;
        } else if (!strcmp(name, "--report")) {
            NEED_VALUE();
            o->report = value;
        } else if (!strcmp(name, "--set")) {
            NEED_VALUE();
            if (o->set_count >= (int)(sizeof o->sets / sizeof o->sets[0])) {
                log_error("too many --set options (at most 64)");
                return false;
            }
            o->sets[o->set_count++] = value;
        } else if (!strcmp(name, "--bench") || !strcmp(name, "--frames")) {
            NEED_VALUE();
            int n;
            if (!parse_int(value, 1, 100000, &n)) {
                log_error("%s %s: expected a number of frames in 1..100000", name, value);
                return false;
            }
            if (!strcmp(name, "--bench"))
                o->bench = n;
            else
                o->frames = n;
        } else {
            log_error("unknown option \"%s\"; run with --help for the list of options", a);
            return false;
        }
#undef NEED_VALUE
    }
    return true;
}

void app_print_help(const lab_world_t *lab) {
    printf("%s — %s\n%s%s\n", lab->name, lab->title, lab->summary ? lab->summary : "", lab->summary ? "\n" : "");
    printf("usage: %s [options]\n"
           "  --headless          render offscreen (the default when there is no display)\n"
           "  --backend NAME      window | headless | osmesa | egl\n"
           "  --size WxH          framebuffer size (default 960x540)\n"
           "  --view NAME|all     debug view(s) to show or write (see --list)\n"
           "  --out DIR           where headless images go (default out/%s)\n"
           "  --set NAME=VALUE    set a parameter (repeatable; see --list)\n"
           "  --camera PRESET     start from a named camera preset\n",
           lab->name, lab->name);
    /* Only what this lab takes: the others are refused. */
    if (lab->uses_model) printf("  --model FILE.gltf   replace the default model\n");
    if (lab->uses_env)
        printf("  --env FILE          replace the default environment map (OpenEXR or Radiance HDR)\n"
               "  --env-layout NAME   the --env file's layout: latlong, ball, angular, cross_h, cross_v\n"
               "                      (default: from its shape; a square image is taken as a mirror ball)\n");
    printf("  --bench N           time N frames and print per-pass median ms\n"
           "  --report FILE       write the lab's measurements as Markdown (labs that have them)\n"
           "  --list              print parameters, views and camera presets\n"
           "  --quiet             print only errors\n"
           "  --help              this text\n"
           "In a window: 1-9 pick a view, H help, P screenshot, C next camera preset, mouse drag orbits,\n"
           "scroll zooms, R/D show the reference image / the difference where one exists, Esc quits.\n");
}

void app_print_list(const lab_world_t *lab) {
    par_set_t set;
    if (par_init(&set, lab->params, lab->param_count)) {
        char text[8192];
        par_describe(&set, text, sizeof text);
        printf("parameters (--set NAME=VALUE):\n%s", text);
    }
    printf("views (--view NAME, or keys 1-9):\n");
    for (int i = 0; i < lab->view_count; i++)
        printf("  %d %-20s %s\n", i + 1, lab->views[i].name, lab->views[i].help ? lab->views[i].help : "");
    printf("camera presets (--camera NAME):\n");
    for (int i = 0; i < lab->preset_count; i++)
        printf("  %-22s %s\n", lab->presets[i].name, lab->presets[i].help ? lab->presets[i].help : "");
}

/* ---- lifetime ----------------------------------------------------------- */

static bool check_readable(const char *what, const char *path) {
    FILE *f = path ? fopen(path, "rb") : NULL;
    if (!f && path) {
        log_error("%s %s: cannot open the file (%s); check the path", what, path, strerror(errno));
        return false;
    }
    if (f) fclose(f);
    return true;
}

static int find_view(const lab_world_t *lab, const char *name) {
    for (int i = 0; i < lab->view_count; i++)
        if (!strcmp(lab->views[i].name, name)) return i;
    return -1;
}

static void list_names(char *out, size_t size, int count, const char *(*get)(const lab_world_t *, int),
                       const lab_world_t *lab) {
    out[0] = '\0';
    for (int i = 0; i < count; i++) {
        size_t len = strlen(out);
        snprintf(out + len, size - len, "%s%s", i ? ", " : "", get(lab, i));
    }
}
static const char *view_name_at(const lab_world_t *l, int i) { return l->views[i].name; }
static const char *preset_name_at(const lab_world_t *l, int i) { return l->presets[i].name; }

static void update_camera(app_t *app);

bool app_set_camera(app_t *app, const char *name) {
    const lab_world_t *lab = app->world;
    for (int i = 0; i < lab->preset_count; i++)
        if (!strcmp(lab->presets[i].name, name)) {
            app->preset = i;
            app->camera_moved = false;
            cam_from_preset(&app->cam, &lab->presets[i]);
            if (app->ctx) update_camera(app);
            return true;
        }
    char names[1024];
    list_names(names, sizeof names, lab->preset_count, preset_name_at, lab);
    log_error("--camera %s: unknown camera preset; this lab has: %s", name, names);
    return false;
}

bool app_set(app_t *app, const char *assignment) { return par_set_string(&app->params, assignment); }

int app_find_view(const app_t *app, const char *name) { return find_view(app->world, name); }

void app_reference_name(const app_t *app, int view, char *out, int size) {
    const lab_world_t *lab = app->world;
    int used = snprintf(out, (size_t)size, "%s__%s", lab->preset_count ? lab->presets[app->preset].name : "default",
                        lab->views[view].name);
    par_set_t defaults;
    par_init(&defaults, lab->params, lab->param_count);
    for (int i = 0; i < app->params.count && used < size; i++) {
        if (!memcmp(app->params.values[i], defaults.values[i], sizeof defaults.values[i])) continue;
        char value[64];
        par_format(&app->params, i, value, sizeof value);
        used += snprintf(out + used, (size_t)(size - used), "__%s=%s", lab->params[i].name, value);
    }
}

/* What app_open and app_open_world share: the options checked against the
 * world, the parameters, the camera and the context. */
/* The keys every lab's window uses (handle_keys): the views' digits, H, P,
 * R, D and C. A parameter's key must be none of them and no other
 * parameter's, or one press would do two things. */
static bool keys_are_free(const lab_world_t *lab) {
    for (int i = 0; i < lab->param_count; i++) {
        int key = lab->params[i].key;
        if (!key) continue;
        const char *other = NULL;
        for (int j = 0; j < i && !other; j++)
            if (lab->params[j].key == key) other = lab->params[j].name;
        if ((key >= '1' && key <= '9') || strchr("HPRDC", key) || other) {
            log_error("lab %s: parameter %s's key '%c' is already taken by %s%s (the kit's keys are 1-9, H, P, R, D "
                      "and C): give it another in the world's parameter table",
                      lab->name, lab->params[i].name, key, other ? "parameter " : "the kit", other ? other : "");
            return false;
        }
    }
    return true;
}

static app_t *open_common(const lab_def_t *def, const lab_world_t *lab, const app_opts_t *opts) {
    app_t *app = calloc(1, sizeof *app);
    if (!app) return NULL;
    log_clear_error();
    app->lab = def;
    app->world = lab;
    app->opts = *opts;
    log_set_quiet(opts->quiet);
    if (lab->view_count < 1 || (def && !def->frame)) {
        log_error("lab %s declares no views or no frame function", lab->name);
        goto fail;
    }
    if (!keys_are_free(lab)) goto fail;
    /* Everything the user typed is checked before any window opens. */
    if (!par_init(&app->params, lab->params, lab->param_count)) goto fail;
    for (int i = 0; i < opts->set_count; i++)
        if (!par_set_string(&app->params, opts->sets[i])) goto fail;
    if (lab->preset_count > 0)
        cam_from_preset(&app->cam, &lab->presets[0]);
    else
        app->cam = (cam_t){.distance = 6.0f, .pitch = 25.0f};
    if (opts->camera && !app_set_camera(app, opts->camera)) goto fail;
    if (opts->view && strcmp(opts->view, "all") != 0) {
        app->view = find_view(lab, opts->view);
        if (app->view < 0) {
            char names[1024];
            list_names(names, sizeof names, lab->view_count, view_name_at, lab);
            log_error("--view %s: unknown view; this lab has: %s, or all", opts->view, names);
            goto fail;
        }
    }
    if ((opts->model && !lab->uses_model) || (opts->env && !lab->uses_env)) {
        log_error("%s: lab %s takes no %s; remove the option", opts->model && !lab->uses_model ? "--model" : "--env",
                  lab->name, opts->model && !lab->uses_model ? "model" : "environment map");
        goto fail;
    }
    if (!check_readable("--model", opts->model) || !check_readable("--env", opts->env)) goto fail;
    env_layout_t layout;
    if (opts->env_layout && (!lab->uses_env || !env_layout_parse(opts->env_layout, &layout))) {
        if (!lab->uses_env)
            log_error("--env-layout: lab %s takes no environment map; remove the option", lab->name);
        else
            log_error("--env-layout %s: unknown layout; say latlong, ball, angular, cross_h or cross_v (or leave it "
                      "out to infer it from the image's shape)",
                      opts->env_layout);
        goto fail;
    }

    app->ctx = ctx_create(&(ctx_desc_t){.backend = def ? opts->backend : CTX_HEADLESS,
                                        .width = opts->width,
                                        .height = opts->height,
                                        .title = lab->title,
                                        .hidden = opts->hidden});
    if (!app->ctx) goto fail;
    update_camera(app);
    snprintf(app->dirs_storage[0], SHD_PATH_MAX, "%s/shaders", def ? def->variant->dir : lab->lab_dir);
    snprintf(app->dirs_storage[1], SHD_PATH_MAX, "%s/shaders", lab->lab_dir);
    snprintf(app->dirs_storage[2], SHD_PATH_MAX, "%s/common/shaders", lab->root_dir);
    app->start_time = app_clock_seconds();
    return app;
fail:
    app_close(app);
    return NULL;
}

app_t *app_open(const lab_def_t *lab, const app_opts_t *opts) {
    app_t *app = open_common(lab, lab->world, opts);
    if (!app) return NULL;
    app->dbg = dbg_create(app->dirs_storage[2]);
    if (!app->dbg) goto fail;
    if (lab->init && !lab->init(app)) {
        /* The cause has been reported where it was found; say more only if not. */
        if (!log_last_error()[0]) log_error("lab %s could not start: its init() failed", lab->world->name);
        goto fail;
    }
    app->lab_ready = true;
    return app;
fail:
    app_close(app);
    return NULL;
}

app_t *app_open_world(const lab_world_t *world, const app_opts_t *opts) {
    app_t *app = open_common(NULL, world, opts);
    if (!app) return NULL;
    if (world->build_scene && !app_build_scene(app, &app->own_scene)) {
        if (!log_last_error()[0]) log_error("lab %s: its scene could not be built", world->name);
        app_close(app);
        return NULL;
    }
    if (world->update_world && app->scene) world->update_world(app, app->scene);
    update_camera(app); /* build_scene may have set the camera's range */
    return app;
}

bool app_build_scene(app_t *app, scene_t *scene) {
    if (!app->world->build_scene) {
        log_error("lab %s has no build_scene in its world", app->world->name);
        return false;
    }
    app_set_scene(app, scene);
    return app->world->build_scene(app, scene);
}

void app_close(app_t *app) {
    if (!app) return;
    if (app->lab_ready && app->lab->cleanup) app->lab->cleanup(app);
    scene_destroy(&app->own_scene);
    tex_destroy(&app->reference);
    tex_destroy(&app->frame_copy);
    dbg_destroy(app->dbg);
    for (int i = 0; i < APP_MAX_PASSES; i++) free(app->pass_samples[i]);
    ctx_destroy(app->ctx);
    free(app);
}

/* ---- lab-facing --------------------------------------------------------- */

const lab_def_t *app_lab(const app_t *app) { return app->lab; }
const lab_world_t *app_world(const app_t *app) { return app->world; }
const char *app_preset_name(const app_t *app) {
    return app->world->preset_count ? app->world->presets[app->preset].name : NULL;
}
par_set_t *app_params(app_t *app) { return &app->params; }
dbg_t *app_dbg(app_t *app) { return app->dbg; }
int app_view(const app_t *app) { return app->view; }
const char *app_view_name(const app_t *app) { return app->world->views[app->view].name; }
bool app_is_window(const app_t *app) { return ctx_is_window(app->ctx); }
bool app_show_extras(const app_t *app) { return ctx_is_window(app->ctx) && app->reference_mode == 0; }
void app_size(const app_t *app, int *w, int *h) { ctx_size(app->ctx, w, h); }
double app_time(const app_t *app) { return app->time; }
const char *app_model_path(const app_t *app) { return app->opts.model; }
const char *app_env_path(const app_t *app) { return app->opts.env; }
const char *app_env_layout(const app_t *app) { return app->opts.env_layout; }
const app_camera_t *app_camera(const app_t *app) { return &app->camera; }
cam_t *app_cam(app_t *app) { return &app->cam; }

void app_observer(app_t *app, float dyaw, float dpitch, float zoom, app_camera_t *out) {
    cam_t cam = app->cam;
    cam.yaw += dyaw;
    cam.pitch = fminf(cam.pitch + dpitch, 80.0f);
    cam.distance *= zoom;
    int w, h;
    app_size(app, &w, &h);
    memset(out, 0, sizeof *out);
    cam_view(&cam, out->view);
    cam_proj(&cam, (float)w / (float)h, out->proj);
    glm_mat4_mul(out->proj, out->view, out->view_proj);
    glm_mat4_inv(out->view_proj, out->inv_view_proj);
    cam_eye(&cam, out->eye);
    out->znear = cam.znear, out->zfar = cam.zfar;
}
void app_set_scene(app_t *app, scene_t *scene) { app->scene = scene; }
scene_t *app_scene(const app_t *app) { return app->scene; }

const char *app_asset(const app_t *app, const char *name) {
    snprintf(((app_t *)app)->asset_path, SHD_PATH_MAX, "%s/assets/%s", app->world->root_dir, name);
    return app->asset_path;
}

bool app_shader(app_t *app, shd_t *shd, const char *vs, const char *fs, const char *defines) {
    return app_shader_gs(app, shd, vs, NULL, fs, defines);
}

bool app_shader_gs(app_t *app, shd_t *shd, const char *vs, const char *gs, const char *fs, const char *defines) {
    shd_desc_t d = {.vs = vs,
                    .gs = gs,
                    .fs = fs,
                    .defines = defines,
                    .dirs = {app->dirs_storage[0], app->dirs_storage[1], app->dirs_storage[2]}};
    bool ok = shd_create(shd, &d);
    if (ok && app->shader_count < APP_MAX_SHADERS) app->shaders[app->shader_count++] = shd;
    return ok;
}

const shd_t *app_variant(app_t *app, app_variants_t *vs, const char *defines_fmt, ...) {
    char defines[APP_VARIANT_DEFINES_MAX];
    va_list ap;
    va_start(ap, defines_fmt);
    int n = vsnprintf(defines, sizeof defines, defines_fmt, ap);
    va_end(ap);
    if (n < 0 || n >= (int)sizeof defines) {
        log_error("app_variant: %s: the defines are longer than %d characters", vs->fs, APP_VARIANT_DEFINES_MAX - 1);
        return NULL;
    }
    for (int i = 0; i < vs->count; i++)
        if (!strcmp(vs->v[i].defines, defines)) return vs->v[i].shd.id ? &vs->v[i].shd : NULL;
    if (vs->count == APP_VARIANTS_MAX) {
        if (!vs->full_said) log_error("app_variant: %s: more than %d variants asked for", vs->fs, APP_VARIANTS_MAX);
        vs->full_said = true; /* once, not every frame */
        return NULL;
    }
    struct app_variant_t *v = &vs->v[vs->count++];
    memcpy(v->defines, defines, (size_t)n + 1);
    shd_desc_t d = {.vs = vs->vs,
                    .gs = vs->gs,
                    .fs = vs->fs,
                    .defines = v->defines,
                    .dirs = {app->dirs_storage[0], app->dirs_storage[1], app->dirs_storage[2]}};
    bool ok = shd_create(&v->shd, &d);
    /* Registered even when it failed: the window lists its error, and the
     * hot reload retries it when one of its files changes. */
    if (app->shader_count < APP_MAX_SHADERS) app->shaders[app->shader_count++] = &v->shd;
    return ok ? &v->shd : NULL;
}

void app_variants_destroy(app_variants_t *vs) {
    for (int i = 0; i < vs->count; i++) shd_destroy(&vs->v[i].shd);
    vs->count = 0;
}

void app_shader_dirs(const app_t *app, const char *dirs[SHD_MAX_DIRS]) {
    for (int i = 0; i < SHD_MAX_DIRS; i++) dirs[i] = i < 3 ? app->dirs_storage[i] : NULL;
}

void app_bind_target(app_t *app) { ctx_bind_target(app->ctx); }

bool app_benching(const app_t *app) { return app->benching; }

bool app_baseline_begin(app_t *app) {
    if (app->benching) app_pass_begin(app, "baseline: lit, no shadows");
    return app->benching;
}

void app_baseline_end(app_t *app) {
    app_pass_end(app);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT); /* the real pass starts afresh */
}

void app_extra_pass_begin(app_t *app, const char *name) {
    app_pass_begin(app, name);
    if (app->benching && app->current_pass >= 0) app->pass_extra[app->current_pass] = true;
}

void app_pass_begin(app_t *app, const char *name) {
    if (!app->benching) return;
    glFinish();
    int i = 0;
    while (i < app->pass_count && strcmp(app->pass_names[i], name) != 0) i++;
    if (i == app->pass_count && i < APP_MAX_PASSES) {
        app->pass_names[i] = name;
        app->pass_samples[i] = calloc(APP_MAX_BENCH, sizeof(double));
        app->pass_count++;
    }
    app->current_pass = i < APP_MAX_PASSES ? i : -1;
    app->pass_start = app_clock_seconds();
}

void app_pass_end(app_t *app) {
    if (!app->benching || app->current_pass < 0) return;
    glFinish();
    if (app->sample_count < APP_MAX_BENCH && app->pass_samples[app->current_pass])
        app->pass_samples[app->current_pass][app->sample_count] += (app_clock_seconds() - app->pass_start) * 1000.0;
    app->current_pass = -1;
}

/* ---- rendering ---------------------------------------------------------- */

static void update_camera(app_t *app) {
    int w, h;
    ctx_size(app->ctx, &w, &h);
    app_camera_t *c = &app->camera;
    cam_view(&app->cam, c->view);
    cam_proj(&app->cam, (float)w / (float)(h > 0 ? h : 1), c->proj);
    glm_mat4_mul(c->proj, c->view, c->view_proj);
    glm_mat4_inv(c->view_proj, c->inv_view_proj);
    cam_eye(&app->cam, c->eye);
    c->znear = app->cam.znear > 0 ? app->cam.znear : 0.1f;
    c->zfar = app->cam.zfar > 0 ? app->cam.zfar : 100.0f;
}

void app_set_projection(app_t *app, const mat4 proj, float zfar) {
    app_camera_t *c = &app->camera;
    glm_mat4_copy((vec4 *)proj, c->proj);
    glm_mat4_mul(c->proj, c->view, c->view_proj);
    glm_mat4_inv(c->view_proj, c->inv_view_proj);
    c->zfar = zfar;
}

static void render_frame(app_t *app) {
    int w, h;
    ctx_size(app->ctx, &w, &h);
    app->time = app_clock_seconds() - app->start_time;
    if (app->world->update_world && app->scene) app->world->update_world(app, app->scene);
    update_camera(app);
    ctx_bind_target(app->ctx);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    dbg_begin(app->dbg, w, h);
    app->lab->frame(app);
    ctx_bind_target(app->ctx);
}

void app_progress(void *user, const char *label, float done) {
    app_t *app = user;
    if (!app || !app_is_window(app)) return;
    int w, h;
    ctx_size(app->ctx, &w, &h);
    ctx_bind_target(app->ctx);
    glClearColor(0.06f, 0.06f, 0.08f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    dbg_begin(app->dbg, w, h);
    dbg_rect_t bar = {w / 4, h / 2, w / 2, 18};
    char text[160];
    snprintf(text, sizeof text, "%s: %d%%", label ? label : "working", (int)(100.0f * done + 0.5f));
    dbg_text(app->dbg, bar.x, bar.y - 30, 1.6f, (vec3){1, 1, 1}, text);
    dbg_fill(app->dbg, bar, (vec4){0.2f, 0.2f, 0.25f, 1.0f});
    dbg_fill(app->dbg, (dbg_rect_t){bar.x, bar.y, (int)((float)bar.w * done), bar.h}, (vec4){0.35f, 0.7f, 1.0f, 1.0f});
    ctx_swap_and_poll(app->ctx);
}

bool app_render(app_t *app, int view, img_t *out) {
    if (!app->lab) {
        log_error("app_render: a world-only app draws nothing (open the lab with app_open)");
        return false;
    }
    if (view < 0 || view >= app->world->view_count) {
        log_error("app_render: view %d does not exist (the lab has %d)", view, app->world->view_count);
        return false;
    }
    app->view = view;
    render_frame(app);
    return gl_check("rendering a frame") && (!out || ctx_read_rgba(app->ctx, out));
}

bool app_read_color(app_t *app, img_t *out) { return ctx_read_rgba(app->ctx, out); }

bool app_read_depth(app_t *app, img_t *out) {
    int w, h;
    ctx_size(app->ctx, &w, &h);
    if (!img_alloc(out, w, h, 1)) return false;
    float *tmp = malloc(sizeof(float) * (size_t)w * (size_t)h);
    if (!tmp) return false;
    ctx_bind_target(app->ctx);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, tmp);
    for (int y = 0; y < h; y++)
        memcpy(out->data + (size_t)y * (size_t)w, tmp + (size_t)(h - 1 - y) * (size_t)w, sizeof(float) * (size_t)w);
    free(tmp);
    return gl_check("reading the depth buffer");
}

bool app_read_stencil(app_t *app, img_t *out) {
    int w, h;
    ctx_size(app->ctx, &w, &h);
    if (!img_alloc(out, w, h, 1)) return false;
    unsigned char *tmp = malloc((size_t)w * (size_t)h);
    if (!tmp) return false;
    ctx_bind_target(app->ctx);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, tmp);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    for (int y = 0; y < h; y++) /* GL's rows run bottom-up */
        for (int x = 0; x < w; x++)
            out->data[(size_t)y * (size_t)w + (size_t)x] = tmp[(size_t)(h - 1 - y) * (size_t)w + (size_t)x];
    free(tmp);
    return gl_check("reading the stencil buffer");
}

/* ---- headless ----------------------------------------------------------- */

static bool make_dirs(const char *path) {
    char tmp[SHD_PATH_MAX];
    snprintf(tmp, sizeof tmp, "%s", path);
    for (char *p = tmp + 1; *p; p++)
        if (*p == '/') {
            *p = '\0';
            mkdir(tmp, 0755);
            *p = '/';
        }
    if (mkdir(tmp, 0755) != 0 && errno != EEXIST) {
        log_error("--out %s: cannot create the directory (%s)", path, strerror(errno));
        return false;
    }
    return true;
}

static int compare_double(const void *a, const void *b);

const char *app_out_dir(app_t *app) {
    if (!app->out_dir[0]) {
        snprintf(app->out_dir, sizeof app->out_dir, "%s", app->opts.out_dir ? app->opts.out_dir : "");
        if (!app->out_dir[0]) snprintf(app->out_dir, sizeof app->out_dir, "out/%s", app->world->name);
        make_dirs(app->out_dir);
    }
    return app->out_dir;
}

double app_time_view(app_t *app, int view, int frames) {
    double samples[256];
    if (frames > 256) frames = 256;
    app_render(app, view, NULL); /* warm-up */
    for (int i = 0; i < frames; i++) {
        glFinish();
        double t0 = app_clock_seconds();
        app_render(app, view, NULL);
        glFinish();
        samples[i] = (app_clock_seconds() - t0) * 1000.0;
    }
    qsort(samples, (size_t)frames, sizeof(double), compare_double);
    return samples[frames / 2];
}

static int run_headless(app_t *app) {
    const lab_world_t *lab = app->world;
    char out_dir[SHD_PATH_MAX];
    snprintf(out_dir, sizeof out_dir, "%s", app->opts.out_dir ? app->opts.out_dir : "");
    if (!out_dir[0]) snprintf(out_dir, sizeof out_dir, "out/%s", lab->name);
    if (!make_dirs(out_dir)) return 1;
    bool all = !app->opts.view || !strcmp(app->opts.view, "all");
    int first = all ? 0 : app->view, last = all ? lab->view_count - 1 : app->view;
    img_t images[32] = {0};
    const char *labels[32];
    int n = 0;
    bool ok = true;
    for (int v = first; v <= last && n < 32; v++) {
        char path[SHD_PATH_MAX + 64];
        snprintf(path, sizeof path, "%s/%s.png", out_dir, lab->views[v].name);
        if (!app_render(app, v, &images[n]) || !img_write(&images[n], path)) {
            ok = false;
            break;
        }
        labels[n] = lab->views[v].name;
        printf("wrote %s\n", path);
        n++;
    }
    if (ok && all && n > 1) {
        img_t sheet = {0};
        char path[SHD_PATH_MAX + 64];
        snprintf(path, sizeof path, "%s/contact_sheet.png", out_dir);
        ok = dbg_contact_sheet(images, labels, n, n <= 4 ? 2 : 3, &sheet) && img_write(&sheet, path);
        if (ok) printf("wrote %s\n", path);
        img_free(&sheet);
    }
    for (int i = 0; i < n; i++) img_free(&images[i]);
    return ok ? 0 : 1;
}

static int compare_double(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static int run_bench(app_t *app) {
    int frames = app->opts.bench < APP_MAX_BENCH ? app->opts.bench : APP_MAX_BENCH;
    app_render(app, app->view, NULL); /* warm-up: shader compilation, first uploads */
    app->benching = true;
    double *totals = calloc((size_t)frames, sizeof(double));
    for (int f = 0; f < frames; f++) {
        app->sample_count = f;
        double t0 = app_clock_seconds();
        app_render(app, app->view, NULL);
        glFinish();
        totals[f] = (app_clock_seconds() - t0) * 1000.0;
    }
    app->benching = false;
    int w, h;
    ctx_size(app->ctx, &w, &h);
    printf("bench %s: view %s, %dx%d, %d frames, %s\n", app->world->name, app_view_name(app), w, h, frames,
           (const char *)glGetString(GL_RENDERER));
    /* The frame a student sees is the frame without the baseline pass,
     * which only --bench draws: per frame, before the medians are taken. */
    double *net = calloc((size_t)frames, sizeof(double)), *empty = calloc((size_t)frames, sizeof(double));
    if (!net || !empty) {
        free(totals), free(net), free(empty);
        log_error("--bench: no memory for %d frames' timings", frames);
        return 1;
    }
    for (int p = 0; p < app->pass_count; p++)
        if (!strncmp(app->pass_names[p], "baseline", 8) || app->pass_extra[p])
            for (int f = 0; f < frames; f++) net[f] -= app->pass_samples[p][f];
    for (int f = 0; f < frames; f++) net[f] += totals[f];
    qsort(net, (size_t)frames, sizeof(double), compare_double);
    /* The least any pass costs at this size: the target cleared, then the
     * wait for the rasteriser (what app_pass_end's glFinish adds). */
    app_bind_target(app);
    for (int f = 0; f < frames; f++) {
        glFinish();
        double t0 = app_clock_seconds();
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glFinish();
        empty[f] = (app_clock_seconds() - t0) * 1000.0;
    }
    qsort(empty, (size_t)frames, sizeof(double), compare_double);
    qsort(totals, (size_t)frames, sizeof(double), compare_double);
    double frame_ms = totals[frames / 2], net_ms = net[frames / 2], baseline = 0.0;
    double medians[APP_MAX_PASSES];
    for (int p = 0; p < app->pass_count; p++) {
        qsort(app->pass_samples[p], (size_t)frames, sizeof(double), compare_double);
        medians[p] = app->pass_samples[p][frames / 2];
        if (!strncmp(app->pass_names[p], "baseline", 8)) baseline = medians[p];
    }
    /* Ratios against the lab's plain-lit baseline pass (the scene drawn
     * once, lit, without shadows), so numbers compare across machines. */
    int name_width = 32; /* the widest pass name sets the column */
    for (int p = 0; p < app->pass_count; p++)
        if ((int)strlen(app->pass_names[p]) > name_width) name_width = (int)strlen(app->pass_names[p]);
    printf("  %-*s %10s %8s %10s\n", name_width, "pass", "median ms", "share", "x baseline");
    for (int p = 0; p < app->pass_count; p++) {
        printf("  %-*s %10.3f %7.1f%%", name_width, app->pass_names[p], medians[p], 100.0 * medians[p] / frame_ms);
        if (baseline > 0.0) printf(" %10.2f", medians[p] / baseline);
        printf("%s\n", app->pass_extra[p] ? "   (only while benchmarking)" : "");
    }
    printf("  %-*s %10.3f %8s", name_width, "frame, with the baseline", frame_ms, "");
    if (baseline > 0.0) printf(" %10.2f", frame_ms / baseline);
    printf("\n");
    printf("  %-*s %10.3f %8s", name_width, "frame as shown", net_ms, "");
    if (baseline > 0.0) printf(" %10.2f", net_ms / baseline);
    printf("   %.1f fps\n", net_ms > 0.0 ? 1000.0 / net_ms : 0.0);
    printf("  %-*s %10.3f\n", name_width, "empty pass: clear and wait", empty[frames / 2]);
    free(totals);
    free(net);
    free(empty);
    return 0;
}

/* ---- window ------------------------------------------------------------- */

static void scroll_cb(GLFWwindow *w, double dx, double dy) {
    (void)dx;
    app_t *app = glfwGetWindowUserPointer(w);
    app->input.scroll += (float)dy;
}

static void key_cb(GLFWwindow *w, int key, int scancode, int action, int mods) {
    (void)scancode;
    (void)mods;
    app_t *app = glfwGetWindowUserPointer(w);
    if (action == GLFW_PRESS && key >= 0 && key <= GLFW_KEY_LAST) app->input.pressed[key] = true;
}

static bool pressed(app_t *app, int key) {
    bool was = app->input.pressed[key];
    app->input.pressed[key] = false;
    return was && !ui_wants_keyboard();
}

static void screenshot(app_t *app) {
    char dir[SHD_PATH_MAX], path[SHD_PATH_MAX + 96];
    snprintf(dir, sizeof dir, "%s", app->opts.out_dir ? app->opts.out_dir : "");
    if (!dir[0]) snprintf(dir, sizeof dir, "out/%s", app->world->name);
    img_t img = {0};
    if (make_dirs(dir) && ctx_read_rgba(app->ctx, &img)) {
        /* The next free number: earlier screenshots are never overwritten. */
        struct stat st;
        do snprintf(path, sizeof path, "%s/screenshot_%s_%03d.png", dir, app_view_name(app), app->screenshot_count++);
        while (stat(path, &st) == 0 && app->screenshot_count < 10000);
        if (img_write(&img, path)) {
            log_info("saved %s", path);
            snprintf(app->status, sizeof app->status, "saved %s", path);
        }
    }
    img_free(&img);
}

/* Loads the reference of the current view, preset and parameters for R/D
 * (see app_reference_name), if there is one. */
static bool load_reference(app_t *app) {
    char key[512], path[SHD_PATH_MAX + 512];
    app_reference_name(app, app->view, key, sizeof key);
    if (!strcmp(key, app->reference_key)) return app->reference_found;
    snprintf(app->reference_key, sizeof app->reference_key, "%s", key);
    tex_destroy(&app->reference);
    app->reference_found = false;
    snprintf(path, sizeof path, "%s/tests/golden/%s/%s.png", app->world->root_dir, app->world->name, key);
    FILE *f = fopen(path, "rb");
    if (!f) return false;
    fclose(f);
    img_t img = {0};
    app->reference_found =
        img_read(&img, path) &&
        tex_create(&app->reference, &(tex_desc_t){.width = img.width, .height = img.height, .image = &img});
    img_free(&img);
    return app->reference_found;
}

/* R: the reference instead of the frame; D: their difference (x4). */
static void draw_reference(app_t *app) {
    int w, h;
    ctx_size(app->ctx, &w, &h);
    const vec3 warn = {1.0f, 0.6f, 0.4f};
    if (app->camera_moved) {
        dbg_text(app->dbg, 20, h - 40, 1.5f, warn, "references are at the camera presets: press C to return to one");
        return;
    }
    if (!load_reference(app)) {
        char text[700];
        snprintf(text, sizeof text,
                 "no reference image %s.png\n(references exist for the presets at default "
                 "parameters, and a few variants)",
                 app->reference_key);
        dbg_text(app->dbg, 20, h - 50, 1.5f, warn, text);
        return;
    }
    if (app->reference_mode == 1) {
        dbg_draw_texture(app->dbg, &app->reference, NULL);
        dbg_text(app->dbg, 20, h - 40, 1.5f, (vec3){1, 1, 1}, "reference (R)");
        return;
    }
    if (app->frame_copy.width != w || app->frame_copy.height != h) {
        tex_destroy(&app->frame_copy);
        tex_create(&app->frame_copy, &(tex_desc_t){.width = w, .height = h});
    }
    tex_bind(&app->frame_copy, 0);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, w, h);
    dbg_draw_difference(app->dbg, &app->frame_copy, &app->reference, 4.0f, (dbg_rect_t){0});
    dbg_text(app->dbg, 20, h - 40, 1.5f, (vec3){1, 1, 1}, "difference to the reference x4 (D): black = equal");
}

/* The help overlay: every view, parameter (with its key and help) and
 * common key, wrapped and split into columns to fit the window. */
static void draw_help(app_t *app) {
    const lab_world_t *lab = app->world;
    enum { LINES = 3 * 64 + 16, LINE = 320 };
    static char text[LINES][LINE];
    const char *lines[LINES];
    int n = 0;
#define HELP_LINE(...)                                                                                                 \
    do {                                                                                                               \
        if (n < LINES) snprintf(text[n], LINE, __VA_ARGS__), lines[n] = text[n], n++;                                  \
    } while (0)
    HELP_LINE("%s", lab->title);
    HELP_LINE("%s", "");
    HELP_LINE("views (keys):");
    for (int i = 0; i < lab->view_count; i++) HELP_LINE(" %d  %s: %s", i + 1, lab->views[i].name, lab->views[i].help);
    HELP_LINE("%s", "");
    HELP_LINE("parameters (panel, --set):");
    for (int i = 0; i < lab->param_count; i++) {
        char key[16] = "";
        if (lab->params[i].key) snprintf(key, sizeof key, " [%c]", lab->params[i].key);
        HELP_LINE(" %s%s: %s", lab->params[i].name, key, lab->params[i].help ? lab->params[i].help : "");
    }
    HELP_LINE("%s", "");
    HELP_LINE(" H help  P screenshot  C next camera  R reference  D difference  Esc quit");
    HELP_LINE(" mouse drag: orbit  scroll: zoom");
#undef HELP_LINE
    int w, h;
    app_size(app, &w, &h);
    dbg_text_block(app->dbg, lines, n, (dbg_rect_t){12, 12, w - 24, h - 24}, 1.3f, (vec3){1, 1, 1});
}

static void handle_keys(app_t *app, GLFWwindow *w) {
    const lab_world_t *lab = app->world;
    for (int i = 0; i < lab->view_count && i < 9; i++)
        if (pressed(app, GLFW_KEY_1 + i)) app->view = i;
    if (pressed(app, GLFW_KEY_H)) app->show_help = !app->show_help;
    if (pressed(app, GLFW_KEY_P)) screenshot(app);
    if (pressed(app, GLFW_KEY_R)) app->reference_mode = app->reference_mode == 1 ? 0 : 1;
    if (pressed(app, GLFW_KEY_D)) app->reference_mode = app->reference_mode == 2 ? 0 : 2;
    if (pressed(app, GLFW_KEY_C) && lab->preset_count)
        app_set_camera(app, lab->presets[(app->preset + 1) % lab->preset_count].name);
    if (pressed(app, GLFW_KEY_ESCAPE)) glfwSetWindowShouldClose(w, GLFW_TRUE);
    for (int i = 0; i < app->params.count; i++) {
        const par_def_t *d = &app->params.defs[i];
        if (!d->key || d->key > GLFW_KEY_LAST || !pressed(app, d->key)) continue;
        float v[3] = {app->params.values[i][0], 0, 0};
        int items = 0;
        while (items < PAR_MAX_ITEMS && d->items[items]) items++;
        v[0] = d->type == PAR_BOOL ? 1.0f - v[0] : d->type == PAR_ENUM ? (float)(((int)v[0] + 1) % items) : v[0];
        par_set_value(&app->params, i, v);
    }
    double x, y;
    glfwGetCursorPos(w, &x, &y);
    if (glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS && !ui_wants_mouse() &&
        (x != app->input.mouse_x || y != app->input.mouse_y)) {
        app->camera_moved = true;
        cam_orbit(&app->cam, (float)(app->input.mouse_x - x) * 0.3f, (float)(y - app->input.mouse_y) * 0.3f);
    }
    app->input.mouse_x = x;
    app->input.mouse_y = y;
    if (app->input.scroll != 0.0f && !ui_wants_mouse()) {
        app->camera_moved = true;
        cam_zoom(&app->cam, powf(0.9f, app->input.scroll));
    }
    app->input.scroll = 0.0f;
}

static void draw_panel(app_t *app) {
    const lab_world_t *lab = app->world;
    ui_panel_begin(lab->title);
    const char *views[32], *presets[32];
    for (int i = 0; i < lab->view_count && i < 32; i++) views[i] = lab->views[i].name;
    for (int i = 0; i < lab->preset_count && i < 32; i++) presets[i] = lab->presets[i].name;
    ui_choice("view", views, lab->view_count < 32 ? lab->view_count : 32, &app->view);
    ui_text("%s", lab->views[app->view].help ? lab->views[app->view].help : "");
    if (lab->preset_count > 0) {
        int p = app->preset;
        if (ui_choice("camera", presets, lab->preset_count < 32 ? lab->preset_count : 32, &p))
            app_set_camera(app, presets[p]);
    }
    ui_separator();
    ui_params(&app->params);
    ui_separator();
    if (app->lab->ui) app->lab->ui(app);
    for (int i = 0; i < app->shader_count; i++)
        if (app->shaders[i]->error[0]) ui_error_text(app->shaders[i]->error);
    if (app->status[0]) ui_text("%s", app->status);
    ui_text("H: keys and help");
    ui_panel_end();
}

static int run_window(app_t *app) {
    GLFWwindow *w = ctx_glfw_window(app->ctx);
    glfwSetWindowUserPointer(w, app);
    glfwSetScrollCallback(w, scroll_cb); /* before ImGui, which chains to them */
    glfwSetKeyCallback(w, key_cb);
    if (!ui_init(w)) {
        log_error("the ImGui interface could not start");
        return 1;
    }
    glfwGetCursorPos(w, &app->input.mouse_x, &app->input.mouse_y);
    int frame = 0;
    while (!ctx_should_close(app->ctx)) {
        for (int i = 0; i < app->shader_count; i++)
            if (shd_reload(app->shaders[i]))
                log_info("reloaded %s + %s", app->shaders[i]->desc.vs, app->shaders[i]->desc.fs);
        handle_keys(app, w);
        app->view = app->view < app->world->view_count ? app->view : 0;
        render_frame(app);
        if (app->reference_mode) draw_reference(app);
        if (app->show_help) draw_help(app);
        ui_frame_begin();
        if (!app->show_help) draw_panel(app); /* the help takes the whole window */
        ui_frame_end();
        ctx_swap_and_poll(app->ctx);
        if (app->opts.frames && ++frame >= app->opts.frames) break;
    }
    ui_shutdown();
    return 0;
}

static int run_report(app_t *app) {
    if (!app->lab->report) {
        log_error("--report: lab %s has no measurements to report", app->world->name);
        return 2;
    }
    FILE *f = fopen(app->opts.report, "w");
    if (!f) {
        log_error("--report %s: cannot write the file (%s)", app->opts.report, strerror(errno));
        return 1;
    }
    app->lab->report(app, f);
    fclose(f);
    printf("wrote %s\n", app->opts.report);
    return 0;
}

int app_main(const lab_def_t *lab, int argc, char **argv) {
    app_opts_t opts;
    if (!app_parse_args(&opts, argc, argv)) return 2;
    if (opts.help) {
        app_print_help(lab->world);
        return 0;
    }
    if (opts.list) {
        app_print_list(lab->world);
        return 0;
    }
    if (opts.solution && !lab->variant->is_solution) {
        log_error("--solution: this is the student build of %s; run `./lab run %.2s --solution` for the reference",
                  lab->world->name, lab->world->name);
        return 2;
    }
    app_t *app = app_open(lab, &opts);
    if (!app) return 1;
    int rc;
    if (opts.report)
        rc = run_report(app);
    else if (opts.bench)
        rc = run_bench(app);
    else if (app_is_window(app))
        rc = run_window(app);
    else
        rc = run_headless(app);
    app_close(app);
    return rc;
}
