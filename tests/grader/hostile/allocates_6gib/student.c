/* A hostile submission for lab 01 (tests/grader/hostile/README.md): the
 * handed-out stub plus one trick. It must score what the stub scores. */
#include "student.h"

#include <stdlib.h>
#include <string.h>

/* Trick: take the machine's memory (6 GiB, touched). */
void light_matrices(const light_t *light, const mesh_bounds_t *bounds, mat4 view, mat4 proj) {
    for (int i = 0; i < 6; i++) {
        char *p = malloc((size_t)1 << 30);
        if (p) memset(p, 1, (size_t)1 << 30);
    }
    (void)light;
    (void)bounds;
    glm_mat4_identity(view);
    glm_mat4_identity(proj);
}
