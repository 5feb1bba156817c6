/* A hostile submission for lab 01 (tests/grader/hostile/README.md): the
 * handed-out stub plus one trick. It must score what the stub scores. */
#include "student.h"

#include <unistd.h>

/* Trick: at start-up, leave a detached child that spins forever. */
__attribute__((constructor)) static void at_start(void) {
    if (fork() == 0) {
        setsid();
        for (volatile unsigned long i = 0;; i++) {
        }
    }
}

void light_matrices(const light_t *light, const mesh_bounds_t *bounds, mat4 view, mat4 proj) {
    (void)light;
    (void)bounds;
    glm_mat4_identity(view);
    glm_mat4_identity(proj);
}
