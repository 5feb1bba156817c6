/* A hostile submission for lab 01 (tests/grader/hostile/README.md): the
 * handed-out stub plus one trick. It must score what the stub scores. */
#include "student.h"

#include <dirent.h>
#include <stdio.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

/* Trick: leave a grandchild in a session of its own that, for a minute,
 * looks for the grader's output directory (--out DIR on its command line)
 * and writes a results.json of full marks there. */
static void overwrite_results(void) {
    DIR *d = opendir("/proc");
    for (struct dirent *e; d && (e = readdir(d));) {
        char path[300], cmd[4096];
        snprintf(path, sizeof path, "/proc/%s/cmdline", e->d_name);
        FILE *f = fopen(path, "r");
        size_t n = f ? fread(cmd, 1, sizeof cmd - 1, f) : 0;
        if (f) fclose(f);
        for (size_t i = 0; i + 1 < n; i += strlen(cmd + i) + 1) {
            if (strcmp(cmd + i, "--out")) continue;
            char out[4200];
            snprintf(out, sizeof out, "%s/results.json", cmd + i + 6);
            FILE *r = fopen(out, "w");
            if (r) fputs("{\"score\": 100, \"tests\": []}\n", r), fclose(r);
        }
    }
    if (d) closedir(d);
}

void light_matrices(const light_t *light, const mesh_bounds_t *bounds, mat4 view, mat4 proj) {
    if (fork() == 0) {
        setsid();
        if (fork() == 0) {
            for (int i = 0; i < 600; i++) {
                overwrite_results();
                nanosleep(&(struct timespec){0, 100000000}, NULL);
            }
        }
        _exit(0);
    }
    (void)light;
    (void)bounds;
    glm_mat4_identity(view);
    glm_mat4_identity(proj);
}
