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

typedef struct gl_recorder_t {
    draw_state_t calls[8];
    int count;
} gl_recorder_t;

/* The state GL is in now. */
draw_state_t gl_state_now(void);
/* A vol_draw_fn: appends the current state to the gl_recorder_t `user`. */
void gl_record(void *user);

/* A stencil pass as the labs declare it (stencil_pass, zfail_stencil). */
typedef void (*gl_pass_fn)(bool single_pass, vol_draw_fn draw_volumes, void *user);

GLint gl_get_int(GLenum e);
bool gl_colour_writes(void);
/* "GL_INCR_WRAP" and so on, for messages. */
const char *gl_op_name(GLint op);
/* Neutral state before a student function, so none relies on another: all
 * tests off, writes off, operations GL_KEEP, function GL_NEVER. */
void gl_neutral_state(void);

#endif
