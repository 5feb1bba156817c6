/* shd — GLSL programs from files.
 *
 * Files are found along a search path (a lab's variant directory, then the
 * lab's directory, then common/shaders), so a solution or a submission only
 * carries the shader files it changes. `#include "name.glsl"` is resolved
 * along the same path, once per file. A line map of the expanded text turns
 * the compiler's messages back into "path:line: message" of the file the
 * student edits.
 *
 * In window mode shd_reload() rebuilds a program when one of its files
 * changed; a failed rebuild keeps the last good program and leaves the error
 * in shd_t.error for the UI to show. */
#ifndef SHADELAB_SHD_H
#define SHADELAB_SHD_H

#include <stdbool.h>
#include <stddef.h>
#include <time.h>

#ifdef __cplusplus
extern "C" {
#endif

#define SHD_MAX_DIRS  4
#define SHD_MAX_FILES 24
#define SHD_PATH_MAX  512

typedef struct shd_desc_t {
    const char *vs, *fs;            /* file names looked up along dirs */
    const char *gs;                 /* optional geometry stage between them (NULL: none) */
    const char *dirs[SHD_MAX_DIRS]; /* search path; NULL entries end it */
    const char *defines;            /* optional text put after #version, e.g. "#define X 1\n" */
} shd_desc_t;

/* The expanded text of one stage and where each of its lines came from. */
typedef struct shd_source_t {
    char *text;
    int file_count;
    char files[SHD_MAX_FILES][SHD_PATH_MAX];
    int line_count; /* lines of text */
    int *line_file; /* per line of text: index into files */
    int *line_no;   /* per line of text: line in that file (1-based) */
} shd_source_t;

/* Resolves `name` along dirs and expands its includes. On failure logs
 * "file:line: cannot find include ..." (or a cycle/too-deep message), returns
 * false. */
bool shd_preprocess(const char *name, const char *const dirs[SHD_MAX_DIRS], const char *defines, shd_source_t *out);
void shd_source_free(shd_source_t *src);

/* Finds `name` along dirs; writes the path. Returns false if absent. */
bool shd_find(const char *name, const char *const dirs[SHD_MAX_DIRS], char *path, size_t size);

/* Rewrites a driver's info log ("0:12(5): error: ..." from Mesa, "0(12) : error ..."
 * from NVIDIA) into "path:line: error: ..." lines of the original files. */
void shd_map_log(const shd_source_t *src, const char *log, char *out, size_t size);

typedef struct shd_t {
    unsigned id;      /* GL program; 0 while none has ever linked */
    char error[4096]; /* the last failure, mapped to file:line ("" when none) */
    shd_desc_t desc;  /* copied; strings must outlive the shd_t */
    int file_count;
    char files[3 * SHD_MAX_FILES][SHD_PATH_MAX]; /* every stage's files, watched by shd_reload */
    time_t mtimes[3 * SHD_MAX_FILES];
} shd_t;

/* Builds the program. On failure logs the mapped error and returns false;
 * shd->id stays 0. */
bool shd_create(shd_t *shd, const shd_desc_t *desc);

/* One stage `name` of GL type `type` (GL_VERTEX_SHADER ...) compiled along
 * desc's search path with desc's defines, for programs that shd_create does
 * not link (transform feedback): the shader, or 0 with the mapped message
 * in shd->error (and logged). The files it read join shd's watched files. */
unsigned shd_compile_stage(shd_t *shd, unsigned type, const char *name, const shd_desc_t *desc);

/* Rebuilds when a file changed. Returns true if a new program was installed;
 * on failure the old program stays and shd->error holds the message. */
bool shd_reload(shd_t *shd);
void shd_destroy(shd_t *shd);

/* Uniform setters by name (a missing uniform is ignored, as GL does). */
void shd_use(const shd_t *shd);
void shd_set_int(const shd_t *shd, const char *name, int v);
void shd_set_float(const shd_t *shd, const char *name, float v);
void shd_set_vec2(const shd_t *shd, const char *name, const float v[2]);
void shd_set_vec3(const shd_t *shd, const char *name, const float v[3]);
void shd_set_vec4(const shd_t *shd, const char *name, const float v[4]);
void shd_set_mat3(const shd_t *shd, const char *name, const float m[9]); /* column-major, as cglm's mat3 */
void shd_set_mat4(const shd_t *shd, const char *name, const float m[16]);

#ifdef __cplusplus
}
#endif
#endif
