/* Lab 01 — shadow mapping: your code (see student.h for what each function
 * must return, and README.md for the background). */
#include "student.h"

void light_matrices(const light_t *light, const mesh_bounds_t *bounds, mat4 view, mat4 proj) {
    (void)light;
    (void)bounds;
    /* TODO(lab): build the light's view matrix (glm_lookat) and a projection
     * (glm_ortho for a directional light, glm_perspective for a spot light)
     * that encloses all eight corners of `bounds`.
     * Until then the light "camera" is the identity: nothing useful is
     * rendered into the shadow map. */
    glm_mat4_identity(view);
    glm_mat4_identity(proj);
}
