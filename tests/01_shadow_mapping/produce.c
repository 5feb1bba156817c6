/* Lab 01 — the producer of the graded tests (see tests/common/producer.h):
 * what the student's code computes, handed to the judges as data. Probes
 * and renders are the common cases; this lab adds the light's matrices
 * (fitted to the scene, and the spot's fitted to its cone). */
#include "lab.h"
#include "producer.h"

/* light_matrices() for each of the "lights" within "bounds": "views", "projs". */
static void light_matrices_case(prod_t *p) {
    int n;
    const light_t *lights = prod_in_array(p, "lights", sizeof(light_t), &n);
    mesh_bounds_t bounds;
    PROD_IN(p, "bounds", bounds);
    mat4 views[16], projs[16];
    if (n > 16) prod_fail(p, "at most 16 lights per request");
    for (int i = 0; i < n; i++) light_matrices(&lights[i], &bounds, views[i], projs[i]);
    prod_out(p, "views", views, sizeof(mat4) * (size_t)n);
    prod_out(p, "projs", projs, sizeof(mat4) * (size_t)n);
}

/* spot_cone_matrices() for each of the "lights" with its cone angle in
 * "angles" (degrees), within "bounds": "views", "projs". */
static void spot_cone_matrices_case(prod_t *p) {
    int n, na;
    const light_t *lights = prod_in_array(p, "lights", sizeof(light_t), &n);
    const float *angles = prod_in_array(p, "angles", sizeof(float), &na);
    mesh_bounds_t bounds;
    PROD_IN(p, "bounds", bounds);
    mat4 views[16], projs[16];
    if (n > 16 || na != n) prod_fail(p, "at most 16 lights per request, one angle each");
    for (int i = 0; i < n; i++) spot_cone_matrices(&lights[i], angles[i], &bounds, views[i], projs[i]);
    prod_out(p, "views", views, sizeof(mat4) * (size_t)n);
    prod_out(p, "projs", projs, sizeof(mat4) * (size_t)n);
}

PRODUCER_CASES({"light_matrices", light_matrices_case}, {"spot_cone_matrices", spot_cone_matrices_case});
