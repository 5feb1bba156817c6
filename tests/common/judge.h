/* judge — the half of a graded test that decides.
 *
 * Every graded test has two halves. The judge is the Criterion test in
 * tests/NN_topic/test_*.c, built from the kit alone: the lab's world
 * (world.c: parameters, cameras, scene, lights), the oracles and these
 * helpers — no lab passes, no student code. When it needs what the student's
 * code computes, it asks the lab's producer (producer.h) for it:
 * judge_produce() runs one case of the producer program in the sandbox
 * (tests/grader/sandbox.h) and returns its records. A producer that does not
 * finish — it crashes, loops, exits early, outlives its time, sends nothing or
 * garbage — fails the test right there, with what happened and what it
 * printed last. What it does send is only data: the judge checks it against
 * ground truth it computes itself.
 *
 * The environment says which producer and what it may read:
 *   SHADELAB_PRODUCER       the producer program (./lab grade builds it from the submission)
 *   SHADELAB_PRODUCER_ROOT  the tree it was built from, the only one it may read (default: the kit)
 *   SHADELAB_BUDGET_FILE    optional: a file shared by the lab's tests that counts the seconds spent
 *                           on producers that timed out; once SHADELAB_BUDGET_SECONDS (default 4)
 *                           are spent, further producers of the lab get three times the CPU time the
 *                           slowest finished one needed (0.5 to 1 s), so that a submission that loops
 *                           everywhere is graded in seconds, not hours, while code that works still
 *                           fits.
 *   SHADELAB_PRODUCER_LOG   optional: a file to which each producer run appends its case and costs. */
#ifndef SHADELAB_JUDGE_H
#define SHADELAB_JUDGE_H

#include <stdbool.h>
#include <stddef.h>
#include <string.h>

#include <criterion/criterion.h>

#include "shadelab/app.h"
#include "wire.h"

/* The judge's lab: its world (world.c), never its passes. */
extern const lab_world_t lab_world;

/* ---- asking the producer ----------------------------------------------------------
 * These are macros: a failure is reported at the test's own line. */

#define JUDGE_CPU_SECONDS 2.0 /* a producer's CPU time unless a test asks for more */

/* Runs `case_name` with `inputs` (NULL: none) and fills *out, or fails the test. */
#define judge_produce(case_name, inputs, out)                                                                          \
    JUDGE_DO(judge_produce_(case_name, inputs, JUDGE_CPU_SECONDS, out, &judge_err_))
/* The same with another CPU limit, for cases that legitimately need more. */
#define judge_produce_limited(case_name, inputs, cpu_seconds, out)                                                     \
    JUDGE_DO(judge_produce_(case_name, inputs, cpu_seconds, out, &judge_err_))

/* `count` requests of one case (inputs[0..count)) answered by one run of
 * the producer, each into its own outs[k] as judge_produce() would fill it:
 * a run that opens the lab costs more than what most cases then do, and the
 * elements that share the lab's size, camera and model share one opening
 * (the producer resets the parameters between them). CPU limit: cpu_each
 * per element. At most WIRE_SERIES_MAX elements. */
#define judge_produce_series(case_name, inputs, count, cpu_each, outs)                                                 \
    JUDGE_DO(judge_produce_series_(case_name, inputs, count, cpu_each, outs, &judge_err_))

/* A result of exactly `size` bytes, copied to dst; fails the test otherwise. */
#define judge_get(out, name, dst, size) JUDGE_DO(judge_get_(out, name, dst, size, &judge_err_))
#define JUDGE_GET(out, name, var)       judge_get(out, name, &(var), sizeof(var))
/* An array result: *ptr points at *count elements of elem_size bytes (fails when absent or ragged). */
#define judge_get_array(out, name, elem_size, ptr, count)                                                              \
    JUDGE_DO(judge_get_array_(out, name, elem_size, (const void **)(ptr), count, &judge_err_))
/* An image result of the given size (0: any); fails the test otherwise. */
#define judge_get_image(out, name, width, height, img)                                                                 \
    JUDGE_DO(judge_get_image_(out, name, width, height, img, &judge_err_))
/* A text result, or "" when absent. */
const char *judge_get_text(const wire_t *out, const char *name);

/* ---- the lab as the judge sees it -------------------------------------------------- */

/* The world opened headless at a size, a camera preset (NULL: default) and
 * NULL-terminated --set assignments (NULL: none): scene, camera and
 * parameters, nothing drawn (app_open_world). Fails the test if it does not
 * open. Close with app_close. */
app_t *judge_open(int width, int height, const char *camera, const char *const *sets);

/* Adds the records that make the producer open the lab as `app` is open:
 * its size, preset, every parameter's value and --model (prod_open_lab). */
void judge_lab_request(const app_t *app, wire_t *in);
/* Adds the view to render through (prod_in_view): the camera's view_proj,
 * the eye, and the target's size. */
void judge_add_view(wire_t *in, const mat4 view_proj, const vec3 eye, int width, int height);

/* A view of the lab opened as `app` is, rendered by the producer: its colour
 * (RGBA), and when asked for (non-NULL) its depth and stencil buffers. */
#define judge_render(app, view, color, depth, stencil)                                                                 \
    JUDGE_DO(judge_render_(app, view, color, depth, stencil, &judge_err_))

/* The depth buffer of the scene as `app`'s camera sees it, drawn by the
 * judge itself with the kit's world.vert: the trusted depth the ray-cast
 * oracles start from (window depth in [0,1], top row first). */
void judge_depth(app_t *app, img_t *depth);

/* The shadow map of the scene from a light camera, drawn by the judge with
 * the kit's depth pass (shadow_map_render): depth in [0,1], `size` texels a
 * side, as tex_read gives it (texel row t is image row size - 1 - t). */
void judge_shadow_map(app_t *app, const mat4 view, const mat4 proj, int size, img_t *map);

/* ---- probes ---------------------------------------------------------------------------- */

/* A GLSL probe: tests/NN_topic/shaders/<frag> includes the student's file and
 * writes one result per pixel; the producer runs it at these uniforms. */
typedef struct judge_probe_t {
    wire_t in;
} judge_probe_t;

void judge_probe_begin(judge_probe_t *p, const char *frag);
void judge_probe_float(judge_probe_t *p, const char *name, float v);
void judge_probe_int(judge_probe_t *p, const char *name, int v);
/* Arrays: `count` elements of 1-4 floats (glUniform{1,2,3,4}fv), or mat4s. */
void judge_probe_vec(judge_probe_t *p, const char *name, int components, const float *v, int count);
void judge_probe_mat4(judge_probe_t *p, const char *name, const float *m);
/* A one-channel float texture (nearest filtering) on the next texture unit. */
void judge_probe_texture(judge_probe_t *p, const char *name, const img_t *img);
/* Runs it: out[0..n-1] = the first n results. Fails the test if it does not run. */
#define judge_probe_run(p, n, out) JUDGE_DO(judge_probe_run_(p, n, out, &judge_err_))

/* ---- behind the macros ------------------------------------------------------------ */

typedef struct judge_error_t {
    char text[6000];
} judge_error_t;

#define JUDGE_DO(call)                                                                                                 \
    do {                                                                                                               \
        judge_error_t judge_err_;                                                                                      \
        if (!(call)) cr_assert_fail("%s", judge_err_.text);                                                            \
    } while (0)

bool judge_produce_(const char *case_name, const wire_t *inputs, double cpu_seconds, wire_t *out, judge_error_t *e);
bool judge_produce_series_(const char *case_name, const wire_t *inputs, int count, double cpu_each, wire_t *outs,
                           judge_error_t *e);
bool judge_get_(const wire_t *out, const char *name, void *dst, size_t size, judge_error_t *e);
bool judge_get_array_(const wire_t *out, const char *name, size_t elem, const void **ptr, int *count, judge_error_t *e);
bool judge_get_image_(const wire_t *out, const char *name, int width, int height, img_t *img, judge_error_t *e);
bool judge_render_(const app_t *app, const char *view, img_t *color, img_t *depth, img_t *stencil, judge_error_t *e);
bool judge_probe_run_(judge_probe_t *p, int n, float (*out)[4], judge_error_t *e);

#endif
