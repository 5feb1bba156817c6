/* Lab 04 — what lab.c exposes to its graded tests (not student code). */
#ifndef LAB04_LAB_H
#define LAB04_LAB_H

#include "shadelab/app.h"
#include "shadelab/light.h"
#include "student.h"

/* The light the parameters describe (direction towards it). */
void lab04_light(const par_set_t *params, vec3 direction);

/* The eye's view range used for the splits. */
#define LAB04_NEAR 0.3f
#define LAB04_FAR  100.0f

#endif
