/* Lab 05 — the world (world.c): what the graded tests' judges may use. */
#ifndef LAB05_WORLD_H
#define LAB05_WORLD_H

#include "shadelab/app.h"
#include "shadelab/light.h"

/* The items of the `method` parameter, in order. */
enum { M_HARD, M_HARDWARE, M_GRID, M_POISSON, M_PCSS, M_COUNT };

/* The light: unit vector towards it, and its angular diameter in degrees. */
void lab05_light(const par_set_t *params, vec3 direction, float *angular_size_deg);

/* The light's camera for the shadow map (fitted to the scene), and the
 * map's size in texels. */
int lab05_light_camera(const app_t *app, mat4 view, mat4 proj);

/* Heights of the three plates (their undersides) and their x centres. */
#define LAB05_PLATES 3
extern const float lab05_plate_height[LAB05_PLATES], lab05_plate_x[LAB05_PLATES];

/* The lab's fixed Poisson disk of LAB05_POISSON points in the unit disk
 * (rejection sampling with a minimum distance from a fixed seed): what
 * u_poisson holds. */
#define LAB05_POISSON 32
void lab05_poisson_disk(vec2 disk[LAB05_POISSON]);

#endif
