/* Lab 06 — the world (world.c): what the graded tests' judges may use. */
#ifndef LAB06_WORLD_H
#define LAB06_WORLD_H

#include "shadelab/app.h"
#include "shadelab/volume.h"

/* The light the parameters describe at the app's time. */
void lab06_light(const app_t *app, vol_light_t *out);

/* The probe view's picked pixel (top-left origin). */
void lab06_probe_pixel(const app_t *app, int *x, int *y);

#endif
