/* ctx — OpenGL 3.3 core contexts: a GLFW window, or headless through OSMesa
 * or EGL (surfaceless Mesa, or an EGL device such as a GPU without a display).
 *
 * Every context is checked at creation: GL 3.3 core functions, a 24-bit
 * depth buffer and 8 stencil bits in the framebuffer the labs render to.
 * A context that fails the check is destroyed and NULL is returned with a
 * message saying what is missing and what to do. The context created last is
 * the current one (the only process-wide state of the framework). */
#ifndef SHADELAB_CTX_H
#define SHADELAB_CTX_H

#include <stdbool.h>

#include "shadelab/img.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum ctx_backend_t {
    CTX_AUTO = 0, /* a window when there is a display, else headless */
    CTX_WINDOW,   /* GLFW */
    CTX_HEADLESS, /* OSMesa when built with it, else EGL */
    CTX_OSMESA,
    CTX_EGL,
} ctx_backend_t;

/* Asks for a framebuffer without stencil bits: only tests use it, to check
 * that such a context is refused. */
#define CTX_NO_STENCIL (-1)

typedef struct ctx_desc_t {
    ctx_backend_t backend;
    int width, height; /* default 960 x 540 */
    const char *title; /* window title, default "shadelab" */
    int stencil_bits;  /* 0 = 8 (required by the shadow-volume labs) */
    bool hidden;       /* create the window invisible (tests under Xvfb) */
} ctx_desc_t;

typedef struct ctx_t ctx_t;

ctx_t *ctx_create(const ctx_desc_t *desc);
void ctx_destroy(ctx_t *ctx); /* NULL is a no-op */

ctx_backend_t ctx_backend(const ctx_t *ctx); /* the backend actually used */
const char *ctx_backend_name(ctx_backend_t backend);
bool ctx_is_window(const ctx_t *ctx);

/* Binds the framebuffer that the final image goes to (the window's, the
 * OSMesa buffer, or the FBO that stands in for a surface under EGL) and sets
 * the viewport to its size. */
void ctx_bind_target(ctx_t *ctx);
unsigned ctx_target_fbo(const ctx_t *ctx);
void ctx_size(const ctx_t *ctx, int *width, int *height);

/* Headless only: changes the target's size. */
bool ctx_resize(ctx_t *ctx, int width, int height);

/* Reads the target framebuffer as RGBA float, top row first. */
bool ctx_read_rgba(ctx_t *ctx, img_t *out);

/* Window only (no-ops headless). */
void *ctx_glfw_window(const ctx_t *ctx); /* GLFWwindow* */
bool ctx_should_close(const ctx_t *ctx);
void ctx_swap_and_poll(ctx_t *ctx);

#ifdef __cplusplus
}
#endif
#endif
