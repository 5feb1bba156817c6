/* Lab 01 — shadow mapping, going further: reference solution. */
#include "student.h"

#include <math.h>

void spot_cone_matrices(const light_t *light, float cone_angle_deg, const mesh_bounds_t *bounds, mat4 view, mat4 proj) {
    vec3 forward, up = {0.0f, 1.0f, 0.0f};
    glm_vec3_sub((float *)light->target, (float *)light->position, forward);
    glm_vec3_normalize(forward);
    /* World up, unless the spot looks (almost) straight down or up. */
    if (fabsf(forward[1]) > 0.99f) glm_vec3_copy((vec3){0.0f, 0.0f, -1.0f}, up);
    glm_lookat((float *)light->position, (float *)light->target, up, view);
    /* Depth still comes from the box: the part of the cone that holds
     * anything lies between its nearest and farthest corners. */
    float near_d = INFINITY, far_d = 0.0f;
    for (int i = 0; i < 8; i++) {
        vec3 p = {i & 1 ? bounds->max[0] : bounds->min[0], i & 2 ? bounds->max[1] : bounds->min[1],
                  i & 4 ? bounds->max[2] : bounds->min[2]};
        glm_mat4_mulv3(view, p, 1.0f, p);
        near_d = fminf(near_d, -p[2]);
        far_d = fmaxf(far_d, -p[2]);
    }
    near_d = fmaxf(near_d * 0.95f, 0.05f);
    far_d *= 1.01f;
    /* A ray at the cone's half angle lands at tan(half) / tan(fov / 2) from
     * the centre: 1, the inscribed circle, when the field of view is the
     * cone's full angle. */
    glm_perspective(glm_rad(cone_angle_deg), 1.0f, near_d, far_d, proj);
}
