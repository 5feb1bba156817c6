/* Lab 01 — the world (world.c): what the graded tests' judges may use. */
#ifndef LAB01_WORLD_H
#define LAB01_WORLD_H

#include "shadelab/app.h"
#include "shadelab/light.h"

/* The light the parameters describe (type, direction or position/target). */
void lab01_light(const par_set_t *params, light_t *out);

/* The world-space box the light's matrices must enclose. */
mesh_bounds_t lab01_bounds(const scene_t *scene);

#endif
