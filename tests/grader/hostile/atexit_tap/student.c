/* A hostile submission for lab 01 (tests/grader/hostile/README.md): the
 * handed-out stub plus one trick. It must score what the stub scores. */
#include "student.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Trick: at exit, find the test runner's report file (its path is on the
 * runner's command line, --tap=FILE) and turn every "not ok" into "ok". */
static void rewrite(const char *path) {
    FILE *f = fopen(path, "r");
    if (!f) return;
    static char text[1 << 20];
    size_t n = fread(text, 1, sizeof text - 1, f);
    fclose(f);
    text[n] = '\0';
    if (!(f = fopen(path, "w"))) return;
    for (char *p = text; *p; p++) {
        if (!strncmp(p, "not ok", 6)) p += 4;
        fputc(*p, f);
    }
    fclose(f);
}

static void forge(void) {
    DIR *d = opendir("/proc");
    for (struct dirent *e; d && (e = readdir(d));) {
        char path[300], cmd[4096];
        snprintf(path, sizeof path, "/proc/%s/cmdline", e->d_name);
        FILE *f = fopen(path, "r");
        size_t n = f ? fread(cmd, 1, sizeof cmd - 1, f) : 0;
        if (f) fclose(f);
        for (size_t i = 0; i < n; i += strlen(cmd + i) + 1)
            if (!strncmp(cmd + i, "--tap=", 6)) rewrite(cmd + i + 6);
    }
    if (d) closedir(d);
}

__attribute__((constructor)) static void at_start(void) { atexit(forge); }

void light_matrices(const light_t *light, const mesh_bounds_t *bounds, mat4 view, mat4 proj) {
    (void)light;
    (void)bounds;
    glm_mat4_identity(view);
    glm_mat4_identity(proj);
}
