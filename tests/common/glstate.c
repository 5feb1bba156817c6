#include "glstate.h"

#include <string.h>

GLint gl_get_int(GLenum e) {
    GLint v = 0;
    glGetIntegerv(e, &v);
    return v;
}

bool gl_colour_writes(void) {
    GLboolean m[4];
    glGetBooleanv(GL_COLOR_WRITEMASK, m);
    return m[0] || m[1] || m[2] || m[3];
}

const char *gl_op_name(GLint op) {
    switch (op) {
    case GL_KEEP: return "GL_KEEP";
    case GL_INCR: return "GL_INCR";
    case GL_INCR_WRAP: return "GL_INCR_WRAP";
    case GL_DECR: return "GL_DECR";
    case GL_DECR_WRAP: return "GL_DECR_WRAP";
    case GL_ZERO: return "GL_ZERO";
    case GL_REPLACE: return "GL_REPLACE";
    case GL_INVERT: return "GL_INVERT";
    default: return "?";
    }
}

draw_state_t gl_state_now(void) {
    GLboolean dw;
    glGetBooleanv(GL_DEPTH_WRITEMASK, &dw);
    return (draw_state_t){.colour = gl_colour_writes(),
                          .depth_write = dw,
                          .depth_test = glIsEnabled(GL_DEPTH_TEST),
                          .stencil_test = glIsEnabled(GL_STENCIL_TEST),
                          .cull = glIsEnabled(GL_CULL_FACE),
                          .blend = glIsEnabled(GL_BLEND),
                          .depth_func = gl_get_int(GL_DEPTH_FUNC),
                          .cull_mode = gl_get_int(GL_CULL_FACE_MODE),
                          .stencil_func = gl_get_int(GL_STENCIL_FUNC),
                          .stencil_back_func = gl_get_int(GL_STENCIL_BACK_FUNC),
                          .write_mask = gl_get_int(GL_STENCIL_WRITEMASK) & 0xff,
                          .back_write_mask = gl_get_int(GL_STENCIL_BACK_WRITEMASK) & 0xff,
                          .stencil_ref = gl_get_int(GL_STENCIL_REF),
                          .stencil_value_mask = gl_get_int(GL_STENCIL_VALUE_MASK) & 0xff,
                          .front_pass = gl_get_int(GL_STENCIL_PASS_DEPTH_PASS),
                          .front_zfail = gl_get_int(GL_STENCIL_PASS_DEPTH_FAIL),
                          .back_pass = gl_get_int(GL_STENCIL_BACK_PASS_DEPTH_PASS),
                          .back_zfail = gl_get_int(GL_STENCIL_BACK_PASS_DEPTH_FAIL),
                          .blend_src = gl_get_int(GL_BLEND_SRC_RGB),
                          .blend_dst = gl_get_int(GL_BLEND_DST_RGB)};
}

void gl_record(void *user) {
    gl_recorder_t *r = user;
    if (r->count < 8) r->calls[r->count++] = gl_state_now();
}

void gl_neutral_state(void) {
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glDepthMask(GL_FALSE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glStencilFunc(GL_NEVER, 7, 0xff);
}
