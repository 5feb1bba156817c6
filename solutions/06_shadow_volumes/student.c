/* Lab 06 — the solution. The worked code is the kit's own implementation in
 * common/src/volume_reference.c (library shadelab_volume, which the labs
 * after this one link); the solution build of this lab links it too. */
#include "student.h"

bool build_adjacency(const mesh_cpu_t *mesh, vol_adjacency_t *adj, char *why, int why_size) {
    return vol_build_adjacency(mesh, adj, why, why_size);
}

bool faces_light(const mesh_cpu_t *mesh, int triangle, const vol_light_t *light) {
    return vol_faces_light(mesh, triangle, light);
}

int find_silhouette(const mesh_cpu_t *mesh, const vol_adjacency_t *adj, const vol_light_t *light, vol_segment_t *out) {
    return vol_find_silhouette(mesh, adj, light, out);
}

int extrude_silhouette(const mesh_cpu_t *mesh, const vol_segment_t *edges, int count, const vol_light_t *light,
                       float distance, vec3 *out) {
    return vol_extrude_silhouette(mesh, edges, count, light, distance, out);
}

void ambient_pass_state(void) { vol_ambient_pass_state(); }

void stencil_pass(bool single_pass, vol_draw_fn draw_volumes, void *user) {
    vol_zpass_stencil(single_pass, draw_volumes, user);
}

void lit_pass_state(void) { vol_lit_pass_state(); }
