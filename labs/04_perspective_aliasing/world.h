/* Lab 04 — the world (world.c): what the graded tests' judges may use. */
#ifndef LAB04_WORLD_H
#define LAB04_WORLD_H

#include "shadelab/app.h"
#include "shadelab/light.h"

/* The items of the `method` and `light_case` parameters, in order. */
enum { M_UNIFORM, M_CASCADES, M_LISPSM, M_BOTH };
enum { L_CUSTOM, L_BEHIND, L_FACING, L_PARALLEL };

/* The light the parameters describe (direction towards it). */
void lab04_light(const par_set_t *params, vec3 direction);

/* The eye's view range used for the splits. */
#define LAB04_NEAR 0.3f
#define LAB04_FAR  100.0f

#endif
