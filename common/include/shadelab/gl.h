/* gl — the OpenGL 3.3 core API, loaded at run time.
 *
 * Include this instead of any system GL header. The function pointers are
 * generated at configure time from <GL/glcorearb.h> (cmake/gl_loader.cmake)
 * and filled by gl_load() with the context backend's get-proc-address. */
#ifndef SHADELAB_GL_H
#define SHADELAB_GL_H

#include <stdbool.h>

#include "gl_loader.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef void *(*gl_getproc_fn)(const char *name);

/* Loads every entry point; returns false and names the first missing one
 * when the context does not provide GL 3.3 core. */
bool gl_load(gl_getproc_fn getproc);

/* Logs and returns false if glGetError() reports an error; `what` says where. */
bool gl_check(const char *what);

#ifdef __cplusplus
}
#endif
#endif
