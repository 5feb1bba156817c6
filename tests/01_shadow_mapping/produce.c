/* Lab 01 — the producer of the graded tests (see tests/common/producer.h):
 * what the student's code computes, handed to the judges as data. Probes
 * and renders are the common cases; this lab adds the light's matrices. */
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

PRODUCER_CASES({"light_matrices", light_matrices_case});
