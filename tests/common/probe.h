/* probe — evaluates a lab's GLSL functions at chosen inputs.
 *
 * A probe program is a fragment shader in tests/<lab name>/shaders/ that
 * includes the student's GLSL file and writes one result per pixel of a
 * 16 x 1 float target (pixel i = case i). It is built along the lab's own
 * search path, so it sees exactly the student's file. */
#ifndef SHADELAB_PROBE_H
#define SHADELAB_PROBE_H

#include "shadelab/app.h"
#include "shadelab/tex.h"

#define PROBE_CASES 16   /* probe_open's target width */
#define PROBE_MAX   1024 /* probe_open_wide's largest target */

typedef struct probe_t {
    app_t *app;
    bool own_app;
    int width;
    shd_t prog;
    tex_t target;
    fbo_t fbo;
} probe_t;

/* Opens the lab headless and builds fullscreen.vert + `frag` (asserting). */
void probe_open(probe_t *p, const lab_def_t *lab, const char *frag);

/* The same on an app that is already open (its GL state, e.g. a lab's
 * shadow map, stays usable), with a target `width` cases wide. */
void probe_open_in(probe_t *p, app_t *app, const lab_def_t *lab, const char *frag, int width);

/* Binds the program (set uniforms after this) ... */
void probe_use(probe_t *p);
/* ... then draws and reads back the first n results. */
void probe_run(probe_t *p, int n, vec4 *out);

void probe_close(probe_t *p);

#endif
