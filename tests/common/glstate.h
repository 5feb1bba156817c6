/* glstate — what GL would do with a draw, recorded in the producer at the
 * moment a lab's callback is called (or after a student's state function):
 * the judges of the stencil labs check student pass state with it. */
#ifndef SHADELAB_GLSTATE_H
#define SHADELAB_GLSTATE_H

#include <stdbool.h>

#include "shadelab/app.h"
#include "shadelab/gl.h"
#include "shadelab/volume.h"

typedef struct draw_state_t {
    bool colour, depth_write, depth_test, stencil_test, cull, blend;
    GLint depth_func, cull_mode, stencil_func, stencil_back_func, write_mask, back_write_mask;
    GLint stencil_ref, stencil_value_mask;                /* the front face's glStencilFunc ref and mask */
    GLint front_pass, front_zfail, back_pass, back_zfail; /* stencil operations on depth pass / depth fail */
    GLint blend_src, blend_dst;                           /* GL_BLEND_SRC_RGB, GL_BLEND_DST_RGB */
} draw_state_t;

/* The state of a pass, or of one draw of a stencil pass: draw_state_t and
 * what the judges need besides it to judge the state by its effect
 * (tests/common/stencil_sim.h). */
typedef struct pass_record_t {
    draw_state_t gl;
    GLint front_face;                /* GL_CCW or GL_CW: which winding GL calls front */
    GLint front_sfail, back_sfail;   /* the stencil operations where the stencil test fails */
    GLint back_ref, back_value_mask; /* glStencilFuncSeparate(GL_BACK, ...) */
    GLint blend_equation;            /* GL_BLEND_EQUATION_RGB */
    int colour_mask;                 /* bits 1, 2, 4, 8: red, green, blue, alpha written */
    int stencil_seen;                /* the stencil buffer at pixel (0, 0) when recorded */
} pass_record_t;

/* The state GL is in now. */
draw_state_t gl_state_now(void);
pass_record_t gl_pass_record_now(void);

/* A stencil pass as the labs declare it (stencil_pass, zfail_stencil). */
typedef void (*gl_pass_fn)(bool single_pass, vol_draw_fn draw_volumes, void *user);
/* The most draws of one pass that are recorded. */
#define PASS_MAX_DRAWS 8

/* A student's pass or state function runs once from each of these start
 * states, so that state it forgets to set shows whichever way it was left:
 *   START_NEUTRAL   tests, blending and culling off, all writes off, depth
 *                   GL_ALWAYS, stencil GL_NEVER and GL_KEEP;
 *   START_OPPOSITE  all of them on: colour and depth writes, the depth test
 *                   with GL_GREATER, the stencil test with GL_NOTEQUAL 0 and
 *                   GL_INVERT everywhere, blending with (GL_ZERO, GL_ONE),
 *                   culling of both sides.
 * Neither changes what the labs' contracts do not name: front face GL_CCW,
 * stencil write mask 0xff, blend equation GL_FUNC_ADD. */
enum { START_NEUTRAL, START_OPPOSITE, START_COUNT };
/* "starting from ...", for messages. */
extern const char *const start_names[START_COUNT];
/* Puts GL in start state `start`, the stencil buffer cleared to
 * stencil_before (a stencil pass adds to the counts already there). */
void gl_start_state(int start, int stencil_before);

GLint gl_get_int(GLenum e);
bool gl_colour_writes(void);
/* "GL_INCR_WRAP" and so on, for messages. */
const char *gl_op_name(GLint op);
/* Neutral state before a student function, so none relies on another: all
 * tests off, writes off, operations GL_KEEP, function GL_NEVER. */
void gl_neutral_state(void);

#endif
