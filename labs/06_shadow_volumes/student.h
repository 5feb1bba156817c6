/* Lab 06 — stencil shadow volumes, z-pass: the functions you write in
 * student.c. The types (vol_edge_t, vol_adjacency_t, vol_light_t,
 * vol_segment_t) are in common/include/shadelab/volume.h.
 *
 * Meshes are welded: triangles share their vertices, so an edge is a pair of
 * vertex indices. Triangle t is mesh->indices[3t], [3t+1], [3t+2],
 * counter-clockwise seen from outside. Positions are in world space. */
#ifndef LAB06_STUDENT_H
#define LAB06_STUDENT_H

#include <stdbool.h>

#include "shadelab/volume.h"

/* (1) Edge adjacency: every edge of the mesh once, with the two triangles
 * that share it, into adj->edges (room for adj->capacity edges; set
 * adj->edge_count). edge.tri[0] must run through the edge from edge.v[0] to
 * edge.v[1]. A mesh that is not closed — an edge used by one triangle only,
 * or by more than two — is refused: return false and write into `why` how
 * many such edges there are, in digits: their total, or both the number of
 * edges with one triangle and the number with more than two (at most
 * why_size bytes, the terminating NUL included: cut a longer message). */
bool build_adjacency(const mesh_cpu_t *mesh, vol_adjacency_t *adj, char *why, int why_size);

/* (2a) Whether triangle `triangle` faces the light (REFERENCE: n·(l − v0) > 0
 * for a point light at l, n·d > 0 for a directional light towards d, with n
 * the triangle's geometric normal). */
bool faces_light(const mesh_cpu_t *mesh, int triangle, const vol_light_t *light);

/* (2b) The silhouette for this light: the edges whose two triangles disagree
 * about facing it, each written as the triangle that faces the light runs
 * through it. `out` has room for adj->edge_count segments. Returns how many. */
int find_silhouette(const mesh_cpu_t *mesh, const vol_adjacency_t *adj, const vol_light_t *light, vol_segment_t *out);

/* (3) The sides of the shadow volume: each silhouette edge a -> b becomes a
 * quad of two triangles (VOL_VERTICES_PER_EDGE vertices per edge, written to
 * out in order) reaching from the edge to its copy moved `distance` away
 * from the light, wound so that the quad faces out of the volume. Returns
 * the number of vertices written. */
int extrude_silhouette(const mesh_cpu_t *mesh, const vol_segment_t *edges, int count, const vol_light_t *light,
                       float distance, vec3 *out);

/* (4) The z-pass passes: the GL state of each. The lab draws the scene after
 * ambient_pass_state() and after lit_pass_state(); stencil_pass() sets its
 * state and calls draw_volumes(user) itself — once or twice. Each sets all
 * of the state listed here for its pass, whatever state GL was left in.
 *
 *   ambient:  colour and depth written, depth test on, no stencil, no blending.
 *   stencil:  colour and depth writes off, depth test on; front faces of the
 *             volumes +1 and back faces -1 where the depth test passes, either
 *             in two draws with face culling (single_pass false) or in one
 *             draw with separate front/back operations that wrap (true).
 *   lit:      only where the stencil is 0, only the visible surfaces (depth
 *             equal), added to the ambient image; the stencil left as the
 *             stencil pass made it (the counts view reads it afterwards).
 *
 * The lab clears the stencil to 0 before the stencil pass, so a pixel's count
 * starts at 0 (8 bits: 0..255). */
void ambient_pass_state(void);
void stencil_pass(bool single_pass, vol_draw_fn draw_volumes, void *user);
void lit_pass_state(void);

/* (5) Going further (graded): shaders/extrude.geom, a geometry shader that
 * does (2b) and (3) on the GPU when extrusion=gpu. The lab draws each caster
 * as GL_TRIANGLES_ADJACENCY, the shader running once per triangle with six
 * world-space vertices gl_in[0..5].gl_Position (w = 1): the triangle is
 * gl_in[0], gl_in[2], gl_in[4] (as the mesh winds it), and gl_in[1],
 * gl_in[3], gl_in[5] are the third vertices of its neighbours across the
 * edges 0-2, 2-4 and 4-0. Uniforms: u_light (xyz and w = 1: a point light
 * at xyz; w = 0: a directional light towards the unit vector xyz, as
 * vol_light_t), u_distance, u_view_proj. It emits, for each silhouette edge
 * among the triangle's three, the quad that extrude_silhouette() makes of
 * it — each edge once in all, though both of its triangles run the shader
 * — as two triangles one after the other (a triangle_strip of four
 * vertices, then EndPrimitive()), gl_Position = u_view_proj * vec4(corner,
 * 1.0). Nothing else (no caps). */

#endif
