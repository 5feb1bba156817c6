/* rt — ray casting against triangle meshes (Embree 3).
 *
 * The oracles use it for ground truth (is this point in shadow?), and the AO
 * and PRT labs for their precomputation. */
#ifndef SHADELAB_RT_H
#define SHADELAB_RT_H

#include <stdbool.h>

#include "shadelab/img.h"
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

/* World-space position of pixel (x, y) (top-left origin, pixel centre) of a
 * width x height image with window depth `depth` in [0, 1]. */
void rt_unproject(const mat4 inv_view_proj, int x, int y, float depth, int width, int height, vec3 out);

/* Ground truth for shadows: for every pixel of a depth buffer (1 channel,
 * top row first) seen through inv_view_proj, casts a ray from the visible
 * point to the light. out: 1 = lit, 0 = shadowed, -1 = background (depth 1).
 * directional: dir_or_pos is the unit vector towards the light; else the
 * light's position. */
bool rt_shadow_mask(rt_scene_t *scene, const img_t *depth, const mat4 inv_view_proj, bool directional,
                    const vec3 dir_or_pos, img_t *out);

#ifdef __cplusplus
}
#endif
#endif
