/* scene — a list of meshes placed in the world, drawn and ray-cast alike.
 *
 * Every lab that renders objects (and every oracle that checks it) needs the
 * same things: each object's CPU mesh, its GPU copy, a model matrix, a
 * colour, and whether it casts shadows. The oracles take the world-space
 * triangles from here, so they test exactly what was drawn. */
#ifndef SHADELAB_SCENE_H
#define SHADELAB_SCENE_H

#include <stdbool.h>

#include "shadelab/mesh.h"
#include "shadelab/shd.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SCENE_MAX_OBJECTS 64

typedef struct scene_object_t {
    const char *name;
    mesh_cpu_t mesh; /* object space */
    mesh_gpu_t gpu;
    mat4 model;
    vec3 color;
    bool caster; /* casts shadows (drawn in the light's depth pass) */
    bool hidden; /* skipped by drawing and ray casting */
} scene_object_t;

typedef struct scene_t {
    scene_object_t objects[SCENE_MAX_OBJECTS];
    int count;
    bool cpu_only; /* set before adding: keep meshes on the CPU (tests without a GL context) */
} scene_t;

/* Takes ownership of `mesh` (uploads it unless cpu_only); returns the object or NULL. */
scene_object_t *scene_add(scene_t *scene, const char *name, mesh_cpu_t *mesh, const mat4 model, const vec3 color,
                          bool caster);
void scene_destroy(scene_t *scene);
/* Replaces an object's mesh (taking *mesh over, as scene_add does, and
 * uploading it unless the scene is CPU-only); false, the old mesh kept and
 * *mesh freed, when the mesh is refused as scene_add refuses one (a value
 * that is not finite) or the upload fails. */
bool scene_set_mesh(scene_t *scene, scene_object_t *object, mesh_cpu_t *mesh);

/* Draws the visible objects with `shd` bound, setting u_model, u_normal_matrix
 * (mat4) and u_color. casters_only: the depth pass. */
void scene_draw(const scene_t *scene, const shd_t *shd, bool casters_only);
/* One object so (its uniforms set, then drawn), hidden or not: for labs
 * that pick a program per object. */
void scene_draw_object(const scene_object_t *object, const shd_t *shd);

/* All visible objects' triangles in world space, as one mesh. */
bool scene_world_mesh(const scene_t *scene, bool casters_only, mesh_cpu_t *out);

/* World-space bounds of the visible objects. */
mesh_bounds_t scene_bounds(const scene_t *scene, bool casters_only);
/* World-space bounds of one object, hidden or not. */
mesh_bounds_t scene_object_bounds(const scene_object_t *object);

#ifdef __cplusplus
}
#endif
#endif
