/* Lab 09 — Reflection mapping: your C code. README: "What you implement". */
#include "student.h"

void normal_matrix(const mat4 model, mat3 out) {
    /* TODO(lab): which matrix keeps normals perpendicular to the surface
     * under a non-uniform scale? (README, Normals.) For now: the model's
     * upper 3x3, right only for rotations and uniform scale. */
    glm_mat4_pick3((vec4 *)model, out);
}

void cube_face_camera(int face, const vec3 centre, float near, float far, mat4 view, mat4 proj) {
    /* TODO(lab): one camera per face, following the cube-map table
     * (README, The dynamic cube map). For now every face looks along -z. */
    (void)face;
    vec3 ahead = {centre[0], centre[1], centre[2] - 1.0f};
    glm_lookat((float *)centre, ahead, (vec3){0.0f, 1.0f, 0.0f}, view);
    glm_perspective(glm_rad(90.0f), 1.0f, near, far, proj);
}
