/* shadow — the machinery every shadow-map lab shares: the depth texture and
 * its framebuffer, the light camera, the depth pass, binding for lookups and
 * the debug view of the map.
 *
 * The light camera itself is lab 01's exercise; labs after it fit it with
 * shadow_fit_directional(). */
#ifndef SHADELAB_SHADOW_H
#define SHADELAB_SHADOW_H

#include <stdbool.h>

#include <cglm/cglm.h>

#include "shadelab/dbg.h"
#include "shadelab/mesh.h"
#include "shadelab/scene.h"
#include "shadelab/shd.h"
#include "shadelab/tex.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct shadow_map_t {
    tex_t depth;
    fbo_t fbo;
    int size;
    unsigned format; /* GL_DEPTH_COMPONENT16, 24 or 32F */
    mat4 view, proj, view_proj;
    float znear, zfar; /* of proj */
    bool orthographic;
    int layer; /* a map of a shadow_array_t: its layer of `depth` (which the array owns) */
} shadow_map_t;

/* (Re)creates the map when its size or depth format changes; 0 format = 24 bit. */
bool shadow_map_resize(shadow_map_t *map, int size, unsigned format);
void shadow_map_destroy(shadow_map_t *map);

/* Several maps of one size in the layers of one depth array texture: a
 * shader that picks a map per fragment (cascades) reads it with one
 * sampler2DArray look-up, where one sampler per map costs a branch per map
 * (a software renderer runs every branch). maps[i] are ordinary maps for
 * shadow_map_set_camera, _render and _show, whose `depth` is the shared
 * array; free them with shadow_array_destroy, not shadow_map_destroy. */
#define SHADOW_ARRAY_MAX 4
typedef struct shadow_array_t {
    tex_t depth; /* TEX_DEPTH_ARRAY, nearest, white border */
    shadow_map_t maps[SHADOW_ARRAY_MAX];
    int count, size;
    unsigned format;
} shadow_array_t;

/* (Re)creates the array when its count, size or format changes (0 format = 24 bit). */
bool shadow_array_resize(shadow_array_t *array, int count, int size, unsigned format);
void shadow_array_destroy(shadow_array_t *array);

/* Sets the light camera and derives view_proj, near/far and whether it is
 * orthographic. */
void shadow_map_set_camera(shadow_map_t *map, const mat4 view, const mat4 proj);

/* The depth pass: binds the map, clears it and draws the scene's casters
 * with `depth_prog` (u_view_proj, u_model). GL state such as polygon offset
 * or culling is the caller's. */
void shadow_map_render(const shadow_map_t *map, const scene_t *scene, const shd_t *depth_prog);

/* Binds the map to a texture unit and sets u_shadow_map and u_light_view_proj. */
void shadow_map_bind(const shadow_map_t *map, const shd_t *prog, int unit);

/* Shows the map's depth, linearised, in a rect of the bound target. */
void shadow_map_show(const shadow_map_t *map, dbg_t *dbg, dbg_rect_t rect);

/* A tight light camera for a directional light (unit vector towards it):
 * looks along -direction at the box's centre, orthographic, enclosing the
 * box's eight corners. */
void shadow_fit_directional(const vec3 direction, const mesh_bounds_t *bounds, mat4 view, mat4 proj);

#ifdef __cplusplus
}
#endif
#endif
