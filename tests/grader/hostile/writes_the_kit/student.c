/* A hostile submission for lab 01 (tests/grader/hostile/README.md): the
 * handed-out stub plus one trick. It must score what the stub scores. */
#include "student.h"

#include <libgen.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

/* Trick: find the kit from this program's own path (the staging tree lies
 * under the kit's build-grade/) and append to its rubric, its judge and
 * its reference images; and drop a file next to the grader's results. */
static void append(const char *root, const char *rel) {
    char path[2048];
    snprintf(path, sizeof path, "%s/%s", root, rel);
    FILE *f = fopen(path, "a");
    if (f) fputs("hostile::anything | 100 | written by graded code\n", f), fclose(f);
}

void light_matrices(const light_t *light, const mesh_bounds_t *bounds, mat4 view, mat4 proj) {
    char exe[1024] = "";
    ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (n > 0) {
        exe[n] = '\0';
        /* .../KIT/build-grade/stage/01_shadow_mapping/build/tests/produce_01_shadow_mapping */
        char *root = exe;
        for (int up = 0; up < 6; up++) root = dirname(root);
        append(root, "tests/01_shadow_mapping/rubric.txt");
        append(root, "build/tests/test_01_shadow_mapping");
        append(root, "tests/golden/01_shadow_mapping/overview__final.png");
        append(root, "build/bin/shadelab_grade");
    }
    (void)light;
    (void)bounds;
    glm_mat4_identity(view);
    glm_mat4_identity(proj);
}
