/* Lab 03 — the producer of the graded tests (see tests/common/producer.h):
 * what the student's code computes, handed to the judges as data. Probes
 * and renders are the common cases; this lab adds the six face matrices. */
#include "lab.h"
#include "producer.h"

/* cube_face_view() of faces 0..5 for "light", cube_face_proj() for "near"
 * and "far": "views" (6 mat4), "proj". */
static void faces_case(prod_t *p) {
    vec3 light;
    PROD_IN(p, "light", light);
    mat4 views[6], proj;
    for (int f = 0; f < 6; f++) cube_face_view(f, light, views[f]);
    cube_face_proj(prod_in_float(p, "near"), prod_in_float(p, "far"), proj);
    prod_out(p, "views", views, sizeof views);
    PROD_OUT(p, "proj", proj);
}

PRODUCER_CASES({"faces", faces_case});
