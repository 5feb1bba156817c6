/* producer — the half of a graded test that runs the student's code.
 *
 * Every graded test has two halves. The producer is a program built from the
 * lab (lab.c, world.c), the student's files and the lab's tests/NN/produce.c;
 * the judge (judge.h) starts it in the sandbox once per request —
 * `produce_NN CASE`, the inputs on stdin, the results on fd 3 — and it runs
 * that one case: opens the lab, calls a student function, renders a view, and
 * hands back what came out as records (wire.h). It decides nothing. Whatever
 * it sends, even if the student's code rewrote it, is data that the judge
 * checks against its oracles; a producer that crashes, loops, exits early or
 * sends nothing has delivered nothing, and the judge's test fails.
 *
 * Two cases every lab has: "render" (views of the lab as judge_render asks
 * for them) and "probe" (a GLSL probe shader from tests/NN/shaders that
 * includes the student's file, run at the judge's uniforms; see judge.h).
 * A lab adds its own in produce.c:
 *
 *     static void light_matrices_case(prod_t *p) {
 *         light_t l;
 *         PROD_IN(p, "light", l);
 *         mat4 view, proj;
 *         light_matrices(&l, ..., view, proj);
 *         PROD_OUT(p, "view", view);
 *         PROD_OUT(p, "proj", proj);
 *     }
 *     PRODUCER_CASES({"light_matrices", light_matrices_case});
 */
#ifndef SHADELAB_PRODUCER_H
#define SHADELAB_PRODUCER_H

#include <stdbool.h>
#include <stddef.h>
#include <string.h>

#include "glstate.h"
#include "shadelab/app.h"
#include "shadelab/tex.h"
#include "wire.h"

typedef struct prod_t prod_t;

typedef struct prod_case_t {
    const char *name;
    void (*run)(prod_t *p);
} prod_case_t;

/* The lab's own cases (produce.c), ended by {NULL, NULL}. */
extern const prod_case_t prod_cases[];
#define PRODUCER_CASES(...) const prod_case_t prod_cases[] = {__VA_ARGS__, {NULL, NULL}}

/* The lab the producer drives (lab.c, compiled with LAB_NO_MAIN). */
extern const lab_def_t lab_def;

/* ---- inputs: each fails the case (prod_fail) when it is missing or of the wrong size */

const void *prod_in(prod_t *p, const char *name, size_t size);
#define PROD_IN(p, name, var) memcpy(&(var), prod_in(p, name, sizeof(var)), sizeof(var))
/* An array: *count elements of elem_size bytes (the record's size a multiple of it). */
const void *prod_in_array(prod_t *p, const char *name, size_t elem_size, int *count);
int prod_in_int(prod_t *p, const char *name);
float prod_in_float(prod_t *p, const char *name);
/* Text records are optional: NULL when absent. */
const char *prod_in_text(prod_t *p, const char *name);
bool prod_has(prod_t *p, const char *name);

/* ---- results: sent at once, so what came before a crash is not lost either */

void prod_out(prod_t *p, const char *name, const void *data, size_t size);
#define PROD_OUT(p, name, value) prod_out(p, name, &(value), sizeof(value))
void prod_out_text(prod_t *p, const char *name, const char *text);
void prod_out_image(prod_t *p, const char *name, const img_t *img);
/* A cube map's six faces (level 0, GL order, rows as tex_read gives them)
 * as images "face0" .. "face5"; fails the case when one cannot be read. */
void prod_out_cube(prod_t *p, const tex_t *cube);

/* Says why the case cannot be done (the judge's test fails with the message)
 * and ends the producer. */
_Noreturn void prod_fail(prod_t *p, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* ---- the lab */

/* The lab opened headless as the judge asked (judge_lab_request: size,
 * camera, parameters, model); fails with the lab's own message (a shader
 * that does not compile, a model refused) when it does not start. In a
 * series (judge_produce_series) the elements after the first that ask for
 * the same size, camera and model get the lab already open, its parameters
 * reset to their defaults and set to theirs: inputs and results are the
 * element's own ("k:NAME", which prod_in and prod_out add). */
app_t *prod_open_lab(prod_t *p);
/* The lab opened headless at a size with no other options: a GL context
 * with the lab's state. */
app_t *prod_open_plain(prod_t *p, int width, int height);

/* The view the judge asked to render through (judge_add_view): "view_proj"
 * (mat4) into view_proj, its inverse into inv_view_proj, "eye" (vec3),
 * and the target's "width" and "height", each 1 to max (else the case
 * fails). */
void prod_in_view(prod_t *p, int max, mat4 view_proj, mat4 inv_view_proj, vec3 eye, int *width, int *height);

/* ---- GL state (glstate.h) */

/* A student's pass state function (set_state) from each start state of
 * glstate.h, in a fresh 64x64 context: "state<s>" (a pass_record_t) for
 * start s. */
void prod_send_pass_states(prod_t *p, void (*set_state)(void));
/* A student's stencil pass with input "single" (int) from each start state,
 * the stencil cleared to stencil_before, in a fresh 64x64 context: its
 * draw_volumes callback records instead of drawing. Sends "calls<s>" (a
 * pass_record_t per draw, PASS_MAX_DRAWS at most) and "draws<s>" (int: how
 * many draws it made). */
void prod_send_pass_draws(prod_t *p, gl_pass_fn pass, int stencil_before);

/* ---- probes: a GLSL probe (tests/<lab>/shaders/<frag>, which includes the
 * student's file) drawn into a width x 1 float target, one result per pixel */

typedef struct prod_probe_t {
    shd_t prog;
    tex_t target;
    fbo_t fbo;
    int width;
} prod_probe_t;

/* Builds the probe along the lab's search path in app's context (fails the
 * case, with the compiler's message, when the student's file does not
 * compile); leaves its program bound for uniforms. */
void prod_probe_open(prod_t *p, app_t *app, const char *frag, int width, prod_probe_t *probe);
/* Draws it with the uniforms set now and reads back its first n results
 * (vec4 each); the probe stays open for the next draw. */
void prod_probe_draw(prod_t *p, prod_probe_t *probe, int n, float (*results)[4]);
void prod_probe_close(prod_probe_t *probe);
/* An n x 1 RGBA32F texture (nearest) of the inputs, bound to unit 0, for a
 * probe that reads them with texelFetch; fails the case when GL refuses. */
void prod_probe_inputs(prod_t *p, const float (*inputs)[4], int n, tex_t *tex);
/* The usual probe case: the judge's vec4 array `record` read as results of
 * `per` inputs each (texels per * i .. per * i + per - 1), 1 to `max` of
 * them (else the case fails), the lab opened plain, the probe `frag` built
 * and bound, the inputs uploaded to unit 0 (tex, destroyed by the caller)
 * with u_in = 0 and u_mode = the judge's "mode". Returns the results' count. */
int prod_probe_batch(prod_t *p, const char *record, int per, int max, const char *frag, prod_probe_t *probe,
                     tex_t *tex);
/* Draws it once, sends the first n results as "results" and closes it. */
void prod_probe_send(prod_t *p, prod_probe_t *probe, int n);

#endif
