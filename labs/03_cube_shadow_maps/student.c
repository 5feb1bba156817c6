/* Lab 03 — cube shadow maps: your code (see student.h and README.md). */
#include "student.h"

void cube_face_view(int face, const vec3 light_pos, mat4 view) {
    (void)face;
    (void)light_pos;
    /* TODO(lab): a camera at the light looking along the face's axis, with
     * the up vector GL's cube-map convention needs (README, Background). */
    glm_mat4_identity(view);
}

void cube_face_proj(float znear, float zfar, mat4 proj) {
    (void)znear;
    (void)zfar;
    /* TODO(lab): a perspective projection that covers exactly one face. */
    glm_mat4_identity(proj);
}
