/* volume — stencil shadow volumes: edge adjacency, silhouettes, extrusion.
 *
 * The types here are shared by lab 06, where students write these steps,
 * and by the labs after it, which build on them. The functions declared at
 * the end are the kit's own implementation; they live in a separate
 * library (shadelab_volume) that lab 06's handout is not linked against, so
 * its students write their own.
 *
 * Meshes are mesh_cpu_t triangle lists whose vertices are shared between
 * triangles (weld them first: mesh_weld). Triangle t is indices[3t .. 3t+2],
 * counter-clockwise seen from outside. */
#ifndef SHADELAB_VOLUME_H
#define SHADELAB_VOLUME_H

#include <stdbool.h>
#include <stdint.h>

#include <cglm/cglm.h>

#include "shadelab/mesh.h"

#ifdef __cplusplus
extern "C" {
#endif

/* An edge and the two triangles that share it. tri[0] runs through the
 * edge from v[0] to v[1]; in a closed, consistently wound mesh tri[1] runs
 * through it the other way. */
typedef struct vol_edge_t {
    uint32_t v[2];
    uint32_t tri[2];
} vol_edge_t;

typedef struct vol_adjacency_t {
    vol_edge_t *edges;
    int edge_count; /* a closed mesh of T triangles has 3T/2 edges */
    int capacity;   /* room in edges: the mesh's index count (3 per triangle) */
} vol_adjacency_t;

/* Allocates room for the edges of `mesh` (capacity = index_count). */
bool vol_adjacency_alloc(vol_adjacency_t *adj, const mesh_cpu_t *mesh);
void vol_adjacency_free(vol_adjacency_t *adj);

/* A light as the volumes see it. */
typedef struct vol_light_t {
    bool directional;
    vec3 vector; /* directional: unit vector towards the light; point: the light's position */
} vol_light_t;

/* A silhouette edge, from v[0] to v[1] in the order in which the triangle
 * that faces the light runs through it. */
typedef struct vol_segment_t {
    uint32_t v[2];
} vol_segment_t;

/* The vertices of one extruded silhouette edge: two triangles. */
#define VOL_VERTICES_PER_EDGE 6

/* A callback that draws the shadow volumes once, with whatever state is set. */
typedef void (*vol_draw_fn)(void *user);

/* ---- the kit's implementation (library shadelab_volume) ----------------- */

bool vol_build_adjacency(const mesh_cpu_t *mesh, vol_adjacency_t *adj, char *why, int why_size);
bool vol_faces_light(const mesh_cpu_t *mesh, int triangle, const vol_light_t *light);
int vol_find_silhouette(const mesh_cpu_t *mesh, const vol_adjacency_t *adj, const vol_light_t *light,
                        vol_segment_t *out);
/* The point `v` moved `distance` away from the light. */
void vol_extrude_point(const vec3 v, const vol_light_t *light, float distance, vec3 out);
int vol_extrude_silhouette(const mesh_cpu_t *mesh, const vol_segment_t *edges, int count, const vol_light_t *light,
                           float distance, vec3 *out);
void vol_ambient_pass_state(void);
void vol_zpass_stencil(bool single_pass, vol_draw_fn draw_volumes, void *user);
void vol_lit_pass_state(void);

#ifdef __cplusplus
}
#endif
#endif
