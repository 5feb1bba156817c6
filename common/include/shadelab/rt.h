/* rt — ray casting against triangle meshes (Embree 3).
 *
 * The oracles use it for ground truth (is this point in shadow?), and the AO
 * and PRT labs for their precomputation. */
#ifndef SHADELAB_RT_H
#define SHADELAB_RT_H

#include <stdbool.h>

#include "shadelab/mesh.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct rt_scene_t rt_scene_t;

/* Builds a scene over a world-space mesh (copied). NULL on failure. */
rt_scene_t *rt_create(const mesh_cpu_t *world);
void rt_destroy(rt_scene_t *scene);

/* True when anything lies on the segment origin + t * dir, t in (tnear, tfar). */
bool rt_occluded(rt_scene_t *scene, const vec3 origin, const vec3 dir, float tnear, float tfar);

/* Distance to the first hit (INFINITY when none); *triangle gets its index. */
float rt_intersect(rt_scene_t *scene, const vec3 origin, const vec3 dir, float tnear, float tfar, int *triangle);

#ifdef __cplusplus
}
#endif
#endif
