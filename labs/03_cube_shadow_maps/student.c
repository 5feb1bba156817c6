/* Lab 03 — cube shadow maps: your code (see student.h and README.md). */
#include "student.h"

void cube_face_view(int face, const vec3 light_pos, mat4 view) {
    (void)face;
    (void)light_pos;
    /* TODO(lab): glm_lookat from the light towards light_pos + the face's
     * axis, with the up vector GL's cube-map convention needs. */
    glm_mat4_identity(view);
}

void cube_face_proj(float znear, float zfar, mat4 proj) {
    (void)znear;
    (void)zfar;
    /* TODO(lab): a perspective projection that covers one face. */
    glm_mat4_identity(proj);
}
