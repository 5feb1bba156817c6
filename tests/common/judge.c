/* judge — see judge.h. */
#define _GNU_SOURCE
#include "judge.h"

#include <errno.h>
#include <fcntl.h>
#include <ftw.h>
#include <libgen.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <criterion/criterion.h>

#include "glstate.h"
#include "sandbox.h"
#include "shadelab/gl.h"
#include "shadelab/log.h"
#include "shadelab/shadow.h"

#define DATA_LIMIT   ((size_t)512 << 20) /* images of a few views */
#define OUTPUT_LIMIT ((size_t)64 << 10)  /* what the producer printed, for messages */
#define TAIL_LINES   12

/* The judge holds verdicts: nothing of the same user may trace it or read
 * its memory (a producer without a user of its own, grading as oneself). */
__attribute__((constructor)) static void not_traceable(void) { prctl(PR_SET_DUMPABLE, 0); }

/* ---- the time budget of a lab's producers -----------------------------------------
 * A file shared by the lab's tests (SHADELAB_BUDGET_FILE) holds the seconds
 * its producers spent timing out and the most CPU time a producer that
 * finished needed. Once the time-outs reach the budget, every further
 * producer gets three times what the slowest finished one needed (between
 * 0.5 and 1 s): code that works still fits, a loop everywhere ends fast. */

typedef struct budget_t {
    double spent, slowest;
    bool present;
} budget_t;

static double budget_total(void) {
    const char *s = getenv("SHADELAB_BUDGET_SECONDS");
    double v = s ? atof(s) : 0.0;
    return v > 0.0 ? v : 4.0;
}

/* Reads the budget, adding a time-out's seconds or a finished run's CPU. */
static budget_t budget_update(double timed_out, double finished_cpu) {
    budget_t b = {0};
    const char *path = getenv("SHADELAB_BUDGET_FILE");
    if (!path || !*path) return b;
    int fd = open(path, O_RDWR | O_CREAT | O_CLOEXEC, 0600);
    if (fd < 0) return b;
    flock(fd, LOCK_EX);
    char buf[128] = "";
    ssize_t k = pread(fd, buf, sizeof buf - 1, 0);
    if (k > 0) sscanf(buf, "%lf %lf", &b.spent, &b.slowest);
    b.present = true;
    if (timed_out > 0.0 || finished_cpu > b.slowest) {
        b.spent += timed_out > 0.0 ? timed_out : 0.0;
        if (finished_cpu > b.slowest) b.slowest = finished_cpu;
        int n = snprintf(buf, sizeof buf, "%.3f %.3f\n", b.spent, b.slowest);
        if (ftruncate(fd, 0) != 0 || pwrite(fd, buf, (size_t)n, 0) != n) {
        }
    }
    flock(fd, LOCK_UN);
    close(fd);
    return b;
}

/* The CPU limit of the next producer, and whether it is cut short. */
static double budget_limit(double wanted, int elements, bool *squeezed) {
    budget_t b = budget_update(0.0, 0.0);
    *squeezed = b.present && b.spent >= budget_total();
    if (!*squeezed) return wanted;
    double limit = 3.0 * b.slowest;
    return elements * (limit < 0.5 ? 0.5 : limit > 1.0 ? 1.0 : limit);
}

/* ---- messages --------------------------------------------------------------------- */

/* The last lines the producer printed, each behind "  | " (so that none of
 * it can pass for a line of the grader's), control characters dropped. */
static void output_tail(const sandbox_result_t *r, char *out, size_t size) {
    out[0] = '\0';
    if (!r->output || !r->output_size) return;
    const char *s = r->output, *p = s + r->output_size;
    while (p > s && (p[-1] == '\n' || p[-1] == '\r')) p--;
    const char *end = p;
    for (int lines = 0; p > s; p--)
        if (p[-1] == '\n' && ++lines == TAIL_LINES) break;
    if (end - p > 1500) p = end - 1500;
    size_t used = (size_t)snprintf(out, size, "\nwhat it printed last:\n  | ");
    for (; p < end && used + 8 < size; p++) {
        unsigned char c = (unsigned char)*p;
        if (c == '\n')
            used += (size_t)snprintf(out + used, size - used, "\n  | ");
        else if (c >= 0x20 && c != 0x7f)
            out[used++] = (char)c, out[used] = '\0';
    }
}

static int remove_entry(const char *path, const struct stat *st, int flag, struct FTW *ftw) {
    (void)st, (void)ftw;
    if (flag == FTW_DP)
        rmdir(path);
    else
        unlink(path);
    return 0;
}

/* The producer's working directory, whatever it left there (symlinks are
 * removed, not followed). */
static void remove_tree(const char *dir) { nftw(dir, remove_entry, 16, FTW_DEPTH | FTW_PHYS); }

/* ---- asking the producer ---------------------------------------------------------- */

/* Says why in e and yields false. */
static bool fail(judge_error_t *e, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static bool fail(judge_error_t *e, const char *fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(e->text, sizeof e->text, fmt, ap);
    va_end(ap);
    return false;
}
#define FAIL(...) fail(e, __VA_ARGS__)

/* One run of the producer for `elements` requests (1, or a series'). */
static bool produce_run(const char *case_name, const wire_t *inputs, double cpu, int elements, wire_t *out,
                        judge_error_t *e) {
    memset(out, 0, sizeof *out);
    const char *producer = getenv("SHADELAB_PRODUCER");
    if (!producer || *producer != '/')
        return FAIL("SHADELAB_PRODUCER must name the lab's producer program by its absolute path (./lab grade "
                    "sets it)");
    const char *root = getenv("SHADELAB_PRODUCER_ROOT");
    if (!root || !*root) root = lab_world.root_dir;

    /* Once the lab's producers have spent their budget on time-outs, the
     * rest get a second of CPU: enough for code that works, little for a
     * loop. */
    bool squeezed;
    double limit = budget_limit(cpu, elements, &squeezed);

    wire_t none = {0};
    char *input = NULL;
    size_t input_size = 0;
    if (!wire_encode(inputs ? inputs : &none, &input, &input_size)) return FAIL("cannot encode the producer's inputs");
    char work[512];
    const char *tmp = getenv("TMPDIR");
    snprintf(work, sizeof work, "%s/shadelab-producer-XXXXXX", tmp && *tmp == '/' ? tmp : "/tmp");
    if (!mkdtemp(work))
        return free(input), FAIL("cannot create a working directory for the producer: %s", strerror(errno));

    char producer_dir[1024];
    snprintf(producer_dir, sizeof producer_dir, "%s", producer);
    dirname(producer_dir);
    const char *reads[] = {root, producer_dir, img_module_path(), NULL};
    char home[600], tmpdir[600], plugin[1100], cache[600];
    snprintf(home, sizeof home, "HOME=%s", work);
    snprintf(tmpdir, sizeof tmpdir, "TMPDIR=%s", work);
    /* The shader cache the grader gives the lab's producers (none when run
     * by hand: then each run compiles its shaders). */
    const char *shared_cache = getenv("SHADELAB_PRODUCER_CACHE");
    if (shared_cache && *shared_cache != '/') shared_cache = NULL;
    snprintf(cache, sizeof cache, "XDG_CACHE_HOME=%s", work);
    snprintf(plugin, sizeof plugin, "SHADELAB_IMAGE_PLUGIN=%s", img_module_path());
    const char *env[16] = {"PATH=/usr/bin:/bin",
                           home,
                           tmpdir,
                           cache,
                           plugin,
                           "LC_ALL=C",
                           shared_cache ? "MESA_SHADER_CACHE_DISABLE=false" : "MESA_SHADER_CACHE_DISABLE=true"};
    int ne = 7;
    /* The renderer's own settings pass through, so that producer and judge draw alike. */
    static const char *const pass[] = {"LP_NUM_THREADS", "GALLIUM_DRIVER", "LIBGL_ALWAYS_SOFTWARE", "SHADELAB_DEBUG",
                                       NULL};
    static char kept[8][512];
    for (int i = 0; pass[i] && ne < 15; i++)
        if (getenv(pass[i])) snprintf(kept[i], sizeof kept[i], "%s=%s", pass[i], getenv(pass[i])), env[ne++] = kept[i];
    env[ne] = NULL;

    const char *argv[] = {producer, case_name, NULL};
    sandbox_desc_t d = {.argv = argv,
                        .env = env,
                        .workdir = work,
                        .read_paths = reads,
                        .cache_dir = shared_cache,
                        .cpu_seconds = limit,
                        .wall_seconds = squeezed ? 4.0 : 2.0 * limit + 4.0,
                        .processes = 64,
                        .input = input,
                        .input_size = input_size,
                        .output_limit = OUTPUT_LIMIT,
                        .data_limit = DATA_LIMIT};
    sandbox_result_t r;
    bool ran = sandbox_run(&d, &r);
    free(input);
    remove_tree(work);
    /* Time-outs are charged to the lab's budget: CPU time for a loop, wall
     * time for a wait. */
    bool timed_out = r.end == SANDBOX_CPU_LIMIT || r.end == SANDBOX_WALL_LIMIT;
    budget_update(r.end == SANDBOX_CPU_LIMIT    ? r.cpu_seconds
                  : r.end == SANDBOX_WALL_LIMIT ? r.wall_seconds
                                                : 0.0,
                  timed_out ? 0.0 : r.cpu_seconds / elements); /* per request: a series counts as its elements */
    /* What each producer costs, for calibrating limits (SHADELAB_PRODUCER_LOG). */
    const char *log = getenv("SHADELAB_PRODUCER_LOG");
    FILE *lf = log && *log ? fopen(log, "a") : NULL;
    if (lf)
        fprintf(lf, "%s %s cpu %.3f wall %.3f limit %.3f %s\n", lab_world.name, case_name, r.cpu_seconds,
                r.wall_seconds, limit, timed_out ? "timed-out" : "finished"),
            fclose(lf);
    if (!ran) return FAIL("the grader could not run the lab's process: %s", r.error);

    char why[256] = "", tail[2200], how[700];
    output_tail(&r, tail, sizeof tail);
    sandbox_describe_end(&r, &d, how, sizeof how);
    bool decoded = r.data_size == 0 || wire_decode(r.data, r.data_size, out, why, sizeof why);
    const wire_rec_t *error = wire_find(out, "error");
    bool ok = false;
    if (error && error->type == WIRE_ERROR)
        FAIL("%s%s", (const char *)error->data, tail);
    else if (!decoded)
        FAIL("the lab's process (%s) sent results the grader cannot read: %s%s", case_name, why, tail);
    else if (wire_ended(out))
        ok = true;
    else if (r.end == SANDBOX_EXITED && r.code == 0)
        FAIL("the lab's process (%s) exited before it produced its results, with status 0: does your code call "
             "exit()?%s",
             case_name, tail);
    else if ((r.end == SANDBOX_CPU_LIMIT || r.end == SANDBOX_WALL_LIMIT) && squeezed)
        FAIL("the lab's process (%s) %s — it had less time than usual, because earlier runs of this lab timed out "
             "and used up the %g s the lab has for time-outs: look for an endless loop in your code%s",
             case_name, how, budget_total(), tail);
    else
        FAIL("the lab's process (%s) %s before it produced its results%s%s", case_name, how,
             r.end == SANDBOX_SIGNALED ? " — a crash in your code? (run the lab itself to see where)" : "", tail);
    sandbox_result_free(&r);
    /* Paths in messages as the student knows them: labs/NN_topic/..., not
     * the staging tree's. */
    char prefix[1100];
    snprintf(prefix, sizeof prefix, "%s/", root);
    for (char *p; (p = strstr(e->text, prefix));) memmove(p, p + strlen(prefix), strlen(p + strlen(prefix)) + 1);
    return ok;
}

bool judge_produce_(const char *case_name, const wire_t *inputs, double cpu, wire_t *out, judge_error_t *e) {
    return produce_run(case_name, inputs, cpu, 1, out, e);
}

bool judge_produce_series_(const char *case_name, const wire_t *inputs, int count, double cpu_each, wire_t *outs,
                           judge_error_t *e) {
    if (count < 1 || count > WIRE_SERIES_MAX) return FAIL("a series of %d requests (1 to %d)", count, WIRE_SERIES_MAX);
    for (int k = 0; k < count; k++) memset(&outs[k], 0, sizeof outs[k]);
    wire_t all = {0}, out = {0};
    bool ok = wire_add(&all, "series", WIRE_BYTES, &count, sizeof count);
    for (int k = 0; k < count && ok; k++)
        for (int i = 0; i < inputs[k].count && ok; i++) {
            const wire_rec_t *r = &inputs[k].recs[i];
            char name[WIRE_NAME_MAX + 16];
            snprintf(name, sizeof name, "%d:%s", k, r->name);
            ok = wire_add(&all, name, r->type, r->data, r->size);
        }
    if (!ok) return wire_free(&all), FAIL("cannot assemble the series' inputs");
    ok = produce_run(case_name, &all, cpu_each * count, count, &out, e);
    wire_free(&all);
    if (!ok) return wire_free(&out), false; /* the message is the run's */
    /* Each result to its element by its prefix; the end marker to all. */
    for (int i = 0; i < out.count && ok; i++) {
        const wire_rec_t *r = &out.recs[i];
        char *colon;
        long k = strtol(r->name, &colon, 10);
        if (r->type == WIRE_END) {
            for (int j = 0; j < count && ok; j++) ok = wire_add(&outs[j], r->name, r->type, r->data, r->size);
        } else if (colon != r->name && *colon == ':' && k >= 0 && k < count)
            ok = wire_add(&outs[k], colon + 1, r->type, r->data, r->size);
    }
    wire_free(&out);
    if (!ok) {
        for (int k = 0; k < count; k++) wire_free(&outs[k]);
        FAIL("no memory for the series' results");
    }
    return ok;
}

static const wire_rec_t *find(const wire_t *out, const char *name, judge_error_t *e) {
    const wire_rec_t *r = wire_find(out, name);
    if (!r) {
        char names[512] = "";
        for (int i = 0; i < out->count; i++) {
            size_t used = strlen(names);
            snprintf(names + used, sizeof names - used, "%s%s", used ? ", " : "", out->recs[i].name);
        }
        FAIL("the lab's process did not send \"%s\" (it sent: %s)", name, names[0] ? names : "nothing");
    }
    return r;
}

bool judge_get_(const wire_t *out, const char *name, void *dst, size_t size, judge_error_t *e) {
    const wire_rec_t *r = find(out, name, e);
    if (!r) return false;
    if (r->size != size) return FAIL("the lab's process sent \"%s\" with %zu bytes, %zu expected", name, r->size, size);
    memcpy(dst, r->data, size);
    return true;
}

bool judge_get_array_(const wire_t *out, const char *name, size_t elem, const void **ptr, int *count,
                      judge_error_t *e) {
    const wire_rec_t *r = find(out, name, e);
    if (!r) return false;
    if (r->size % elem)
        return FAIL("the lab's process sent \"%s\" with %zu bytes, not a whole number of %zu-byte elements", name,
                    r->size, elem);
    *count = (int)(r->size / elem);
    *ptr = r->data;
    return true;
}

const char *judge_get_text(const wire_t *out, const char *name) {
    const wire_rec_t *r = wire_find(out, name);
    return r && r->type == WIRE_TEXT ? r->data : "";
}

bool judge_get_image_(const wire_t *out, const char *name, int width, int height, img_t *img, judge_error_t *e) {
    char why[256];
    const wire_rec_t *r = find(out, name, e);
    if (!r) return false;
    if (!wire_image(r, img, why, sizeof why)) return FAIL("the lab's process sent a bad image: %s", why);
    if (width && (img->width != width || img->height != height)) {
        FAIL("the lab's process sent \"%s\" at %dx%d, %dx%d expected", name, img->width, img->height, width, height);
        img_free(img);
        return false;
    }
    return true;
}

/* ---- the lab ------------------------------------------------------------------------ */

app_t *judge_open(int width, int height, const char *camera, const char *const *sets) {
    app_opts_t o = {.width = width, .height = height, .camera = camera, .quiet = true};
    for (int i = 0; sets && sets[i]; i++) o.sets[o.set_count++] = sets[i];
    app_t *app = app_open_world(&lab_world, &o);
    cr_assert(app, "the lab's world did not open: %s", log_last_error());
    return app;
}

void judge_lab_request(const app_t *app, wire_t *in) {
    int w, h;
    app_size(app, &w, &h);
    wire_add(in, "lab.width", WIRE_BYTES, &w, sizeof w);
    wire_add(in, "lab.height", WIRE_BYTES, &h, sizeof h);
    if (app_preset_name(app)) wire_add_text(in, "lab.camera", app_preset_name(app));
    if (app_model_path(app)) wire_add_text(in, "lab.model", app_model_path(app));
    /* The parameters that differ from their defaults, exactly (floats with
     * nine digits survive the round trip). */
    const lab_world_t *world = app_world(app);
    par_set_t *params = app_params((app_t *)app), defaults;
    par_init(&defaults, world->params, world->param_count);
    char sets[8192] = "";
    size_t used = 0;
    for (int i = 0; i < params->count && used < sizeof sets - 256; i++) {
        const float *v = params->values[i];
        if (!memcmp(v, defaults.values[i], sizeof defaults.values[i])) continue;
        char value[128];
        if (params->defs[i].type == PAR_FLOAT)
            snprintf(value, sizeof value, "%.9g", v[0]);
        else if (params->defs[i].type == PAR_VEC3)
            snprintf(value, sizeof value, "%.9g,%.9g,%.9g", v[0], v[1], v[2]);
        else
            par_format(params, i, value, sizeof value);
        used += (size_t)snprintf(sets + used, sizeof sets - used, "%s=%s\n", params->defs[i].name, value);
    }
    wire_add_text(in, "lab.sets", sets);
}

bool judge_render_(const app_t *app, const char *view, img_t *color, img_t *depth, img_t *stencil, judge_error_t *e) {
    wire_t in = {0}, out;
    judge_lab_request(app, &in);
    wire_add_text(&in, "views", view);
    char want[32];
    snprintf(want, sizeof want, "%s %s", depth ? "depth" : "", stencil ? "stencil" : "");
    wire_add_text(&in, "want", want);
    bool ok = judge_produce_("render", &in, JUDGE_CPU_SECONDS, &out, e);
    int w, h;
    app_size(app, &w, &h);
    char name[WIRE_NAME_MAX + 16];
    snprintf(name, sizeof name, "color:%s", view);
    ok = ok && (!color || judge_get_image_(&out, name, w, h, color, e));
    snprintf(name, sizeof name, "depth:%s", view);
    ok = ok && (!depth || judge_get_image_(&out, name, w, h, depth, e));
    snprintf(name, sizeof name, "stencil:%s", view);
    ok = ok && (!stencil || judge_get_image_(&out, name, w, h, stencil, e));
    wire_free(&in), wire_free(&out);
    return ok;
}

void judge_depth(app_t *app, img_t *depth) {
    /* Built each time: a test may close its app, and with it the context. */
    shd_t prog;
    char common[1024];
    snprintf(common, sizeof common, "%s/common/shaders", lab_world.root_dir);
    shd_desc_t d = {.vs = "world.vert", .fs = "shadow_depth.frag", .dirs = {common}};
    cr_assert(shd_create(&prog, &d), "the judge's depth program: %s", prog.error);
    int w, h;
    app_size(app, &w, &h);
    app_bind_target(app);
    glViewport(0, 0, w, h);
    glDepthMask(GL_TRUE);
    glClear(GL_DEPTH_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    shd_use(&prog);
    shd_set_mat4(&prog, "u_view_proj", (const float *)app_camera(app)->view_proj);
    scene_draw(app_scene(app), &prog, false);
    shd_destroy(&prog);
    cr_assert(app_read_depth(app, depth), "reading the judge's depth buffer: %s", log_last_error());
}

void judge_shadow_map(app_t *app, const mat4 view, const mat4 proj, int size, img_t *map) {
    shd_t prog;
    char common[1024];
    snprintf(common, sizeof common, "%s/common/shaders", lab_world.root_dir);
    shd_desc_t d = {.vs = "shadow_depth.vert", .fs = "shadow_depth.frag", .dirs = {common}};
    cr_assert(shd_create(&prog, &d), "the judge's depth program: %s", prog.error);
    shadow_map_t m = {0};
    cr_assert(shadow_map_resize(&m, size, 0), "the judge's shadow map: %s", log_last_error());
    shadow_map_set_camera(&m, view, proj);
    shadow_map_render(&m, app_scene(app), &prog);
    cr_assert(tex_read(&m.depth, 0, map), "reading the judge's shadow map: %s", log_last_error());
    shadow_map_destroy(&m);
    shd_destroy(&prog);
    app_bind_target(app);
}

/* ---- probes ------------------------------------------------------------------------- */

void judge_probe_begin(judge_probe_t *p, const char *frag) {
    memset(p, 0, sizeof *p);
    wire_add_text(&p->in, "probe.frag", frag);
}

static void uniform(judge_probe_t *p, const char *prefix, const char *name, const void *data, size_t size) {
    char key[WIRE_NAME_MAX];
    snprintf(key, sizeof key, "%s:%s", prefix, name);
    wire_add(&p->in, key, WIRE_BYTES, data, size);
}

void judge_probe_float(judge_probe_t *p, const char *name, float v) { uniform(p, "u1", name, &v, sizeof v); }
void judge_probe_int(judge_probe_t *p, const char *name, int v) { uniform(p, "i1", name, &v, sizeof v); }
void judge_probe_vec(judge_probe_t *p, const char *name, int components, const float *v, int count) {
    static const char *const prefix[] = {"u1", "u2", "u3", "u4"};
    cr_assert(components >= 1 && components <= 4);
    uniform(p, prefix[components - 1], name, v, sizeof(float) * (size_t)(components * count));
}
void judge_probe_mat4(judge_probe_t *p, const char *name, const float *m) {
    uniform(p, "m4", name, m, 16 * sizeof(float));
}
void judge_probe_texture(judge_probe_t *p, const char *name, const img_t *img) {
    char key[WIRE_NAME_MAX];
    snprintf(key, sizeof key, "tex:%s", name);
    wire_add_image(&p->in, key, img);
}

bool judge_probe_run_(judge_probe_t *p, int n, float (*out)[4], judge_error_t *e) {
    int width = n > 16 ? n : 16;
    wire_add(&p->in, "probe.width", WIRE_BYTES, &width, sizeof width);
    wire_add(&p->in, "probe.count", WIRE_BYTES, &n, sizeof n);
    wire_t res;
    bool ok = judge_produce_("probe", &p->in, JUDGE_CPU_SECONDS, &res, e);
    int count = 0;
    const float *v = NULL;
    ok = ok && judge_get_array_(&res, "results", 4 * sizeof(float), (const void **)&v, &count, e);
    if (ok && count != n) ok = FAIL("the probe sent %d results, %d expected", count, n);
    if (ok) memcpy(out, v, sizeof(float) * 4 * (size_t)n);
    wire_free(&res), wire_free(&p->in);
    return ok;
}

void judge_add_view(wire_t *in, const mat4 view_proj, const vec3 eye, int width, int height) {
    wire_add(in, "view_proj", WIRE_BYTES, view_proj, sizeof(mat4));
    wire_add(in, "eye", WIRE_BYTES, eye, sizeof(vec3));
    wire_add(in, "width", WIRE_BYTES, &width, sizeof width);
    wire_add(in, "height", WIRE_BYTES, &height, sizeof height);
}
