/* Lab 01 — shadow mapping: reference solution. */
#include "student.h"

#include <math.h>

/* The eight corners of the box, in the space of matrix m. */
static void box_corners(const mesh_bounds_t *b, const mat4 m, vec3 out[8]) {
    for (int i = 0; i < 8; i++) {
        vec3 p = {i & 1 ? b->max[0] : b->min[0], i & 2 ? b->max[1] : b->min[1], i & 4 ? b->max[2] : b->min[2]};
        glm_mat4_mulv3((vec4 *)m, p, 1.0f, out[i]);
    }
}

static void pick_up(const vec3 forward, vec3 up) {
    /* World up unless the light looks (almost) straight down or up. */
    if (fabsf(forward[1]) > 0.99f)
        glm_vec3_copy((vec3){0.0f, 0.0f, -1.0f}, up);
    else
        glm_vec3_copy((vec3){0.0f, 1.0f, 0.0f}, up);
}

void light_matrices(const light_t *light, const mesh_bounds_t *bounds, mat4 view, mat4 proj) {
    vec3 centre, extent;
    glm_vec3_center((float *)bounds->min, (float *)bounds->max, centre);
    glm_vec3_sub((float *)bounds->max, (float *)bounds->min, extent);
    float radius = 0.5f * glm_vec3_norm(extent);
    vec3 corners[8], up, forward;

    if (light->type == LIGHT_DIRECTIONAL) {
        vec3 eye;
        glm_vec3_negate_to((float *)light->direction, forward);
        pick_up(forward, up);
        /* Step back past the bounding sphere so the box is in front. */
        glm_vec3_scale((float *)light->direction, radius * 2.0f, eye);
        glm_vec3_add(eye, centre, eye);
        glm_lookat(eye, centre, up, view);
        box_corners(bounds, view, corners);
        vec3 lo = {INFINITY, INFINITY, INFINITY}, hi = {-INFINITY, -INFINITY, -INFINITY};
        for (int i = 0; i < 8; i++) {
            glm_vec3_minv(lo, corners[i], lo);
            glm_vec3_maxv(hi, corners[i], hi);
        }
        /* View space looks down -z: near/far are distances, i.e. -z. */
        glm_ortho(lo[0], hi[0], lo[1], hi[1], -hi[2], -lo[2], proj);
    } else {
        glm_vec3_sub((float *)light->target, (float *)light->position, forward);
        glm_vec3_normalize(forward);
        pick_up(forward, up);
        glm_lookat((float *)light->position, (float *)light->target, up, view);
        box_corners(bounds, view, corners);
        float near_d = INFINITY, far_d = 0.0f, tan_half = 0.0f;
        for (int i = 0; i < 8; i++) {
            float d = -corners[i][2];
            near_d = fminf(near_d, d);
            far_d = fmaxf(far_d, d);
            if (d > 1e-4f) tan_half = fmaxf(tan_half, fmaxf(fabsf(corners[i][0]), fabsf(corners[i][1])) / d);
        }
        /* Corners may be closer than the nearest corner's depth would allow
         * only if the box reaches behind the light; keep near positive. */
        near_d = fmaxf(near_d * 0.95f, 0.05f);
        far_d *= 1.01f;
        float fov = 2.0f * atanf(tan_half * 1.01f);
        glm_perspective(fov, 1.0f, near_d, far_d, proj);
    }
}
