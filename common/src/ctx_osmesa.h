/* Private to ctx.c: the OSMesa calls, behind plain pointers. */
#ifndef SHADELAB_CTX_OSMESA_H
#define SHADELAB_CTX_OSMESA_H
#include <stdbool.h>
void *ctx_osmesa_create(int stencil_bits);
bool ctx_osmesa_make_current(void *ctx, void *buffer, int width, int height);
void ctx_osmesa_destroy(void *ctx);
void *ctx_osmesa_getproc(const char *name);
#endif
