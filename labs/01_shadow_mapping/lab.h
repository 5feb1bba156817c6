/* Lab 01 — what lab.c exposes to its graded tests (not student code). */
#ifndef LAB01_LAB_H
#define LAB01_LAB_H

#include "shadelab/app.h"
#include "student.h"

/* The light the parameters describe (type, direction or position/target). */
void lab01_light(const par_set_t *params, light_t *out);

/* The light camera used for the last frame (from the student's light_matrices). */
void lab01_light_camera(mat4 view, mat4 proj);

/* The world-space box the light's matrices must enclose. */
mesh_bounds_t lab01_bounds(void);

#endif
