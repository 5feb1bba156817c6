/* Lab 10 — the world (world.c): what the graded tests' judges may use. */
#ifndef LAB10_WORLD_H
#define LAB10_WORLD_H

#include "shadelab/app.h"
#include "shadelab/env.h"

/* The items of the parameters the passes and the tests share. */
enum { OBJECT_SPHERE, OBJECT_SLAB, OBJECT_PRISM, OBJECT_MODEL, OBJECT_WATER, OBJECT_COUNT };
enum { MATERIAL_WATER, MATERIAL_CROWN, MATERIAL_FLINT, MATERIAL_DIAMOND, MATERIAL_CUSTOM };
enum { INTERFACES_SINGLE, INTERFACES_TWO };
enum { CHANNEL_ALL, CHANNEL_RED, CHANNEL_GREEN, CHANNEL_BLUE };

/* The scene: object 0 is the glass (the `object` parameter picks it); then
 * the ground and the test chart behind it. */
#define LAB10_GLASS  0
#define LAB10_GROUND 1
#define LAB10_CHART  2

/* Where the glass stands, and the water's surface (a plane at this height,
 * its normal +y: air above, water below). The sphere's radius; the slab's
 * size; the prism: a right isosceles triangle of legs LAB10_PRISM_LEG in
 * its object space's xz plane (the right angle at lab10_prism_corner,
 * one leg along +x facing +z, the other along -z facing -x, the
 * hypotenuse facing (+x, -z)), extruded +-LAB10_PRISM_HALF along y. */
extern const float lab10_glass_centre[3];
#define LAB10_WATER_Y       1.2f
#define LAB10_SPHERE_RADIUS 0.6f
extern const float lab10_slab_size[3];
#define LAB10_PRISM_LEG  1.1f
#define LAB10_PRISM_HALF 0.6f
extern const float lab10_prism_corner[2]; /* (x, z) of the right angle */

/* The test chart: a board in the plane z = LAB10_CHART_Z facing +z,
 * x in [-LAB10_CHART_HALF_W, +LAB10_CHART_HALF_W], y in [0, LAB10_CHART_H];
 * the ground: y = 0, |x|, |z| <= LAB10_GROUND_HALF. The same numbers are in
 * shaders/surroundings.glsl. */
#define LAB10_CHART_Z      -2.2f
#define LAB10_CHART_HALF_W 1.6f
#define LAB10_CHART_H      2.4f
#define LAB10_GROUND_HALF  7.0f

/* The glass's mesh in object space for the object the parameters ask for
 * (the model: --model or the bunny, scaled to the sphere's size), and its
 * model matrix (the `yaw` turn about its centre). */
bool lab10_glass_mesh(const app_t *app, mesh_cpu_t *mesh);
void lab10_glass_model(const app_t *app, mat4 model);
/* The point the surroundings' cube map is captured from: the glass's
 * centre (the water: the middle of its surface). */
void lab10_capture_point(const app_t *app, vec3 out);

/* The object's index of refraction n_d and Abbe number V: the material's,
 * or the `ior` and `abbe` parameters' for the custom one. */
void lab10_material(const app_t *app, float *ior, float *abbe);

#endif
