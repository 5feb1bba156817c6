/* producer — see producer.h. This file holds the producer program's main()
 * and the two cases every lab has. */
#include "producer.h"

#include <errno.h>
#include <fcntl.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "glstate.h"
#include "shadelab/gl.h"
#include "shadelab/log.h"
#include "shadelab/mesh.h"
#include "shadelab/tex.h"

#define INPUT_MAX  ((size_t)64 << 20) /* the judge's inputs: matrices, points, small textures */
#define RESULTS_FD 3

struct prod_t {
    const char *case_name;
    wire_t in;
    app_t *app;
    /* A series (the judge's "series" records): element k's inputs are
     * named "k:NAME" (NAME alone when the element has none of its own),
     * its results get the same prefix. "" outside a series. */
    char prefix[16];
    /* The request prod_open_lab() opened p->app for (its size, camera and
     * model), so that the next element of a series reuses the lab. */
    bool lab_opened;
    int lab_width, lab_height;
    char lab_camera[256], lab_model[1024];
};

/* The record `name` of the current element: "k:name" in a series, else name. */
static const wire_rec_t *in_find(const prod_t *p, const char *name) {
    if (p->prefix[0]) {
        char full[WIRE_NAME_MAX + 16];
        snprintf(full, sizeof full, "%s%s", p->prefix, name);
        const wire_rec_t *r = wire_find(&p->in, full);
        if (r) return r;
    }
    return wire_find(&p->in, name);
}

/* A result's name with the element's prefix (names the wire cannot hold
 * fail the case). */
static const char *out_name(prod_t *p, const char *name, char *buf, size_t size) {
    if (!p || !p->prefix[0]) return name;
    if (snprintf(buf, size, "%s%s", p->prefix, name) >= (int)size) prod_fail(p, "a result name too long: %s", name);
    return buf;
}

/* ---- sending ---------------------------------------------------------------------- */

static void send_record(const char *name, wire_type_t type, const void *data, size_t size) {
    char *buf = NULL;
    size_t len = 0;
    if (!wire_encode_one(name, type, data, size, &buf, &len)) {
        fprintf(stderr, "producer: cannot encode record \"%s\"\n", name);
        _exit(3);
    }
    /* Only the first record carries the stream's magic. */
    static bool started;
    const char *p = buf + (started ? 4 : 0);
    size_t left = len - (started ? 4 : 0);
    started = true;
    while (left) {
        ssize_t k = write(RESULTS_FD, p, left);
        if (k < 0 && errno == EINTR) continue;
        if (k <= 0) _exit(3); /* the judge stopped listening */
        p += k, left -= (size_t)k;
    }
    free(buf);
}

void prod_out(prod_t *p, const char *name, const void *data, size_t size) {
    char buf[WIRE_NAME_MAX + 1];
    send_record(out_name(p, name, buf, sizeof buf), WIRE_BYTES, data, size);
}

void prod_out_text(prod_t *p, const char *name, const char *text) {
    char buf[WIRE_NAME_MAX + 1];
    send_record(out_name(p, name, buf, sizeof buf), WIRE_TEXT, text, strlen(text));
}

void prod_out_image(prod_t *p, const char *name, const img_t *img) {
    char buf[WIRE_NAME_MAX + 1];
    wire_t one = {0};
    if (!wire_add_image(&one, name, img)) prod_fail(p, "no memory for image %s", name);
    send_record(out_name(p, name, buf, sizeof buf), WIRE_IMAGE, one.recs[0].data, one.recs[0].size);
    wire_free(&one);
}

void prod_out_cube(prod_t *p, const tex_t *cube) {
    for (int f = 0; f < 6; f++) {
        img_t face = {0};
        char name[8];
        snprintf(name, sizeof name, "face%d", f);
        if (!tex_read(cube, f, &face)) prod_fail(p, "reading cube face %d failed: %s", f, log_last_error());
        prod_out_image(p, name, &face);
        img_free(&face);
    }
}

void prod_fail(prod_t *p, const char *fmt, ...) {
    char msg[4096];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    send_record("error", WIRE_ERROR, msg, strlen(msg));
    send_record("", WIRE_END, NULL, 0);
    if (p && p->app) app_close(p->app);
    exit(1);
}

/* ---- inputs ----------------------------------------------------------------------- */

bool prod_has(prod_t *p, const char *name) { return in_find(p, name) != NULL; }

const void *prod_in(prod_t *p, const char *name, size_t size) {
    const wire_rec_t *r = in_find(p, name);
    if (!r) prod_fail(p, "case %s: the judge sent no input \"%s\"", p->case_name, name);
    if (r->size != size)
        prod_fail(p, "case %s: input \"%s\" has %zu bytes, %zu expected", p->case_name, name, r->size, size);
    return r->data;
}

const void *prod_in_array(prod_t *p, const char *name, size_t elem, int *count) {
    const wire_rec_t *r = in_find(p, name);
    if (!r) prod_fail(p, "case %s: the judge sent no input \"%s\"", p->case_name, name);
    if (r->size % elem || r->size / elem > 100000000)
        prod_fail(p, "case %s: input \"%s\" is not an array of %zu-byte elements", p->case_name, name, elem);
    *count = (int)(r->size / elem);
    return r->data;
}

int prod_in_int(prod_t *p, const char *name) {
    int v;
    PROD_IN(p, name, v);
    return v;
}

float prod_in_float(prod_t *p, const char *name) {
    float v;
    PROD_IN(p, name, v);
    return v;
}

const char *prod_in_text(prod_t *p, const char *name) {
    const wire_rec_t *r = in_find(p, name);
    return r && r->type == WIRE_TEXT ? r->data : NULL;
}

/* ---- the lab ----------------------------------------------------------------------- */

static app_t *open_with(prod_t *p, app_opts_t *o) {
    o->backend = CTX_HEADLESS;
    o->quiet = true;
    p->lab_opened = false;
    if (p->app) app_close(p->app);
    p->app = app_open(&lab_def, o);
    if (!p->app) prod_fail(p, "the lab did not start: %s", log_last_error());
    return p->app;
}

app_t *prod_open_lab(prod_t *p) {
    app_opts_t o = {.width = prod_in_int(p, "lab.width"), .height = prod_in_int(p, "lab.height")};
    o.camera = prod_in_text(p, "lab.camera");
    o.model = prod_in_text(p, "lab.model");
    /* One assignment per line. */
    static char sets[8192];
    const char *text = prod_in_text(p, "lab.sets");
    snprintf(sets, sizeof sets, "%s", text ? text : "");
    for (char *line = strtok(sets, "\n"); line && o.set_count < 64; line = strtok(NULL, "\n"))
        o.sets[o.set_count++] = line;
    /* The next element of a series at the same size, camera and model: the
     * lab stays open (opening it is most of a run's time), its parameters
     * back to their defaults and then the element's. */
    if (p->app && p->lab_opened && p->lab_width == o.width && p->lab_height == o.height &&
        !strcmp(p->lab_camera, o.camera ? o.camera : "") && !strcmp(p->lab_model, o.model ? o.model : "")) {
        const lab_world_t *w = app_world(p->app);
        par_set_t *params = app_params(p->app), defaults;
        par_init(&defaults, w->params, w->param_count);
        for (int i = 0; i < params->count; i++) par_set_value(params, i, defaults.values[i]);
        for (int i = 0; i < o.set_count; i++)
            if (!app_set(p->app, o.sets[i])) prod_fail(p, "the lab refused %s: %s", o.sets[i], log_last_error());
        /* One frame, thrown away: what a lab derives from its parameters
         * as it draws (meshes, transforms, maps) follows them, as in the
         * window, before a case that draws without a frame reads it. */
        img_t frame = {0};
        if (!app_render(p->app, 0, &frame)) prod_fail(p, "drawing a frame failed: %s", log_last_error());
        img_free(&frame);
        return p->app;
    }
    open_with(p, &o);
    p->lab_opened = true;
    p->lab_width = o.width, p->lab_height = o.height;
    snprintf(p->lab_camera, sizeof p->lab_camera, "%s", o.camera ? o.camera : "");
    snprintf(p->lab_model, sizeof p->lab_model, "%s", o.model ? o.model : "");
    return p->app;
}

app_t *prod_open_plain(prod_t *p, int width, int height) {
    app_opts_t o = {.width = width, .height = height};
    return open_with(p, &o);
}

void prod_send_pass_states(prod_t *p, void (*set_state)(void)) {
    prod_open_plain(p, 64, 64);
    for (int s = 0; s < START_COUNT; s++) {
        gl_start_state(s, 0);
        set_state();
        pass_record_t r = gl_pass_record_now();
        char name[16];
        snprintf(name, sizeof name, "state%d", s);
        PROD_OUT(p, name, r);
    }
}

typedef struct draw_log_t {
    pass_record_t calls[PASS_MAX_DRAWS];
    int count, attempts;
} draw_log_t;

static void record_draw(void *user) {
    draw_log_t *log = user;
    if (log->count < PASS_MAX_DRAWS) log->calls[log->count++] = gl_pass_record_now();
    log->attempts++;
}

void prod_send_pass_draws(prod_t *p, gl_pass_fn pass, int stencil_before) {
    prod_open_plain(p, 64, 64);
    bool single = prod_in_int(p, "single") != 0;
    for (int s = 0; s < START_COUNT; s++) {
        gl_start_state(s, stencil_before);
        draw_log_t log = {0};
        pass(single, record_draw, &log);
        char name[16];
        snprintf(name, sizeof name, "calls%d", s);
        prod_out(p, name, log.calls, sizeof(pass_record_t) * (size_t)log.count);
        snprintf(name, sizeof name, "draws%d", s);
        PROD_OUT(p, name, log.attempts);
    }
}

/* ---- the common cases ------------------------------------------------------------ */

/* "render": views (one name per line), each as color:<view>, and with
 * "want" holding depth or stencil, depth:<view> or stencil:<view> too. */
static void render_case(prod_t *p) {
    app_t *app = prod_open_lab(p);
    const char *want = prod_in_text(p, "want");
    static char views[4096];
    snprintf(views, sizeof views, "%s", prod_in_text(p, "views") ? prod_in_text(p, "views") : "");
    for (char *view = strtok(views, "\n"); view; view = strtok(NULL, "\n")) {
        int v = app_find_view(app, view);
        if (v < 0) prod_fail(p, "the lab has no view \"%s\"", view);
        img_t img = {0};
        char name[WIRE_NAME_MAX];
        if (!app_render(app, v, &img)) prod_fail(p, "rendering view %s failed: %s", view, log_last_error());
        snprintf(name, sizeof name, "color:%s", view);
        prod_out_image(p, name, &img);
        img_free(&img);
        if (want && strstr(want, "depth")) {
            if (!app_read_depth(app, &img)) prod_fail(p, "reading the depth buffer failed: %s", log_last_error());
            snprintf(name, sizeof name, "depth:%s", view);
            prod_out_image(p, name, &img);
            img_free(&img);
        }
        if (want && strstr(want, "stencil")) {
            if (!app_read_stencil(app, &img)) prod_fail(p, "reading the stencil buffer failed: %s", log_last_error());
            snprintf(name, sizeof name, "stencil:%s", view);
            prod_out_image(p, name, &img);
            img_free(&img);
        }
    }
}

void prod_probe_open(prod_t *p, app_t *app, const char *frag, int width, prod_probe_t *probe) {
    if (width < 1 || width > 4096) prod_fail(p, "probe: a target %d pixels wide", width);
    memset(probe, 0, sizeof *probe);
    probe->width = width;
    const lab_world_t *w = app_world(app);
    char tests[1024], variant[1024], lab_dir[1024], common[1024];
    snprintf(tests, sizeof tests, "%s/tests/%s/shaders", w->root_dir, w->name);
    snprintf(variant, sizeof variant, "%s/shaders", lab_def.variant->dir);
    snprintf(lab_dir, sizeof lab_dir, "%s/shaders", w->lab_dir);
    snprintf(common, sizeof common, "%s/common/shaders", w->root_dir);
    shd_desc_t d = {.vs = "fullscreen.vert", .fs = frag, .dirs = {tests, variant, lab_dir, common}};
    if (!shd_create(&probe->prog, &d)) prod_fail(p, "your shader does not compile:\n%s", probe->prog.error);
    if (!tex_create(&probe->target,
                    &(tex_desc_t){.width = width, .height = 1, .format = GL_RGBA32F, .nearest = true}) ||
        !fbo_create(&probe->fbo, &(fbo_desc_t){.color = &probe->target}))
        prod_fail(p, "probe: no target: %s", log_last_error());
    shd_use(&probe->prog);
}

void prod_probe_draw(prod_t *p, prod_probe_t *probe, int n, float (*results)[4]) {
    if (n < 0 || n > probe->width) prod_fail(p, "probe: %d results from a target %d wide", n, probe->width);
    fbo_bind(&probe->fbo);
    glViewport(0, 0, probe->width, 1);
    glDisable(GL_DEPTH_TEST);
    shd_use(&probe->prog);
    mesh_draw_fullscreen();
    img_t out = {0};
    if (!tex_read(&probe->target, 0, &out)) prod_fail(p, "probe: reading the results failed: %s", log_last_error());
    memcpy(results, out.data, sizeof(float) * 4 * (size_t)n);
    img_free(&out);
}

void prod_probe_inputs(prod_t *p, const float (*inputs)[4], int n, tex_t *tex) {
    img_t img = {0};
    if (!img_alloc(&img, n, 1, 4)) prod_fail(p, "no memory");
    memcpy(img.data, inputs, sizeof *inputs * (size_t)n);
    bool ok =
        tex_create(tex, &(tex_desc_t){.width = n, .height = 1, .format = GL_RGBA32F, .nearest = true, .image = &img});
    img_free(&img);
    if (!ok) prod_fail(p, "no input texture: %s", log_last_error());
    tex_bind(tex, 0);
}

void prod_probe_close(prod_probe_t *probe) {
    shd_destroy(&probe->prog);
    fbo_destroy(&probe->fbo);
    tex_destroy(&probe->target);
}

void prod_probe_send(prod_t *p, prod_probe_t *probe, int n) {
    float(*results)[4] = calloc((size_t)probe->width, sizeof *results);
    if (!results) prod_fail(p, "probe: no memory");
    prod_probe_draw(p, probe, n, results);
    prod_out(p, "results", results, sizeof *results * (size_t)n);
    free(results);
    prod_probe_close(probe);
}

/* "probe": the fragment shader "probe.frag" from tests/<lab>/shaders (it
 * includes the student's GLSL file along the lab's own search path) drawn
 * into a probe.width x 1 float target; the first probe.count pixels come
 * back as "results" (vec4 each). Uniforms: records "u1:NAME" (floats),
 * "u2:", "u3:", "u4:" (vec arrays), "m4:" (mat4 arrays), "i1:" (ints), and
 * "tex:NAME" (an image, bound as a nearest-filtered R32F texture). */
static void probe_case(prod_t *p) {
    int width = prod_has(p, "probe.width") ? prod_in_int(p, "probe.width") : 16;
    int count = prod_in_int(p, "probe.count");
    const char *frag = prod_in_text(p, "probe.frag");
    if (!frag) prod_fail(p, "probe: no shader named");
    prod_probe_t probe;
    prod_probe_open(p, prod_open_plain(p, 64, 64), frag, width, &probe);
    tex_t textures[8];
    int units = 0;
    size_t skip = strlen(p->prefix);
    for (int i = 0; i < p->in.count; i++) {
        const wire_rec_t *r = &p->in.recs[i];
        /* In a series, this element's records only ("k:u1:NAME"). */
        if (skip && strncmp(r->name, p->prefix, skip)) continue;
        const char *name = r->name + skip, *colon = strchr(name, ':');
        if (!colon || colon - name > 3) continue;
        GLint loc = glGetUniformLocation(probe.prog.id, colon + 1);
        int n4 = (int)(r->size / 4);
        if (!strncmp(name, "u1:", 3)) glUniform1fv(loc, n4, r->data);
        if (!strncmp(name, "u2:", 3)) glUniform2fv(loc, n4 / 2, r->data);
        if (!strncmp(name, "u3:", 3)) glUniform3fv(loc, n4 / 3, r->data);
        if (!strncmp(name, "u4:", 3)) glUniform4fv(loc, n4 / 4, r->data);
        if (!strncmp(name, "m4:", 3)) glUniformMatrix4fv(loc, n4 / 16, GL_FALSE, r->data);
        if (!strncmp(name, "i1:", 3)) glUniform1iv(loc, n4, r->data);
        if (!strncmp(name, "tex", 3) && units < 8) {
            img_t img;
            char why[256];
            if (!wire_image(r, &img, why, sizeof why)) prod_fail(p, "probe: %s", why);
            if (!tex_create(
                    &textures[units],
                    &(tex_desc_t){
                        .width = img.width, .height = img.height, .format = GL_R32F, .nearest = true, .image = &img}))
                prod_fail(p, "probe: texture %s: %s", colon + 1, log_last_error());
            img_free(&img);
            tex_bind(&textures[units], units);
            glUniform1i(loc, units++);
        }
    }
    prod_probe_send(p, &probe, count);
}

static const prod_case_t common_cases[] = {{"render", render_case}, {"probe", probe_case}, {NULL, NULL}};

/* ---- main --------------------------------------------------------------------------- */

static void usage(void) {
    fprintf(stderr,
            "usage: %s CASE <inputs 3>results\n"
            "The producer of a lab's graded tests: run by the judge (./lab grade), not by hand.\n"
            "Its cases:",
            lab_def.world->name);
    for (const prod_case_t *c = common_cases; c->name; c++) fprintf(stderr, " %s", c->name);
    for (const prod_case_t *c = prod_cases; c->name; c++) fprintf(stderr, " %s", c->name);
    fprintf(stderr, "\n");
}

int main(int argc, char **argv) {
    if (argc != 2 || fcntl(RESULTS_FD, F_GETFD) < 0) {
        usage();
        return 2;
    }
    prod_t p = {.case_name = argv[1]};
    const prod_case_t *found = NULL;
    for (const prod_case_t *c = common_cases; c->name && !found; c++)
        if (!strcmp(c->name, argv[1])) found = c;
    for (const prod_case_t *c = prod_cases; c->name && !found; c++)
        if (!strcmp(c->name, argv[1])) found = c;
    if (!found) prod_fail(&p, "the producer has no case \"%s\"", argv[1]);
    /* All of the judge's inputs, then the case. */
    char *buf = NULL;
    size_t len = 0, cap = 0;
    for (;;) {
        if (len == cap) {
            cap = cap ? 2 * cap : 65536;
            if (cap > INPUT_MAX || !(buf = realloc(buf, cap))) prod_fail(&p, "the inputs are too large");
        }
        ssize_t k = read(0, buf + len, cap - len);
        if (k < 0 && errno == EINTR) continue;
        if (k <= 0) break;
        len += (size_t)k;
    }
    char why[256];
    if (len && !wire_decode(buf, len, &p.in, why, sizeof why)) prod_fail(&p, "the inputs are malformed: %s", why);
    free(buf);
    /* A series: the case once per element, each with its own inputs and
     * results ("k:NAME"), in one process (judge_produce_series). */
    int series = 0;
    const wire_rec_t *count = wire_find(&p.in, "series");
    if (count && (count->size != sizeof series || (memcpy(&series, count->data, sizeof series), series < 1) ||
                  series > WIRE_SERIES_MAX))
        prod_fail(&p, "a series of 1 to %d elements", WIRE_SERIES_MAX);
    for (int k = 0; k < (series ? series : 1); k++) {
        if (series) snprintf(p.prefix, sizeof p.prefix, "%d:", k);
        found->run(&p);
    }
    send_record("", WIRE_END, NULL, 0);
    if (p.app) app_close(p.app);
    wire_free(&p.in);
    return 0;
}

int prod_probe_batch(prod_t *p, const char *record, int per, int max, const char *frag, prod_probe_t *probe,
                     tex_t *tex) {
    int count;
    const float(*in)[4] = prod_in_array(p, record, sizeof(float[4]), &count);
    int n = count / per;
    if (n < 1 || n > max || count % per) prod_fail(p, "1 to %d sets of %d inputs in \"%s\"", max, per, record);
    app_t *app = prod_open_plain(p, 64, 64);
    prod_probe_open(p, app, frag, n, probe);
    prod_probe_inputs(p, in, count, tex);
    shd_set_int(&probe->prog, "u_in", 0);
    shd_set_int(&probe->prog, "u_mode", prod_in_int(p, "mode"));
    return n;
}

void prod_in_view(prod_t *p, int max, mat4 view_proj, mat4 inv_view_proj, vec3 eye, int *width, int *height) {
    memcpy(view_proj, prod_in(p, "view_proj", sizeof(mat4)), sizeof(mat4));
    memcpy(eye, prod_in(p, "eye", sizeof(vec3)), sizeof(vec3));
    glm_mat4_inv(view_proj, inv_view_proj);
    *width = prod_in_int(p, "width"), *height = prod_in_int(p, "height");
    if (*width < 1 || *height < 1 || *width > max || *height > max) prod_fail(p, "a target of 1 to %d", max);
}
