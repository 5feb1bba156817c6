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

/* One fit_cascade() call ("fit"): a slice's corners and the light, and the
 * matrices it gave. */
typedef struct fit_case_t {
    vec3 corners[8];
    vec3 light;
    int resolution, stabilize;
    mat4 view, proj;
} fit_case_t;

/* The light maps the lab used for a frame ("maps"). */
typedef struct maps_t {
    int count;
    mat4 view_proj[4];
    float split_far[4];
} maps_t;

#endif
