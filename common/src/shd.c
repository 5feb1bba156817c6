#include "shadelab/shd.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "shadelab/gl.h"
#include "shadelab/log.h"

/* ---- text buffer ------------------------------------------------------- */

typedef struct buf_t {
    char *data;
    size_t len, cap;
} buf_t;

static bool buf_add(buf_t *b, const char *s, size_t n) {
    if (b->len + n + 1 > b->cap) {
        size_t cap = b->cap ? b->cap : 4096;
        while (cap < b->len + n + 1) cap *= 2;
        char *d = realloc(b->data, cap);
        if (!d) return false;
        b->data = d;
        b->cap = cap;
    }
    memcpy(b->data + b->len, s, n);
    b->len += n;
    b->data[b->len] = '\0';
    return true;
}

static bool buf_printf(buf_t *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static bool buf_printf(buf_t *b, const char *fmt, ...) {
    char tmp[1024];
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(tmp, sizeof tmp, fmt, ap);
    va_end(ap);
    return n >= 0 && buf_add(b, tmp, (size_t)n < sizeof tmp ? (size_t)n : sizeof tmp - 1);
}

static char *read_file(const char *path) {
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *s = n >= 0 ? malloc((size_t)n + 1) : NULL;
    if (s && fread(s, 1, (size_t)n, f) != (size_t)n) {
        free(s);
        s = NULL;
    }
    if (s) s[n] = '\0';
    fclose(f);
    return s;
}

/* ---- search path and includes ------------------------------------------ */

bool shd_find(const char *name, const char *const dirs[SHD_MAX_DIRS], char *path, size_t size) {
    for (int i = 0; i < SHD_MAX_DIRS && dirs[i]; i++) {
        snprintf(path, size, "%s/%s", dirs[i], name);
        struct stat st;
        if (stat(path, &st) == 0 && S_ISREG(st.st_mode)) return true;
    }
    return false;
}

static void describe_dirs(const char *const dirs[SHD_MAX_DIRS], char *out, size_t size) {
    out[0] = '\0';
    for (int i = 0; i < SHD_MAX_DIRS && dirs[i]; i++) {
        size_t len = strlen(out);
        snprintf(out + len, size - len, "%s%s", i ? ", " : "", dirs[i]);
    }
}

typedef struct expand_t {
    shd_source_t *src;
    const char *const *dirs;
    buf_t out;
    int map_cap;
} expand_t;

/* Records where the next output line came from. */
static bool map_line(expand_t *e, int file, int line) {
    shd_source_t *s = e->src;
    if (s->line_count == e->map_cap) {
        int cap = e->map_cap ? 2 * e->map_cap : 256;
        int *f = realloc(s->line_file, sizeof(int) * (size_t)cap),
            *l = f ? realloc(s->line_no, sizeof(int) * (size_t)cap) : NULL;
        if (f) s->line_file = f;
        if (l) s->line_no = l;
        if (!f || !l) return false;
        e->map_cap = cap;
    }
    s->line_file[s->line_count] = file;
    s->line_no[s->line_count] = line;
    s->line_count++;
    return true;
}

/* Appends file `index` of src (already named in src->files) with its includes
 * expanded. A file already included is skipped (include-once), which also
 * stops cycles. */
static bool expand_file(expand_t *e, int index, int depth) {
    const char *path = e->src->files[index];
    char *text = read_file(path);
    if (!text) {
        log_error("%s: cannot read shader file", path);
        return false;
    }
    bool ok = true;
    int line_no = 0;
    char *line = text;
    while (ok && *line) {
        char *end = strchr(line, '\n');
        size_t len = end ? (size_t)(end - line) : strlen(line);
        line_no++;
        const char *p = line;
        while (*p == ' ' || *p == '\t') p++;
        if (strncmp(p, "#include", 8) == 0) {
            const char *q = strchr(p, '"'), *r = q ? strchr(q + 1, '"') : NULL;
            if (!q || !r || r > line + len) {
                log_error("%s:%d: malformed #include; write #include \"file.glsl\"", path, line_no);
                ok = false;
                break;
            }
            char name[256];
            snprintf(name, sizeof name, "%.*s", (int)(r - q - 1), q + 1);
            char inc_path[SHD_PATH_MAX];
            if (!shd_find(name, e->dirs, inc_path, sizeof inc_path)) {
                char where[1024];
                describe_dirs(e->dirs, where, sizeof where);
                log_error("%s:%d: cannot find include \"%s\" (looked in %s)", path, line_no, name, where);
                ok = false;
                break;
            }
            int found = -1;
            for (int i = 0; i < e->src->file_count; i++)
                if (strcmp(e->src->files[i], inc_path) == 0) found = i;
            if (found < 0) {
                if (depth >= 16 || e->src->file_count >= SHD_MAX_FILES) {
                    log_error("%s:%d: too many or too deeply nested includes (limit %d files)", path, line_no,
                              SHD_MAX_FILES);
                    ok = false;
                    break;
                }
                int child = e->src->file_count++;
                snprintf(e->src->files[child], SHD_PATH_MAX, "%s", inc_path);
                ok = expand_file(e, child, depth + 1);
            } else {
                /* Already included: an empty line keeps the map simple. */
                ok = buf_printf(&e->out, "\n") && map_line(e, index, line_no);
            }
        } else {
            ok = buf_add(&e->out, line, len) && buf_add(&e->out, "\n", 1) && map_line(e, index, line_no);
            if (ok && line_no == 1 && index == 0 && strncmp(p, "#version", 8) == 0) {
                /* Defines go right after #version; their lines map to it. */
                const char *defs = e->src->text; /* borrowed: see shd_preprocess */
                for (const char *d = defs; ok && d && *d; d++)
                    if (*d == '\n') ok = map_line(e, 0, 1);
                ok = ok && (!defs || buf_add(&e->out, defs, strlen(defs)));
            }
        }
        line = end ? end + 1 : line + len;
    }
    free(text);
    return ok;
}

bool shd_preprocess(const char *name, const char *const dirs[SHD_MAX_DIRS], const char *defines, shd_source_t *out) {
    memset(out, 0, sizeof *out);
    if (!shd_find(name, dirs, out->files[0], SHD_PATH_MAX)) {
        char where[1024];
        describe_dirs(dirs, where, sizeof where);
        log_error("cannot find shader \"%s\" (looked in %s)", name, where);
        return false;
    }
    out->file_count = 1;
    expand_t e = {.src = out, .dirs = dirs};
    out->text = (char *)defines; /* lent to expand_file for the #version line */
    bool ok = expand_file(&e, 0, 0);
    out->text = NULL;
    if (!ok) {
        free(e.out.data);
        shd_source_free(out);
        return false;
    }
    out->text = e.out.data;
    return true;
}

void shd_source_free(shd_source_t *src) {
    free(src->text);
    free(src->line_file);
    free(src->line_no);
    src->text = NULL;
    src->line_file = src->line_no = NULL;
    src->line_count = 0;
}

/* ---- error mapping ------------------------------------------------------ */

/* Parses the source-string number and line at the start of a log line in the
 * forms drivers use; returns the length of the prefix consumed, 0 if none.
 * The program is one source string, so the line is a line of the expanded
 * text (no #line directives: drivers do not all keep their file numbers). */
static int parse_location(const char *s, int *file, int *line) {
    int n = 0;
    if (sscanf(s, "%d:%d(%*d): %n", file, line, &n) == 2 && n > 0) return n; /* Mesa */
    n = 0;
    if (sscanf(s, "%d(%d) : %n", file, line, &n) == 2 && n > 0) return n; /* NVIDIA */
    n = 0;
    if (sscanf(s, "ERROR: %d:%d: %n", file, line, &n) == 2 && n > 0) return n; /* AMD, ANGLE */
    return 0;
}

void shd_map_log(const shd_source_t *src, const char *log, char *out, size_t size) {
    /* Drivers can follow one error with dozens of lines (every overload of a
     * function); the first few say what is wrong. */
    enum { MAX_LINES = 8 };
    size_t used = 0;
    int lines = 0, skipped = 0;
    out[0] = '\0';
    while (*log) {
        const char *end = strchr(log, '\n');
        size_t len = end ? (size_t)(end - log) : strlen(log);
        int file = 0, line = 0;
        int skip = parse_location(log, &file, &line);
        (void)file;
        if (len > 0 && lines++ >= MAX_LINES)
            skipped++;
        else if (len > 0 && used + 1 < size) {
            int n;
            if (skip && line >= 1 && line <= src->line_count)
                n = snprintf(out + used, size - used, "%s:%d: %.*s\n", src->files[src->line_file[line - 1]],
                             src->line_no[line - 1], (int)(len - (size_t)skip), log + skip);
            else
                n = snprintf(out + used, size - used, "%.*s\n", (int)len, log);
            if (n > 0) used += (size_t)n < size - used ? (size_t)n : size - used - 1;
        }
        log = end ? end + 1 : log + len;
    }
    if (skipped && used + 1 < size) snprintf(out + used, size - used, "(%d more lines)\n", skipped);
}

/* ---- programs ----------------------------------------------------------- */

unsigned shd_compile_stage(shd_t *shd, unsigned type, const char *name, const shd_desc_t *d) {
    shd_source_t src;
    if (!shd_preprocess(name, d->dirs, d->defines, &src)) {
        snprintf(shd->error, sizeof shd->error, "%s", log_last_error());
        return 0;
    }
    for (int i = 0; i < src.file_count && shd->file_count < 3 * SHD_MAX_FILES; i++) {
        struct stat st;
        snprintf(shd->files[shd->file_count], SHD_PATH_MAX, "%s", src.files[i]);
        shd->mtimes[shd->file_count++] = stat(src.files[i], &st) == 0 ? st.st_mtime : 0;
    }
    GLuint s = glCreateShader(type);
    const char *text = src.text;
    glShaderSource(s, 1, &text, NULL);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[4096] = "";
        glGetShaderInfoLog(s, sizeof log, NULL, log);
        shd_map_log(&src, log, shd->error, sizeof shd->error);
        log_error("shader %s failed to compile:\n%s", src.files[0], shd->error);
        glDeleteShader(s);
        s = 0;
    }
    shd_source_free(&src);
    return s;
}

static GLuint build(shd_t *shd, const shd_desc_t *d) {
    shd->file_count = 0;
    shd->error[0] = '\0';
    GLuint vs = shd_compile_stage(shd, GL_VERTEX_SHADER, d->vs, d);
    GLuint gs = vs && d->gs ? shd_compile_stage(shd, GL_GEOMETRY_SHADER, d->gs, d) : 0;
    GLuint fs = vs && (gs || !d->gs) ? shd_compile_stage(shd, GL_FRAGMENT_SHADER, d->fs, d) : 0;
    if (!vs || !fs) {
        if (vs) glDeleteShader(vs);
        if (gs) glDeleteShader(gs);
        return 0;
    }
    GLuint p = glCreateProgram();
    glAttachShader(p, vs);
    if (gs) glAttachShader(p, gs);
    glAttachShader(p, fs);
    /* Fixed attribute slots shared with mesh_upload(). */
    glBindAttribLocation(p, 0, "a_position");
    glBindAttribLocation(p, 1, "a_normal");
    glBindAttribLocation(p, 2, "a_uv");
    glLinkProgram(p);
    glDeleteShader(vs);
    if (gs) glDeleteShader(gs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[4096] = "";
        glGetProgramInfoLog(p, sizeof log, NULL, log);
        snprintf(shd->error, sizeof shd->error, "%s%s%s + %s: link failed: %s", d->vs, d->gs ? " + " : "",
                 d->gs ? d->gs : "", d->fs, log);
        log_error("%s", shd->error);
        glDeleteProgram(p);
        return 0;
    }
    return p;
}

bool shd_create(shd_t *shd, const shd_desc_t *desc) {
    memset(shd, 0, sizeof *shd);
    shd->desc = *desc;
    shd->id = build(shd, desc);
    return shd->id != 0;
}

bool shd_reload(shd_t *shd) {
    bool changed = false;
    for (int i = 0; i < shd->file_count; i++) {
        struct stat st;
        if (stat(shd->files[i], &st) == 0 && st.st_mtime != shd->mtimes[i]) changed = true;
    }
    /* Also notice a file newly placed earlier on the search path. */
    if (!changed) return false;
    shd_t next = *shd;
    GLuint id = build(&next, &shd->desc);
    /* Keep the new mtimes either way so a broken file is not rebuilt every frame. */
    memcpy(shd->files, next.files, sizeof shd->files);
    memcpy(shd->mtimes, next.mtimes, sizeof shd->mtimes);
    shd->file_count = next.file_count;
    snprintf(shd->error, sizeof shd->error, "%s", next.error);
    if (!id) return false;
    if (shd->id) glDeleteProgram(shd->id);
    shd->id = id;
    return true;
}

void shd_destroy(shd_t *shd) {
    if (shd->id) glDeleteProgram(shd->id);
    shd->id = 0;
}

void shd_use(const shd_t *shd) { glUseProgram(shd->id); }
void shd_set_int(const shd_t *s, const char *n, int v) { glUniform1i(glGetUniformLocation(s->id, n), v); }
void shd_set_float(const shd_t *s, const char *n, float v) { glUniform1f(glGetUniformLocation(s->id, n), v); }
void shd_set_vec2(const shd_t *s, const char *n, const float v[2]) {
    glUniform2fv(glGetUniformLocation(s->id, n), 1, v);
}
void shd_set_vec3(const shd_t *s, const char *n, const float v[3]) {
    glUniform3fv(glGetUniformLocation(s->id, n), 1, v);
}
void shd_set_vec4(const shd_t *s, const char *n, const float v[4]) {
    glUniform4fv(glGetUniformLocation(s->id, n), 1, v);
}
void shd_set_mat3(const shd_t *s, const char *n, const float m[9]) {
    glUniformMatrix3fv(glGetUniformLocation(s->id, n), 1, GL_FALSE, m);
}

void shd_set_mat4(const shd_t *s, const char *n, const float m[16]) {
    glUniformMatrix4fv(glGetUniformLocation(s->id, n), 1, GL_FALSE, m);
}
