/* Lab 02 — the world (world.c): what the graded tests' judges may use. */
#ifndef LAB02_WORLD_H
#define LAB02_WORLD_H

#include "shadelab/app.h"
#include "shadelab/light.h"

/* The `method` parameter's items, in order. */
enum { M_NONE, M_CONSTANT, M_SLOPE, M_NORMAL, M_POLYGON, M_FRONT, M_RECOMMENDED, M_RECEIVER, M_COUNT };

/* The directional light the parameters describe. */
void lab02_light(const par_set_t *params, light_t *out);

#endif
