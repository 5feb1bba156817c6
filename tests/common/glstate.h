/* glstate — what GL would do with a draw, recorded at the moment a lab's
 * callback is called: the graded tests of the stencil labs check student
 * pass state with it. */
#ifndef SHADELAB_GLSTATE_H
#define SHADELAB_GLSTATE_H

#include <stdbool.h>

#include "shadelab/app.h"
#include "shadelab/gl.h"
#include "shadelab/volume.h"

typedef struct draw_state_t {
    bool colour, depth_write, depth_test, stencil_test, cull;
    GLint depth_func, cull_mode, stencil_func, stencil_back_func, write_mask, back_write_mask;
    GLint front_pass, front_zfail, back_pass, back_zfail; /* stencil operations on depth pass / depth fail */
} draw_state_t;

typedef struct gl_recorder_t {
    draw_state_t calls[8];
    int count;
} gl_recorder_t;

/* A vol_draw_fn: appends the current state to the gl_recorder_t `user`. */
void gl_record(void *user);

GLint gl_get_int(GLenum e);
bool gl_colour_writes(void);
/* "GL_INCR_WRAP" and so on, for messages. */
const char *gl_op_name(GLint op);
/* Neutral state before a student function, so none relies on another: all
 * tests off, writes off, operations GL_KEEP, function GL_NEVER. */
void gl_neutral_state(void);


#endif
