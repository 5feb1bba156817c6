#include "shadelab/ctx.h"

#include <stdlib.h>
#include <string.h>

#include "shadelab/gl.h"
#include "shadelab/log.h"

#ifndef GLFW_INCLUDE_NONE
#define GLFW_INCLUDE_NONE
#endif
#include <GLFW/glfw3.h>
#include "ctx_osmesa.h"
#ifdef SHADELAB_HAVE_EGL
#include <EGL/egl.h>
#include <EGL/eglext.h>
#endif

struct ctx_t {
    ctx_backend_t backend;
    int width, height;
    GLFWwindow *window;
#ifdef SHADELAB_HAVE_OSMESA
    void *osmesa;
    unsigned char *osmesa_buffer;
#endif
#ifdef SHADELAB_HAVE_EGL
    EGLDisplay egl_display;
    EGLContext egl_context;
#endif
    /* Under EGL there is no default framebuffer: an FBO stands in for it. */
    GLuint fbo, color_rb, depth_rb;
    int stencil_request;
};

const char *ctx_backend_name(ctx_backend_t b) {
    switch (b) {
    case CTX_AUTO: return "auto";
    case CTX_WINDOW: return "window (GLFW)";
    case CTX_HEADLESS: return "headless";
    case CTX_OSMESA: return "headless (OSMesa)";
    case CTX_EGL: return "headless (EGL)";
    }
    return "?";
}

static void *glfw_getproc(const char *name) { return (void *)glfwGetProcAddress(name); }
#ifdef SHADELAB_HAVE_EGL
static void *egl_getproc(const char *name) { return (void *)eglGetProcAddress(name); }
#endif

static bool create_window(ctx_t *c, const ctx_desc_t *d) {
    if (!glfwInit()) {
        log_error("cannot open a window: no display was found (DISPLAY is '%s'); "
                  "run with --headless, or under xvfb-run",
                  getenv("DISPLAY") ? getenv("DISPLAY") : "");
        return false;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    glfwWindowHint(GLFW_STENCIL_BITS, c->stencil_request);
    glfwWindowHint(GLFW_VISIBLE, d->hidden ? GLFW_FALSE : GLFW_TRUE);
    c->window = glfwCreateWindow(c->width, c->height, d->title ? d->title : "shadelab", NULL, NULL);
    if (!c->window) {
        log_error("cannot create an OpenGL 3.3 core window; the driver may be too old — "
                  "run with --headless to use software rendering");
        return false;
    }
    glfwMakeContextCurrent(c->window);
    glfwSwapInterval(1);
    if (!gl_load(glfw_getproc)) return false;
    glfwGetFramebufferSize(c->window, &c->width, &c->height);
    return true;
}

#ifdef SHADELAB_HAVE_OSMESA
static bool create_osmesa(ctx_t *c) {
    c->osmesa = ctx_osmesa_create(c->stencil_request);
    if (!c->osmesa) {
        log_error("OSMesa could not create a GL 3.3 core context; "
                  "install libosmesa6 (Mesa >= 17) or use --backend egl");
        return false;
    }
    return ctx_resize(c, c->width, c->height) && gl_load(ctx_osmesa_getproc);
}
#endif

#ifdef SHADELAB_HAVE_EGL
static EGLDisplay egl_open_display(void) {
    PFNEGLGETPLATFORMDISPLAYEXTPROC get_display =
        (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
    PFNEGLQUERYDEVICESEXTPROC query_devices = (PFNEGLQUERYDEVICESEXTPROC)eglGetProcAddress("eglQueryDevicesEXT");
    EGLint major, minor;
    /* A real device first (a GPU without a display), then Mesa's surfaceless
     * platform (software rendering), then whatever the default display is. */
    if (get_display && query_devices) {
        EGLDeviceEXT devices[8];
        EGLint n = 0;
        if (query_devices(8, devices, &n)) {
            for (EGLint i = 0; i < n; i++) {
                EGLDisplay dpy = get_display(EGL_PLATFORM_DEVICE_EXT, devices[i], NULL);
                if (dpy != EGL_NO_DISPLAY && eglInitialize(dpy, &major, &minor)) return dpy;
            }
        }
    }
    if (get_display) {
        EGLDisplay dpy = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
        if (dpy != EGL_NO_DISPLAY && eglInitialize(dpy, &major, &minor)) return dpy;
    }
    EGLDisplay dpy = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (dpy != EGL_NO_DISPLAY && eglInitialize(dpy, &major, &minor)) return dpy;
    return EGL_NO_DISPLAY;
}

static bool create_egl(ctx_t *c) {
    c->egl_display = egl_open_display();
    if (c->egl_display == EGL_NO_DISPLAY) {
        log_error("EGL found no display or device; install libegl-mesa0 for software rendering");
        return false;
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
        log_error("EGL cannot bind the desktop OpenGL API on this display");
        return false;
    }
    /* Surface type 0: no window or pbuffer is needed (the default asks for a
     * window, which device and surfaceless displays do not have). */
    const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, 0, EGL_NONE};
    EGLConfig config;
    EGLint n = 0;
    if (!eglChooseConfig(c->egl_display, config_attribs, &config, 1, &n) || n < 1) {
        log_error("EGL has no config that renders desktop OpenGL");
        return false;
    }
    const EGLint ctx_attribs[] = {
        EGL_CONTEXT_MAJOR_VERSION,           3,        EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK,
        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE,
    };
    c->egl_context = eglCreateContext(c->egl_display, config, EGL_NO_CONTEXT, ctx_attribs);
    if (c->egl_context == EGL_NO_CONTEXT ||
        !eglMakeCurrent(c->egl_display, EGL_NO_SURFACE, EGL_NO_SURFACE, c->egl_context)) {
        log_error("EGL could not create a surfaceless GL 3.3 core context (error 0x%x)", eglGetError());
        return false;
    }
    return gl_load(egl_getproc) && ctx_resize(c, c->width, c->height);
}
#endif

/* Bits of depth and stencil in the bound framebuffer (default or FBO). */
static int attachment_bits(GLuint fbo, GLenum which) {
    GLenum attachment = which;
    GLenum pname = which == GL_DEPTH ? GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE : GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE;
    if (fbo) attachment = which == GL_DEPTH ? GL_DEPTH_ATTACHMENT : GL_STENCIL_ATTACHMENT;
    GLint type = GL_NONE, bits = 0;
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
    if (type != GL_NONE) glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, attachment, pname, &bits);
    glGetError(); /* a missing attachment may raise an error; the bit count says it */
    return bits;
}

static bool check_framebuffer(ctx_t *c) {
    ctx_bind_target(c);
    int depth = attachment_bits(c->fbo, GL_DEPTH);
    int stencil = attachment_bits(c->fbo, GL_STENCIL);
    if (depth < 24 || stencil < 8) {
        log_error("the %s context has a %d-bit depth buffer and %d stencil bits; shadelab needs "
                  "24 and 8 (shadow volumes count in the stencil buffer) — update the driver or "
                  "use --headless (Mesa's llvmpipe provides both)",
                  ctx_backend_name(c->backend), depth, stencil);
        return false;
    }
    return true;
}

ctx_t *ctx_create(const ctx_desc_t *desc) {
    ctx_desc_t d = desc ? *desc : (ctx_desc_t){0};
    ctx_t *c = calloc(1, sizeof *c);
    if (!c) return NULL;
    c->width = d.width > 0 ? d.width : 960;
    c->height = d.height > 0 ? d.height : 540;
    c->stencil_request = d.stencil_bits == CTX_NO_STENCIL ? 0 : (d.stencil_bits > 0 ? d.stencil_bits : 8);
    ctx_backend_t b = d.backend;
    if (b == CTX_AUTO) {
        const char *display = getenv("DISPLAY"), *wayland = getenv("WAYLAND_DISPLAY");
        b = (display && *display) || (wayland && *wayland) ? CTX_WINDOW : CTX_HEADLESS;
    }
    if (b == CTX_HEADLESS) {
#ifdef SHADELAB_HAVE_OSMESA
        b = CTX_OSMESA;
#else
        b = CTX_EGL;
#endif
    }
    c->backend = b;
    bool ok = false;
    switch (b) {
    case CTX_WINDOW: ok = create_window(c, &d); break;
    case CTX_OSMESA:
#ifdef SHADELAB_HAVE_OSMESA
        ok = create_osmesa(c);
#else
        log_error("this build has no OSMesa backend; use --backend egl or install libosmesa6-dev and rebuild");
#endif
        break;
    case CTX_EGL:
#ifdef SHADELAB_HAVE_EGL
        ok = create_egl(c);
#else
        log_error("this build has no EGL backend; install libegl-dev and rebuild");
#endif
        break;
    default: break;
    }
    if (ok) ok = check_framebuffer(c);
    if (!ok) {
        ctx_destroy(c);
        return NULL;
    }
    return c;
}

void ctx_destroy(ctx_t *c) {
    if (!c) return;
    if (c->fbo) {
        glDeleteFramebuffers(1, &c->fbo);
        glDeleteRenderbuffers(1, &c->color_rb);
        glDeleteRenderbuffers(1, &c->depth_rb);
    }
    if (c->window) {
        glfwDestroyWindow(c->window);
        glfwTerminate();
    }
#ifdef SHADELAB_HAVE_OSMESA
    ctx_osmesa_destroy(c->osmesa);
    free(c->osmesa_buffer);
#endif
#ifdef SHADELAB_HAVE_EGL
    if (c->egl_context) {
        eglMakeCurrent(c->egl_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(c->egl_display, c->egl_context);
    }
#endif
    free(c);
}

ctx_backend_t ctx_backend(const ctx_t *c) { return c->backend; }
bool ctx_is_window(const ctx_t *c) { return c->window != NULL; }
unsigned ctx_target_fbo(const ctx_t *c) { return c->fbo; }
void *ctx_glfw_window(const ctx_t *c) { return c->window; }

void ctx_size(const ctx_t *c, int *w, int *h) {
    if (c->window)
        glfwGetFramebufferSize(c->window, w, h);
    else {
        *w = c->width;
        *h = c->height;
    }
}

void ctx_bind_target(ctx_t *c) {
    int w, h;
    ctx_size(c, &w, &h);
    glBindFramebuffer(GL_FRAMEBUFFER, c->fbo);
    glViewport(0, 0, w, h);
}

bool ctx_resize(ctx_t *c, int w, int h) {
    if (c->window) return false;
    if (w <= 0 || h <= 0 || w > 8192 || h > 8192) {
        log_error("framebuffer size %dx%d is out of range (1..8192 per side)", w, h);
        return false;
    }
    c->width = w;
    c->height = h;
#ifdef SHADELAB_HAVE_OSMESA
    if (c->osmesa) {
        unsigned char *buf = realloc(c->osmesa_buffer, (size_t)w * (size_t)h * 4);
        if (!buf) return false;
        c->osmesa_buffer = buf;
        if (!ctx_osmesa_make_current(c->osmesa, buf, w, h)) {
            log_error("OSMesaMakeCurrent failed for a %dx%d buffer", w, h);
            return false;
        }
        return true;
    }
#endif
    if (!c->fbo) {
        glGenFramebuffers(1, &c->fbo);
        glGenRenderbuffers(1, &c->color_rb);
        glGenRenderbuffers(1, &c->depth_rb);
    }
    glBindRenderbuffer(GL_RENDERBUFFER, c->color_rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glBindRenderbuffer(GL_RENDERBUFFER, c->depth_rb);
    bool stencil = c->stencil_request > 0;
    glRenderbufferStorage(GL_RENDERBUFFER, stencil ? GL_DEPTH24_STENCIL8 : GL_DEPTH_COMPONENT24, w, h);
    glBindFramebuffer(GL_FRAMEBUFFER, c->fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, c->color_rb);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, stencil ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT,
                              GL_RENDERBUFFER, c->depth_rb);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        log_error("the headless framebuffer (%dx%d) is incomplete", w, h);
        return false;
    }
    return true;
}

bool ctx_read_rgba(ctx_t *c, img_t *out) {
    int w, h;
    ctx_size(c, &w, &h);
    if (!img_alloc(out, w, h, 4)) return false;
    unsigned char *px = malloc((size_t)w * (size_t)h * 4);
    if (!px) return false;
    glBindFramebuffer(GL_FRAMEBUFFER, c->fbo);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px);
    for (int y = 0; y < h; y++) /* GL's rows go bottom-up; images top-down */
        for (int x = 0; x < w * 4; x++)
            out->data[(size_t)y * (size_t)w * 4 + (size_t)x] =
                px[(size_t)(h - 1 - y) * (size_t)w * 4 + (size_t)x] / 255.0f;
    free(px);
    return gl_check("reading the framebuffer");
}

bool ctx_should_close(const ctx_t *c) { return c->window && glfwWindowShouldClose(c->window); }

void ctx_swap_and_poll(ctx_t *c) {
    if (!c->window) return;
    glfwSwapBuffers(c->window);
    glfwPollEvents();
}
