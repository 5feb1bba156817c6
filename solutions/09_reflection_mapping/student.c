/* Lab 09 — Reflection mapping: the reference solution's C code. */
#include "student.h"

void normal_matrix(const mat4 model, mat3 out) {
    /* Tangents transform by M (the upper 3x3); a normal n stays
     * perpendicular to all of them when n' = M^-T n: n'.(M t) = n.t = 0. */
    mat3 m;
    glm_mat4_pick3((vec4 *)model, m);
    glm_mat3_inv(m, out);
    glm_mat3_transpose(out);
}

void cube_face_camera(int face, const vec3 centre, float near, float far, mat4 view, mat4 proj) {
    /* The table: face, major axis ma, and sc, tc (s = (sc/|ma| + 1) / 2,
     * t likewise). NDC x grows with s and NDC y with t, so the camera looks
     * along ma with its right along +sc and its up along +tc. */
    static const float look[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    static const float up[6][3] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
    vec3 target;
    glm_vec3_add((float *)centre, (float *)look[face], target);
    glm_lookat((float *)centre, target, (float *)up[face], view);
    glm_perspective(glm_rad(90.0f), 1.0f, near, far, proj);
}
