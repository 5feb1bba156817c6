/* Lab 01 — shadow mapping, going further: the spot's camera fitted to its
 * cone (see student.h for what spot_cone_matrices() must return, and
 * README.md, Going further, for the idea). */
#include "student.h"

void spot_cone_matrices(const light_t *light, float cone_angle_deg, const mesh_bounds_t *bounds, mat4 view, mat4 proj) {
    (void)cone_angle_deg;
    /* TODO(lab) (going further, graded separately): the spot's camera as
     * light_matrices() builds it, but with the field of view taken from the
     * cone instead of from the corners (student.h). Until then it is the
     * scene's fit, which spends most of the map outside the cone. */
    light_matrices(light, bounds, view, proj);
}
