/* Lab 03 — the world (world.c): what the graded tests' judges may use. */
#ifndef LAB03_WORLD_H
#define LAB03_WORLD_H

#include "shadelab/app.h"

/* The point light's position the parameters describe (at the app's time). */
void lab03_light_position(const app_t *app, vec3 out);

#endif
