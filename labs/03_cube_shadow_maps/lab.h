/* Lab 03 — what lab.c exposes to its graded tests (not student code). */
#ifndef LAB03_LAB_H
#define LAB03_LAB_H

#include "shadelab/app.h"
#include "student.h"

/* The point light's position the parameters describe. */
void lab03_light_position(const app_t *app, vec3 out);

#endif
