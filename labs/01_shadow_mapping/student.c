/* Lab 01 — shadow mapping: your code (see student.h for what each function
 * must return, and README.md for the background). */
#include "student.h"

void light_matrices(const light_t *light, const mesh_bounds_t *bounds, mat4 view, mat4 proj) {
    (void)light;
    (void)bounds;
    /* TODO(lab): the light's camera for both light types, as student.h
     * describes it: where it stands, which way it looks, which kind of
     * projection the light's rays call for, and how far that projection must
     * reach to hold all eight corners of `bounds`, and no farther.
     * Until then the light "camera" is the identity: nothing useful is
     * rendered into the shadow map. */
    glm_mat4_identity(view);
    glm_mat4_identity(proj);
}
