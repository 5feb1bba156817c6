/* Lab 01 — what lab.c exposes to the graded tests' producers (not student code). */
#ifndef LAB01_LAB_H
#define LAB01_LAB_H

#include "student.h"
#include "world.h"

/* The light camera used for the last frame (from the student's light_matrices). */
void lab01_light_camera(mat4 view, mat4 proj);

#endif
