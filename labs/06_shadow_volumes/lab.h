/* Lab 06 — what lab.c exposes to its graded tests (not student code). */
#ifndef LAB06_LAB_H
#define LAB06_LAB_H

#include "shadelab/app.h"
#include "student.h"


/* The light the parameters describe at the app's time. */
void lab06_light(const app_t *app, vol_light_t *out);

/* The pixel probe: the picked pixel (top-left origin), and the volume faces
 * the eye ray through it crosses closer than surface_t, in order. */
typedef struct lab06_crossing_t {
    float t;    /* distance from the eye */
    int sign;   /* +1 front face (entering), -1 back face (leaving) */
    int caster; /* index of the caster whose volume it is */
    int quad;   /* which extruded silhouette edge of that caster */
} lab06_crossing_t;
void lab06_probe_pixel(const app_t *app, int *x, int *y);
int lab06_probe(const app_t *app, float surface_t, lab06_crossing_t *out, int max);

#endif
