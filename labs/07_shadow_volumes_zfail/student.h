/* Lab 07 — shadow volumes, z-fail: the functions you write in student.c.
 * Adjacency, silhouettes and the z-pass passes are lab 06's, here given by
 * the kit (shadelab/volume.h: vol_find_silhouette, vol_zpass_stencil, ...).
 *
 * Volume vertices are homogeneous (vec4): w = 1 for ordinary points, w = 0
 * for points at infinity, (x, y, z, 0) being the direction (x, y, z). Meshes
 * are welded and in world space; triangle t is mesh->indices[3t .. 3t+2],
 * counter-clockwise seen from outside. */
#ifndef LAB07_STUDENT_H
#define LAB07_STUDENT_H

#include <stdbool.h>

#include "shadelab/volume.h"

/* (2a) Vertex v moved to infinity away from the light (REFERENCE): the
 * homogeneous point (v - l, 0) for a point light at l, (-d, 0) for a
 * directional light towards d. */
void point_at_infinity(const vec3 v, const vol_light_t *light, vec4 out);

/* (2b) The sides of the volume, reaching to infinity: for each silhouette
 * edge a -> b (as the light-facing triangle runs through it) two triangles
 * (VOL_VERTICES_PER_EDGE vertices, in edge order) from the edge to its ends
 * at infinity, facing out of the volume. Returns the vertices written. */
int extrude_to_infinity(const mesh_cpu_t *mesh, const vol_segment_t *edges, int count, const vol_light_t *light,
                        vec4 *out);

/* (1) The caps that close the volume: the near cap is the caster's
 * light-facing triangles as they are (w = 1); the far cap is every other
 * triangle with its vertices at infinity. Both keep the mesh's winding, so
 * they face out of the volume. "Light-facing" must mean what it means for
 * the silhouette (the kit's vol_faces_light(), lab 06's test), or caps and
 * sides do not meet. 3 vertices per triangle; each returns how many it
 * wrote (out has room for all the mesh's triangles). */
int near_cap(const mesh_cpu_t *mesh, const vol_light_t *light, vec4 *out);
int far_cap(const mesh_cpu_t *mesh, const vol_light_t *light, vec4 *out);

/* (2c) A perspective projection (OpenGL clip conventions, as glm_perspective)
 * whose far plane is at infinity, so that the far caps are never clipped:
 * fovy in radians, aspect = width / height. */
void infinite_perspective(float fovy, float aspect, float znear, mat4 out);

/* (3) The z-fail stencil pass: colour and depth writes off, depth test on;
 * where the depth test FAILS (the face is behind the visible surface) back
 * faces add 1 and front faces subtract 1. Two draws with culling
 * (single_pass false) or one with separate, wrapping front/back operations.
 * It may be called in any GL state, so it sets all the state it relies on,
 * and it adds to the counts already in the stencil buffer (in mixed mode the
 * z-pass casters' counts are there): it does not clear it. */
void zfail_stencil(bool single_pass, vol_draw_fn draw_volumes, void *user);

/* (4) Mixed mode: whether z-pass could be wrong for this caster's volume —
 * the eye inside it, or the near plane cutting it — so that z-fail is needed.
 * near[4] are the corners of the near-plane rectangle in world space, in order
 * around it (bottom-left, bottom-right, top-right, top-left on screen), eye the
 * camera position, bounds the caster's world-space box. It may say true when
 * z-pass would have worked (it costs only speed) but must not say false when
 * it would not. */
bool needs_zfail(const mesh_bounds_t *bounds, const vol_light_t *light, const vec3 eye, const vec3 near[4]);

/* (5, going further) The light's scissor rectangle. A point light at
 * light_pos (world space) that reaches only `radius` units lights nothing
 * outside that ball, so its stencil and lit passes can be cut to the pixels
 * the ball can cover on screen. view and proj are the eye's matrices (proj
 * a symmetric perspective, as glm_perspective() or infinite_perspective()
 * make it; its far plane does not matter here), znear the eye's near
 * distance, width x height the viewport.
 *
 * rect[4] = x, y, w, h in window coordinates as glScissor() takes them:
 * pixels counted from the bottom-left corner, pixel (i, j) covering
 * [i, i + 1] x [j, j + 1]. With z the eye-space depth (the eye looks down
 * -z, the near plane is z = -znear):
 *   - the ball wholly in front of the near plane (all of it at z <= -znear):
 *     the smallest such rectangle holding every pixel that the ball's
 *     projection touches, cut to the viewport;
 *   - the ball reaching the near plane (part of it at z > -znear, part in
 *     front): its projection is no ellipse any more; the whole viewport is
 *     right (a smaller rectangle is right too if it still holds every pixel
 *     of the part in front of the near plane);
 *   - the ball wholly behind the near plane, or a rectangle that is empty
 *     once cut to the viewport: nothing to light.
 * Returns true with rect set when there are pixels to light; false, with
 * rect = (0, 0, 0, 0), when there are none. */
bool light_scissor(const vec3 light_pos, float radius, const mat4 view, const mat4 proj, float znear, int width,
                   int height, int rect[4]);

#endif
