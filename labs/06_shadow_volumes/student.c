/* Lab 06 — stencil shadow volumes, z-pass: your code (see student.h and the
 * README's "What you implement"). Each stub runs: until you fill it in, the
 * lab shows the scene without shadows. */
#include "student.h"

#include <stdio.h>
#include <stdlib.h>

#include "shadelab/gl.h"

bool build_adjacency(const mesh_cpu_t *mesh, vol_adjacency_t *adj, char *why, int why_size) {
    (void)mesh, (void)why, (void)why_size;
    /* TODO(lab): pair up the triangles' edges (sort or hash the half-edges by
     * their vertex pair), fill adj->edges, and refuse a mesh that is not
     * closed with the number of bad edges in `why` (snprintf). */
    adj->edge_count = 0;
    return true;
}

bool faces_light(const mesh_cpu_t *mesh, int triangle, const vol_light_t *light) {
    (void)mesh, (void)triangle, (void)light;
    /* TODO(lab): the geometric normal's dot product with the direction to the light. */
    return true;
}

int find_silhouette(const mesh_cpu_t *mesh, const vol_adjacency_t *adj, const vol_light_t *light, vol_segment_t *out) {
    (void)mesh, (void)adj, (void)light, (void)out;
    /* TODO(lab): the edges between a triangle that faces the light and one that does not. */
    return 0;
}

int extrude_silhouette(const mesh_cpu_t *mesh, const vol_segment_t *edges, int count, const vol_light_t *light,
                       float distance, vec3 *out) {
    (void)mesh, (void)edges, (void)count, (void)light, (void)distance, (void)out;
    /* TODO(lab): two triangles per edge, from the edge to its copy moved away from the light. */
    return 0;
}

void ambient_pass_state(void) { /* TODO(lab): the state of the ambient pass. */ }

void stencil_pass(bool single_pass, vol_draw_fn draw_volumes, void *user) {
    (void)single_pass, (void)draw_volumes, (void)user;
    /* TODO(lab): colour and depth writes off, stencil +1 / -1, then draw_volumes(user). */
}

void lit_pass_state(void) { /* TODO(lab): where the stencil is 0, at equal depth, added to the ambient image. */ }
