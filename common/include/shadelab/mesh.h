/* mesh — triangle meshes on the CPU and the GPU.
 *
 * CPU meshes (mesh_cpu_t) are indexed triangle lists with per-vertex position,
 * normal and texture coordinate; they are what the oracles ray-cast against
 * and what edge adjacency is built from. Procedural shapes come from desc
 * structs whose zero fields take sensible defaults (a unit shape centred at the
 * origin). All shapes are wound counter-clockwise seen from outside, so their
 * geometric normals point out, and their vertex normals agree with them. */
#ifndef SHADELAB_MESH_H
#define SHADELAB_MESH_H

#include <stdbool.h>
#include <stdint.h>

#include <cglm/cglm.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct mesh_cpu_t {
    int vertex_count;
    int index_count; /* 3 per triangle */
    vec3 *positions;
    vec3 *normals;
    vec2 *uvs;
    uint32_t *indices;
} mesh_cpu_t;

typedef struct mesh_bounds_t {
    vec3 min, max;
} mesh_bounds_t;

/* Plane in y = 0 facing +y. size: edge lengths in x and z (default 1,1);
 * segments: subdivisions per side (default 1). */
typedef struct mesh_plane_desc_t {
    vec2 size;
    int segments;
} mesh_plane_desc_t;

/* Axis-aligned box centred at the origin; size default (1,1,1). Faces do not
 * share vertices (flat normals), but positions are welded by index for
 * adjacency when `welded` is true (then normals are averaged: use for shadow
 * volumes, not for shading). */
typedef struct mesh_box_desc_t {
    vec3 size;
    bool welded;
} mesh_box_desc_t;

/* UV sphere; radius default 0.5, slices default 32, stacks default 16. */
typedef struct mesh_sphere_desc_t {
    float radius;
    int slices, stacks;
} mesh_sphere_desc_t;

/* Torus around the y axis; radii default 0.35 (ring) and 0.15 (tube),
 * segments default 48 around the ring and 24 around the tube. */
typedef struct mesh_torus_desc_t {
    float ring_radius, tube_radius;
    int ring_segments, tube_segments;
} mesh_torus_desc_t;

/* Closed cylinder along y from -height/2 to height/2; radius default 0.5,
 * height default 1, slices default 32, capped (always). */
typedef struct mesh_cylinder_desc_t {
    float radius, height;
    int slices;
} mesh_cylinder_desc_t;

/* Tube around a (p, q) torus knot lying in the xz plane; p default 2 (turns
 * around the y axis), q default 3 (turns through the hole), radius default
 * 0.5 (the knot reaches 0.5 from the axis), tube_radius default 0.08,
 * segments default 256 along the knot and 16 around the tube. Its seam
 * vertices are duplicated (for uvs): weld for adjacency. */
typedef struct mesh_torus_knot_desc_t {
    int p, q;
    float radius, tube_radius;
    int segments, tube_segments;
} mesh_torus_knot_desc_t;

bool mesh_plane(mesh_cpu_t *out, const mesh_plane_desc_t *desc);
bool mesh_box(mesh_cpu_t *out, const mesh_box_desc_t *desc);
bool mesh_sphere(mesh_cpu_t *out, const mesh_sphere_desc_t *desc);
bool mesh_torus(mesh_cpu_t *out, const mesh_torus_desc_t *desc);
bool mesh_cylinder(mesh_cpu_t *out, const mesh_cylinder_desc_t *desc);
bool mesh_torus_knot(mesh_cpu_t *out, const mesh_torus_knot_desc_t *desc);

/* Loads the mesh of every node of the default scene (else scene 0, else all
 * root nodes) of a .gltf/.glb file (chosen by extension) into one mesh, in
 * world space: node matrices / TRS are applied, normals by the inverse
 * transpose, and mirrored nodes get their winding flipped so faces stay CCW
 * outside. Only TRIANGLES primitives are taken (others are skipped with a
 * warning); missing normals are computed (area-weighted), missing uvs are 0;
 * textures are not loaded. Implemented in gltf.cpp; link -ltinygltf -lstdc++.
 * out need not be initialised; arrays are malloc'ed (free with mesh_free).
 * Errors are logged with the path; returns false with out zeroed. */
bool mesh_load_gltf(mesh_cpu_t *out, const char *path);

/* Allocates an empty mesh with room for the given counts. */
bool mesh_alloc(mesh_cpu_t *out, int vertex_count, int index_count);
void mesh_free(mesh_cpu_t *mesh); /* safe on a zeroed mesh */

/* Applies a model matrix to positions and (by the inverse transpose) normals. */
void mesh_transform(mesh_cpu_t *mesh, const mat4 model);
/* Moves the mesh's bounding box's centre to the origin and scales it
 * uniformly so that its largest extent is `size` (a model shown in a
 * primitive's place, whatever its units). */
void mesh_fit_centred(mesh_cpu_t *mesh, float size);

/* Turns the mesh inside out: reverses every triangle's winding and negates
 * the normals (a box becomes a room seen from inside). */
void mesh_flip(mesh_cpu_t *mesh);

/* Appends src to dst (dst may be empty). */
bool mesh_append(mesh_cpu_t *dst, const mesh_cpu_t *src);

/* Per-vertex normals as the area-weighted mean of adjacent face normals. */
void mesh_compute_normals(mesh_cpu_t *mesh);

mesh_bounds_t mesh_bounds(const mesh_cpu_t *mesh);

/* Merges vertices closer than `tolerance` into one (the first of them) and
 * drops the triangles that collapse; normals are recomputed from the faces.
 * Procedural shapes duplicate their seam vertices for texture coordinates,
 * and glTF files split them at hard edges: weld before building edge
 * adjacency. */
bool mesh_weld(mesh_cpu_t *mesh, float tolerance);

/* A GPU mesh: one VAO with attributes 0 = position, 1 = normal, 2 = uv. */
typedef struct mesh_gpu_t {
    unsigned vao, vbo, ibo;
    int index_count;
} mesh_gpu_t;

bool mesh_upload(mesh_gpu_t *out, const mesh_cpu_t *mesh);
void mesh_draw(const mesh_gpu_t *mesh);
void mesh_gpu_free(mesh_gpu_t *mesh);

/* Draws one triangle that covers the viewport (no vertex buffer: the vertex
 * shader derives positions from gl_VertexID; see common/shaders/fullscreen.vert). */
void mesh_draw_fullscreen(void);

#ifdef __cplusplus
}
#endif
#endif
