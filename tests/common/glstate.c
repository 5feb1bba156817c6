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

static int stencil_at_origin(void) {
    GLubyte s = 0;
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s);
    return s;
}

pass_record_t gl_pass_record_now(void) {
    GLboolean c[4];
    glGetBooleanv(GL_COLOR_WRITEMASK, c);
    return (pass_record_t){.gl = gl_state_now(),
                           .front_face = gl_get_int(GL_FRONT_FACE),
                           .front_sfail = gl_get_int(GL_STENCIL_FAIL),
                           .back_sfail = gl_get_int(GL_STENCIL_BACK_FAIL),
                           .back_ref = gl_get_int(GL_STENCIL_BACK_REF),
                           .back_value_mask = gl_get_int(GL_STENCIL_BACK_VALUE_MASK) & 0xff,
                           .blend_equation = gl_get_int(GL_BLEND_EQUATION_RGB),
                           .colour_mask = (c[0] ? 1 : 0) | (c[1] ? 2 : 0) | (c[2] ? 4 : 0) | (c[3] ? 8 : 0),
                           .stencil_seen = stencil_at_origin()};
}

const char *const start_names[START_COUNT] = {
    "starting from all tests, writes and blending off",
    "starting from everything on (colour and depth writes, depth test GL_GREATER, stencil test GL_NOTEQUAL "
    "with GL_INVERT, blending (GL_ZERO, GL_ONE), culling GL_FRONT_AND_BACK)",
};

/* What the contracts do not name goes back to GL's defaults, so one start
 * does not leak into the next. */
void gl_start_state(int start, int stencil_before) {
    gl_neutral_state();
    glFrontFace(GL_CCW);
    glStencilMask(0xff);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_ONE, GL_ZERO);
    glCullFace(GL_BACK);
    glClearStencil(stencil_before);
    glClear(GL_STENCIL_BUFFER_BIT);
    glClearStencil(0);
    if (start != START_OPPOSITE) return;
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GREATER);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_NOTEQUAL, 0, 0xff);
    glStencilOp(GL_INVERT, GL_INVERT, GL_INVERT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ZERO, GL_ONE);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_FRONT_AND_BACK);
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
