/* Lab 04 — perspective aliasing: your code (see student.h and README.md). */
#include "student.h"

#include "shadelab/shadow.h"

void split_distances(float n, float f, int m, float lambda, float *c) {
    (void)lambda;
    /* TODO(lab): the practical split scheme. Until then: one slice for all. */
    for (int i = 0; i <= m; i++) c[i] = i == 0 ? n : f;
}

/* The box around a set of points (helper for the stubs). */
static void bounds_of(const vec3 *p, int count, mesh_bounds_t *b) {
    glm_vec3_copy((float *)p[0], b->min);
    glm_vec3_copy((float *)p[0], b->max);
    for (int i = 1; i < count; i++) {
        glm_vec3_minv(b->min, (float *)p[i], b->min);
        glm_vec3_maxv(b->max, (float *)p[i], b->max);
    }
}

void fit_cascade(const vec3 *points, int count, const vec3 light_dir, int resolution, bool stabilize, mat4 view,
                 mat4 proj) {
    (void)resolution;
    (void)stabilize;
    /* TODO(lab): fit to the points in light space, and stabilise.
     * Until then: the box around the points, fitted by the framework. */
    mesh_bounds_t b;
    bounds_of(points, count, &b);
    shadow_fit_directional(light_dir, &b, view, proj);
}

void lispsm_matrix(const vec3 *body, int count, const vec3 light_dir, const vec3 eye, const vec3 view_dir, float z_near,
                   float z_far, float n_override, mat4 out) {
    (void)eye, (void)view_dir, (void)z_near, (void)z_far, (void)n_override;
    /* TODO(lab): the light-space perspective warp. Until then: uniform. */
    mesh_bounds_t b;
    bounds_of(body, count, &b);
    mat4 view, proj;
    shadow_fit_directional(light_dir, &b, view, proj);
    glm_mat4_mul(proj, view, out);
}
