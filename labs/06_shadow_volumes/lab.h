/* Lab 06 — what lab.c exposes to the graded tests' producers (not student code). */
#ifndef LAB06_LAB_H
#define LAB06_LAB_H

#include "student.h"
#include "world.h"

/* The pixel probe: the volume faces the eye ray through the picked pixel
 * crosses closer than surface_t, in order. */
int lab06_probe(const app_t *app, float surface_t, lab06_crossing_t *out, int max);

#endif
