/* Lab 09 — the world (world.c): what the graded tests' judges may use. */
#ifndef LAB09_WORLD_H
#define LAB09_WORLD_H

#include "shadelab/app.h"
#include "shadelab/env.h"

/* The items of the parameters the passes and the tests share. */
enum { OBJECT_SPHERE, OBJECT_TORUS, OBJECT_MODEL, OBJECT_ELLIPSOID, OBJECT_COUNT };
enum { SHADING_PER_PIXEL, SHADING_PER_VERTEX };
enum { SOURCE_ENVIRONMENT, SOURCE_PROBE, SOURCE_BOX, SOURCE_DYNAMIC };
enum { DENSITY_COARSE, DENSITY_MEDIUM, DENSITY_FINE };

/* The scene: object 0 is the mirror (the `object` parameter picks it);
 * the others are the courtyard (floor, four walls) and the ordinary objects
 * near the mirror. */
#define LAB09_MIRROR 0
#define LAB09_MOON   9 /* the last: it circles the mirror (`orbit`) */

/* Where the mirror stands, its size, and the probe: the point at the
 * courtyard's centre that the `probe` and `box` sources were captured
 * from. The box is the courtyard's inside — the proxy the box projection
 * intersects: its floor and walls, and a lid so high that the sky keeps
 * its direction. */
#define LAB09_MIRROR_RADIUS 0.55f
extern const float lab09_mirror_centre[3];
extern const float lab09_probe[3];
extern const float lab09_box_min[3], lab09_box_max[3];

/* The mirror's mesh in object space for the object and density the
 * parameters ask for (the model: --model or the bunny, scaled to the
 * mirror's size), and its model matrix at time `seconds` (the spin). */
bool lab09_mirror_mesh(const app_t *app, mesh_cpu_t *mesh);
void lab09_mirror_model(const app_t *app, double seconds, mat4 model);

/* The ordinary objects' shading, as objects.frag does it: albedo times a
 * faint checker of 0.5-unit cells, lit by a key light and a sky fill; the
 * radiance (linear, before the display). The ray-traced reference uses it
 * for what a mirror ray hits. */
void lab09_shade(const vec3 albedo, const vec3 position, const vec3 normal, vec3 out);

/* The courtyard's axes (room_yaw: a turn about y): the box's orientation
 * for box_project_oriented(). */
void lab09_room(const app_t *app, mat3 axes);

/* Texels per side of the dynamic and probe cube maps (`cube_size`). */
int lab09_cube_size(const app_t *app);

#endif
