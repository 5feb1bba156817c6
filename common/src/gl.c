#include "shadelab/gl.h"

#include <stddef.h>

#include "shadelab/log.h"

bool gl_load(gl_getproc_fn getproc) {
    int missing = 0;
    const char *first_missing = NULL;
    for (int i = 0; i < gl_entry_count; i++) {
        void *fn = getproc(gl_entries[i].name);
        *gl_entries[i].slot = fn;
        if (!fn && !first_missing) first_missing = gl_entries[i].name;
        missing += fn == NULL;
    }
    if (missing) {
        log_error("the GL context lacks %d OpenGL 3.3 core functions (first: %s); "
                  "update the graphics driver or run with --headless (software rendering)",
                  missing, first_missing);
        return false;
    }
    return true;
}

bool gl_check(const char *what) {
    GLenum err, first = GL_NO_ERROR;
    while ((err = glGetError()) != GL_NO_ERROR)
        if (first == GL_NO_ERROR) first = err;
    if (first != GL_NO_ERROR) {
        log_error("OpenGL error 0x%04x after %s", first, what);
        return false;
    }
    return true;
}
