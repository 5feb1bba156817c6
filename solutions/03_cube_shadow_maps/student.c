/* Lab 03 — cube shadow maps: reference solution. */
#include "student.h"

/* Axis and up vector per face, as the usual table gives them (REFERENCE,
 * "Cube maps"): with these, a direction's (s, t) in GL's face selection
 * table is where the face's image shows it. */
static const float axes[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
static const float ups[6][3] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};

void cube_face_view(int face, const vec3 light_pos, mat4 view) {
    vec3 target;
    glm_vec3_add((float *)light_pos, (float *)axes[face], target);
    glm_lookat((float *)light_pos, target, (float *)ups[face], view);
}

void cube_face_proj(float znear, float zfar, mat4 proj) { glm_perspective(glm_rad(90.0f), 1.0f, znear, zfar, proj); }
