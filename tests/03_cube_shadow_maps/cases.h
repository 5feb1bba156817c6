/* Lab 03 — records that the producer (produce.c) and the judges
 * (test_faces.c, test_lit.c) exchange. */
#ifndef LAB03_CASES_H
#define LAB03_CASES_H

/* At most this many points per job: the probe's target is one row wide. */
#define LIT_POINTS_MAX 32

/* One evaluation of cube_shadow_lit() in the producer's "lit" case: a cube
 * map whose face f holds the constant stored value faces[f] everywhere (a
 * GL_R32F cube, so the value the shader reads is exactly this float), the
 * light and parameters as the lab sets them, and the points to shade. The
 * jobs of a request ("jobs", an array) come back concatenated ("results",
 * a vec4 per point, cube_shadow_lit() in x). */
typedef struct lit_job_t {
    float light[3];
    float far, bias;
    float faces[6];
    int count;
    float points[LIT_POINTS_MAX][3];
} lit_job_t;

#endif
