/* The OSMesa backend of ctx.c, kept apart because <GL/osmesa.h> pulls in the
 * system <GL/gl.h>, whose prototypes clash with the loader's names. */
#include "ctx_osmesa.h"

#ifdef SHADELAB_HAVE_OSMESA
#include <stddef.h>

#include <GL/osmesa.h>

void *ctx_osmesa_create(int stencil_bits) {
    const int attribs[] = {
        OSMESA_FORMAT,
        OSMESA_RGBA,
        OSMESA_DEPTH_BITS,
        24,
        OSMESA_STENCIL_BITS,
        stencil_bits,
        OSMESA_ACCUM_BITS,
        0,
        OSMESA_PROFILE,
        OSMESA_CORE_PROFILE,
        OSMESA_CONTEXT_MAJOR_VERSION,
        3,
        OSMESA_CONTEXT_MINOR_VERSION,
        3,
        0,
    };
    return OSMesaCreateContextAttribs(attribs, NULL);
}

bool ctx_osmesa_make_current(void *ctx, void *buffer, int width, int height) {
    return OSMesaMakeCurrent((OSMesaContext)ctx, buffer, GL_UNSIGNED_BYTE, width, height);
}

void ctx_osmesa_destroy(void *ctx) {
    if (ctx) OSMesaDestroyContext((OSMesaContext)ctx);
}

void *ctx_osmesa_getproc(const char *name) { return (void *)OSMesaGetProcAddress(name); }
#endif
