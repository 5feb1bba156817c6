/* Lab 02 — what lab.c exposes to its graded tests (not student code). */
#ifndef LAB02_LAB_H
#define LAB02_LAB_H

#include "shadelab/app.h"
#include "shadelab/light.h"
#include "student.h"

/* The directional light the parameters describe. */
void lab02_light(const par_set_t *params, light_t *out);

/* The settings the `method` parameter selects (recommended_bias for
 * "recommended"). */
bias_settings_t lab02_settings(const par_set_t *params);

#endif
