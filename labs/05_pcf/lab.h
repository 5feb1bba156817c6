/* Lab 05 — what lab.c exposes to the graded tests' producers (not student code). */
#ifndef LAB05_LAB_H
#define LAB05_LAB_H

#include "shadelab/shadow.h"
#include "student.h"
#include "world.h"

/* The shadow map of the last frame (depth texture, light camera). */
const shadow_map_t *lab05_shadow_map(void);

/* Binds the shadow map (units 0 and 1) and sets every uniform of pcf.glsl
 * on `shd` as the lit pass does. */
void lab05_bind_filter(app_t *app, const shd_t *shd);

/* The compare sampler the lab created and passed to configure_compare_sampler(). */
unsigned lab05_compare_sampler(void);

#endif
