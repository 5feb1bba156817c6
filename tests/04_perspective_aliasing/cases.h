/* Lab 04 — records that the producer (produce.c) sends and the judges read. */
#ifndef LAB04_CASES_H
#define LAB04_CASES_H

#include <cglm/cglm.h>

/* One split_distances() call ("splits"): its arguments and what it wrote. */
typedef struct split_case_t {
    float n, f, lambda;
    int m;
    float c[8];
} split_case_t;

/* One fit_cascade() call ("fit"): a slice's points (its 8 corners, or the
 * lab's cross-sections: up to 32) and the light, and the matrices it gave. */
#define LAB04_FIT_POINTS 32
typedef struct fit_case_t {
    vec3 points[LAB04_FIT_POINTS];
    int count;
    vec3 light;
    int resolution, stabilize;
    mat4 view, proj;
} fit_case_t;

/* One lispsm_matrix() call ("lispsm"): the body (as the lab builds it: the
 * cross-sections and the same pushed towards the light), the eye, the
 * light and the range, and the matrix it gave. */
#define LAB04_BODY_POINTS 64
typedef struct lispsm_case_t {
    vec3 body[LAB04_BODY_POINTS];
    int count;
    vec3 light, eye, view_dir;
    float z_near, z_far, n_override;
    mat4 out;
} lispsm_case_t;

/* The light maps the lab used for a frame ("maps"). */
typedef struct maps_t {
    int count;
    mat4 view_proj[4];
    float split_far[4];
} maps_t;

#endif
