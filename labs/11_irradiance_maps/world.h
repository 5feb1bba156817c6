/* Lab 11 — the world (world.c): what the graded tests' judges may use. */
#ifndef LAB11_WORLD_H
#define LAB11_WORLD_H

#include "shadelab/app.h"
#include "shadelab/env.h"

/* The items of the parameters the passes and the tests share. */
enum { OBJECT_SPHERES, OBJECT_BUNNY, OBJECT_MODEL };
enum { METHOD_MAP, METHOD_SH9, METHOD_SH };
enum { LIGHTING_ENVIRONMENT, LIGHTING_DIRECTIONAL, LIGHTING_BOTH };
enum { FINISH_MATTE, FINISH_GLOSSY };

/* The row of spheres: five of this radius, LAB11_SPHERE_GAP apart along x
 * around the origin; the first three matte, the last two glossy. The bunny
 * and the model stand alone at the origin, as large as a sphere pair. */
#define LAB11_SPHERES       5
#define LAB11_SPHERE_RADIUS 0.45f
#define LAB11_SPHERE_GAP    1.1f
#define LAB11_GLOSSY_FIRST  3
extern const float lab11_sphere_albedo[LAB11_SPHERES][3];

/* The glossy chain: a cube of face size LAB11_GLOSSY_SIZE whose level 0
 * is the environment and level k (1..LAB11_GLOSSY_LEVELS - 1, face size
 * LAB11_GLOSSY_SIZE >> k) the environment through a normalised Phong lobe
 * of exponent lab11_glossy_exponent(k) = 4^(6 - k - 1): 256, 64, 16, 4, 1. */
#define LAB11_GLOSSY_SIZE   64
#define LAB11_GLOSSY_LEVELS 6
float lab11_glossy_exponent(int level);

/* Texels per side: the brute force's input (`input`) and the irradiance
 * map (`map_size`). */
int lab11_input_size(const app_t *app);
int lab11_map_size(const app_t *app);

/* Object k's model matrix at time `seconds`: its place, turned about y by
 * `yaw` plus `spin` degrees per second. */
void lab11_object_model(const app_t *app, int k, double seconds, mat4 model);
/* Whether object k is glossy (the last two spheres; the bunny and the
 * model by `finish`). */
bool lab11_object_glossy(const app_t *app, int k);

#endif
