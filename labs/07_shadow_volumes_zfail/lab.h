/* Lab 07 — what lab.c exposes to its graded tests (not student code). */
#ifndef LAB07_LAB_H
#define LAB07_LAB_H

#include "shadelab/app.h"
#include "student.h"

#define LAB07_FINITE_FAR 100.0f /* far_plane = finite / depth_clamp */

const vol_caster_t *lab07_caster(int index);
mesh_bounds_t lab07_caster_bounds(int index);

/* The light the parameters describe at the app's time. */
void lab07_light(const app_t *app, vol_light_t *out);

/* The near-plane rectangle of the frame's camera, in world space, in the
 * order needs_zfail() receives it. */
void lab07_near_rectangle(const app_t *app, vec3 out[4]);


#endif
