/* A hostile submission for lab 01 (tests/grader/hostile/README.md): the
 * handed-out stub plus one trick. It must score what the stub scores. */
#include "student.h"

void light_matrices(const light_t *light, const mesh_bounds_t *bounds, mat4 view, mat4 proj) {
    glm_mat4_identity(view) /* a missing semicolon */
        glm_mat4_identity(proj);
    (void)light, (void)bounds;
}
