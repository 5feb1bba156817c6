/* Lab 05 — what lab.c exposes to its graded tests (not student code). */
#ifndef LAB05_LAB_H
#define LAB05_LAB_H

#include "shadelab/app.h"
#include "shadelab/shadow.h"
#include "student.h"

/* The shadow map of the last frame (depth texture, light camera). */
const shadow_map_t *lab05_shadow_map(void);

/* Binds the shadow map (units 0 and 1) and sets every uniform of pcf.glsl
 * on `shd` as the lit pass does. */
void lab05_bind_filter(app_t *app, const shd_t *shd);

/* The compare sampler the lab created and passed to configure_compare_sampler(). */
unsigned lab05_compare_sampler(void);

/* The light: unit vector towards it, and its angular diameter in degrees. */
void lab05_light(const par_set_t *params, vec3 direction, float *angular_size_deg);

/* Heights of the three plates (their undersides) and their x centres. */
#define LAB05_PLATES 3
extern const float lab05_plate_height[LAB05_PLATES], lab05_plate_x[LAB05_PLATES];

#endif
