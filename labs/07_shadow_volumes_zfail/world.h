/* Lab 07 — the world (world.c): what the graded tests' judges may use. */
#ifndef LAB07_WORLD_H
#define LAB07_WORLD_H

#include "shadelab/app.h"
#include "shadelab/volume.h"

#define LAB07_FINITE_FAR 100.0f /* far_plane = finite / depth_clamp */

/* Caster i's world-space box (vol_caster_names order). */
mesh_bounds_t lab07_caster_bounds(const app_t *app, int index);

/* The light the parameters describe at the app's time. */
void lab07_light(const app_t *app, vol_light_t *out);

/* The near-plane rectangle of the frame's camera, in world space, in the
 * order needs_zfail() receives it. */
void lab07_near_rectangle(const app_t *app, vec3 out[4]);

#endif
