/* rt — ray casting against triangle meshes (Embree 3).
 *
 * The oracles use it for ground truth (is this point in shadow? what does a
 * mirror ray see?), and the AO and PRT labs for their precomputation. */
#ifndef SHADELAB_RT_H
#define SHADELAB_RT_H

#include <stdbool.h>

#include "shadelab/img.h"
#include "shadelab/mesh.h"
#include "shadelab/scene.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct rt_scene_t rt_scene_t;

/* Builds a scene over a world-space mesh (copied). NULL on failure. */
rt_scene_t *rt_create(const mesh_cpu_t *world);
/* Builds one over a scene's visible objects (casters_only: only those that
 * cast shadows), remembering which object each triangle belongs to, so
 * that rt_trace can name the object hit and its colour. */
rt_scene_t *rt_create_scene(const scene_t *scene, bool casters_only);
void rt_destroy(rt_scene_t *scene);

/* True when anything lies on the segment origin + t * dir, t in (tnear, tfar). */
bool rt_occluded(rt_scene_t *scene, const vec3 origin, const vec3 dir, float tnear, float tfar);

/* Distance to the first hit (INFINITY when none); *triangle gets its index. */
float rt_intersect(rt_scene_t *scene, const vec3 origin, const vec3 dir, float tnear, float tfar, int *triangle);

/* What a ray hit (rt_trace). */
typedef struct rt_hit_t {
    float t;          /* distance along dir (in units of |dir|); INFINITY when nothing was hit */
    int triangle;     /* index into the world mesh's triangles */
    int object;       /* index into the scene's objects (rt_create_scene); -1 for rt_create */
    vec2 barycentric; /* (b1, b2): the hit is (1 - b1 - b2) p0 + b1 p1 + b2 p2 of the triangle */
    vec3 position;    /* world space, from the barycentrics */
    vec3 normal;      /* the vertex normals interpolated by the barycentrics, unit length */
    vec3 face_normal; /* the triangle's own normal (p1 - p0) x (p2 - p0), unit length */
    vec3 albedo;      /* the object's colour (rt_create_scene); 0 otherwise */
} rt_hit_t;

/* The first hit on origin + t * dir, t in (tnear, tfar): true and *hit
 * filled, or false (hit->t = INFINITY, hit->triangle = hit->object = -1). */
bool rt_trace(rt_scene_t *scene, const vec3 origin, const vec3 dir, float tnear, float tfar, rt_hit_t *hit);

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
