/* Lab 02 — what lab.c exposes to the graded tests' producers (not student code). */
#ifndef LAB02_LAB_H
#define LAB02_LAB_H

#include "student.h"
#include "world.h"

/* The settings the `method` parameter selects (recommended_bias for
 * "recommended"). */
bias_settings_t lab02_settings(const par_set_t *params);

#endif
