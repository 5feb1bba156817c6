/* Lab 06 — the world (world.c): what the graded tests' judges may use. */
#ifndef LAB06_WORLD_H
#define LAB06_WORLD_H

#include "shadelab/app.h"
#include "shadelab/volume.h"

/* The light the parameters describe at the app's time. */
void lab06_light(const app_t *app, vol_light_t *out);

/* The probe view's picked pixel (top-left origin). */
void lab06_probe_pixel(const app_t *app, int *x, int *y);

/* One volume face the probe's eye ray crosses (lab06_probe in lab.c). */
typedef struct lab06_crossing_t {
    float t;    /* distance from the eye */
    int sign;   /* +1 front face (entering), -1 back face (leaving) */
    int caster; /* index of the caster whose volume it is */
    int quad;   /* which extruded silhouette edge of that caster */
} lab06_crossing_t;

#endif
