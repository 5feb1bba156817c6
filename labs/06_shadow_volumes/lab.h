/* Lab 06 — what lab.c exposes to the graded tests' producers (not student code). */
#ifndef LAB06_LAB_H
#define LAB06_LAB_H

#include "student.h"
#include "world.h"

/* The pixel probe: the volume faces the eye ray through the picked pixel
 * crosses closer than surface_t, in order. */
int lab06_probe(const app_t *app, float surface_t, lab06_crossing_t *out, int max);

/* Extrusion on the GPU: what shaders/extrude.geom emits for `mesh` (welded,
 * world space) drawn as GL_TRIANGLES_ADJACENCY with the neighbours `adj`
 * gives, under `light`, reaching `distance`: its triangles (3 vertices each,
 * in the order emitted) in world space, captured with transform feedback
 * into out (room for max vertices). Needs the lab's context. Returns the
 * number of vertices, or -1 with the reason in why. */
int lab06_gpu_extrude(const mesh_cpu_t *mesh, const vol_adjacency_t *adj, const vol_light_t *light, float distance,
                      vec4 *out, int max, char *why, int why_size);

#endif
