/* Lab 06 — what the producer (produce.c) and the judges share: the meshes
 * and lights the tests use, the definition-based references (half-edges,
 * facing, silhouettes), and the layout of the records between them. Both
 * halves build the same meshes from the same code; only the judge's count. */
#ifndef LAB06_CASES_H
#define LAB06_CASES_H

#include <stdbool.h>
#include <stdint.h>

#include "glstate.h"
#include "shadelab/gl.h"
#include "shadelab/volume.h"

enum { MESH_BOX, MESH_TORUS, MESH_KNOT, MESH_BUNNY, MESH_BIG_KNOT, MESH_COUNT };
extern const char *const mesh_names[MESH_COUNT];

/* A test mesh, welded, placed off the axes; the bunny from root/assets.
 * MESH_BIG_KNOT is the 100k-triangle knot of the lab's --bench. */
bool make_mesh(int which, const char *root, mesh_cpu_t *m);

/* The meshes that are not closed, for the refusal test: a box without one
 * face (4 open edges), a box with a fin on one edge (2 open, 1 shared by
 * three triangles), two tetrahedra sharing an edge (1 shared by four), and a
 * box with fins on three edges (6 open, 3 shared by three triangles: counts
 * that a message does not name by accident). */
#define BAD_MESHES 4
bool make_bad_mesh(int which, mesh_cpu_t *m);

/* The refusal test also gives build_adjacency a `why` of SMALL_WHY_SIZE
 * bytes (for bad mesh 0) inside a buffer of SMALL_WHY_BUFFER bytes filled
 * with SMALL_WHY_FILL: only the first SMALL_WHY_SIZE may change. */
#define SMALL_WHY_SIZE   12
#define SMALL_WHY_BUFFER 512
#define SMALL_WHY_FILL   0xA5

/* Three point lights (one below the meshes) and two directional ones; the
 * directional vectors are unit, as vol_light_t asks. */
#define LIGHT_CASES 5
extern const vol_light_t lights[LIGHT_CASES];

/* A directed half-edge a -> b of triangle tri, sortable by (a, b). */
typedef struct ref_half_t {
    uint32_t a, b;
    int tri;
} ref_half_t;

int cmp_half(const void *x, const void *y);
/* The mesh's half-edges, sorted (malloc'ed; *count = index count). */
ref_half_t *half_edges(const mesh_cpu_t *m, int *count);
/* The triangle that runs through a -> b, or -1. */
int find_half(const ref_half_t *h, int n, uint32_t a, uint32_t b);
/* Whether triangle tri runs through a -> b. */
bool tri_runs(const mesh_cpu_t *m, int tri, uint32_t a, uint32_t b);
/* The reference adjacency from the half-edges (adj allocated for m). */
void ref_adjacency(const mesh_cpu_t *m, const ref_half_t *h, int nh, vol_adjacency_t *adj);
/* n · (to the light), in double, and how sure its sign is (the cosine). */
double facing(const mesh_cpu_t *m, int tri, const vol_light_t *l, double *cosine);
/* The reference silhouette: directed edges a -> b of light-facing triangles
 * whose neighbour across the edge does not face the light. Edges where
 * either triangle is within 1e-4 of edge-on are ambiguous in float and go
 * to ambiguous instead. Returns the count, -1 if the mesh is not closed. */
int ref_silhouette(const mesh_cpu_t *m, const ref_half_t *h, int nh, const vol_light_t *l, ref_half_t *out,
                   ref_half_t *ambiguous, int *n_ambiguous);

/* The reference silhouette as segments (seg: room for nh), for the
 * extrusion tests; ref and amb are scratch of nh each. Returns the count. */
int ref_segments(const mesh_cpu_t *m, const ref_half_t *h, int nh, const vol_light_t *l, ref_half_t *ref,
                 ref_half_t *amb, vol_segment_t *seg);

/* The extrusion distances of the extrusion tests: none of them the lab's
 * default, so a hard-coded "far enough" shows. */
#define EXTRUDE_DISTANCES 3
extern const float extrude_distances[EXTRUDE_DISTANCES];

#endif
