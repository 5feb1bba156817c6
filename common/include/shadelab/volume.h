/* volume — stencil shadow volumes: edge adjacency, silhouettes, extrusion.
 *
 * The types here are shared by lab 06, where students write these steps,
 * and by the labs after it, which build on them. The functions declared at
 * the end are the kit's own implementation; they live in a separate
 * library (shadelab_volume) that lab 06's handout is not linked against, so
 * its students write their own.
 *
 * Meshes are mesh_cpu_t triangle lists whose vertices are shared between
 * triangles (weld them first: mesh_weld). Triangle t is indices[3t .. 3t+2],
 * counter-clockwise seen from outside. */
#ifndef SHADELAB_VOLUME_H
#define SHADELAB_VOLUME_H

#include <stdbool.h>
#include <stdint.h>

#include <cglm/cglm.h>

#include "shadelab/dbg.h"
#include "shadelab/mesh.h"
#include "shadelab/par.h"
#include "shadelab/scene.h"
#include "shadelab/shd.h"

#ifdef __cplusplus
extern "C" {
#endif

/* An edge and the two triangles that share it. tri[0] runs through the
 * edge from v[0] to v[1]; in a closed, consistently wound mesh tri[1] runs
 * through it the other way. */
typedef struct vol_edge_t {
    uint32_t v[2];
    uint32_t tri[2];
} vol_edge_t;

typedef struct vol_adjacency_t {
    vol_edge_t *edges;
    int edge_count; /* a closed mesh of T triangles has 3T/2 edges */
    int capacity;   /* room in edges: the mesh's index count (3 per triangle) */
} vol_adjacency_t;

/* Allocates room for the edges of `mesh` (capacity = index_count). */
bool vol_adjacency_alloc(vol_adjacency_t *adj, const mesh_cpu_t *mesh);
void vol_adjacency_free(vol_adjacency_t *adj);

/* A light as the volumes see it. */
typedef struct vol_light_t {
    bool directional;
    vec3 vector; /* directional: unit vector towards the light; point: the light's position */
} vol_light_t;

/* A silhouette edge, from v[0] to v[1] in the order in which the triangle
 * that faces the light runs through it. */
typedef struct vol_segment_t {
    uint32_t v[2];
} vol_segment_t;

/* The vertices of one extruded silhouette edge: two triangles. */
#define VOL_VERTICES_PER_EDGE 6

/* A callback that draws the shadow volumes once, with whatever state is set. */
typedef void (*vol_draw_fn)(void *user);

/* ---- casters, buffers and views of the shadow-volume labs ---------------- */

/* VOL_SCENE_MODE of common/shaders/volume_scene.frag, the scene's passes
 * (one program each: compile it with "#define VOL_SCENE_MODE n"). */
enum {
    VOL_SCENE_AMBIENT = 0,      /* the ambient pass: the ambient term, display-encoded */
    VOL_SCENE_LIT = 1,          /* the lit pass: what the light adds to the display value */
    VOL_SCENE_MASK_AMBIENT = 2, /* the mask's ambient pass: 0.25 */
    VOL_SCENE_MASK_LIT = 3,     /* the mask's lit pass: + 0.75 */
    VOL_SCENE_NO_SHADOWS = 4,   /* ambient + light everywhere */
    VOL_SCENE_FLAT = 5,         /* u_flat (colour and opacity) */
    VOL_SCENE_EMISSIVE = 6,     /* u_color as it is (the bulb) */
};

/* How a lab builds adjacency: the student's function or the kit's. */
typedef bool (*vol_adjacency_fn)(const mesh_cpu_t *mesh, vol_adjacency_t *adj, char *why, int why_size);

/* A caster: its scene object (drawn and ray-cast) and the same triangles
 * in world space with shared vertices merged, which the volumes are built
 * from, so silhouettes follow exactly what is drawn; this frame's
 * silhouette and where its volume lies in the frame's vertex buffer. */
typedef struct vol_caster_t {
    const char *name;
    scene_object_t *object;
    mesh_cpu_t mesh;
    vol_adjacency_t adj;
    vol_segment_t *silhouette; /* room for adj.edge_count */
    int silhouette_count;
    int first_vertex, vertex_count;
} vol_caster_t;

/* Welds a world-space copy of `drawn` placed by `model` and builds its
 * adjacency with `build`; a mesh that is not closed is refused with a
 * message naming the caster and build's reason. */
bool vol_caster_init(vol_caster_t *caster, const char *name, const mesh_cpu_t *drawn, const mat4 model,
                     vol_adjacency_fn build);
void vol_caster_free(vol_caster_t *caster);

/* The casters of the shadow-volume labs, in this order: a unit box, a torus
 * (ring 0.62, tube 0.2), a (2, 3) torus knot and a model (the bunny). */
#define VOL_CASTERS 4
extern const char *const vol_caster_names[VOL_CASTERS];

typedef struct vol_placement_t {
    vec3 position;
    float yaw, tilt; /* degrees about y, then about x */
} vol_placement_t;

/* Makes the casters (a unit box, a torus, a (2, 3) torus knot and `model`),
 * places them and adds each to the scene as a caster named
 * vol_caster_names[i]: a lab world's part (no adjacency yet). Takes
 * ownership of `model`. */
bool vol_add_caster_objects(scene_t *scene, const vol_placement_t place[VOL_CASTERS], mesh_cpu_t *model);

/* The scene's caster i (found by name), or NULL. */
scene_object_t *vol_caster_object(scene_t *scene, int i);

/* Prepares each caster of the scene for its volume with `build` (refusing
 * open meshes, see vol_caster_init): the lab's part, in its init.
 * model_path: the --model file in the bunny's place (NULL: the bunny), so
 * that a refusal names the file the user gave. */
bool vol_casters_init(vol_caster_t casters[VOL_CASTERS], scene_t *scene, const char *model_path,
                      vol_adjacency_fn build);

/* Shows the casters whose boolean parameter (named as the caster) is on and
 * hides the others. */
void vol_show_casters(scene_t *scene, const par_set_t *params);

/* The frame's volume vertices on the GPU: `components` 3 (w = 1) or 4
 * (homogeneous, w = 0 at infinity) floats per vertex at attribute 0, as
 * common/shaders/volume.vert reads them. */
typedef struct vol_buffer_t {
    unsigned vao, vbo;
    int components;
} vol_buffer_t;
bool vol_buffer_create(vol_buffer_t *buffer, int components);
void vol_buffer_upload(vol_buffer_t *buffer, const float *vertices, int count);
void vol_buffer_draw(const vol_buffer_t *buffer, int first, int count);
void vol_buffer_destroy(vol_buffer_t *buffer);

/* A count returned by student code, checked against the room it had: out
 * of 0..max it is reported (once per run) and 0 is used instead. */
int vol_checked_count(int n, int max, const char *what);

/* The GL state the labs return to between passes (student code may leave
 * any): depth test GL_LESS with writes, colour writes, no stencil test,
 * blending or culling. */
void vol_default_state(void);

/* Draws the scene with volume_scene.frag compiled for one pass: the
 * camera's matrix, the light's uniforms for lighting.glsl, every visible
 * object. Nothing when shd is NULL (it did not compile). */
void vol_draw_scene(const scene_t *scene, const shd_t *shd, const mat4 view_proj, const vol_light_t *light,
                    const vec3 eye);

/* The light of the parameters light_type (point / directional),
 * light_position, azimuth, elevation and animate at time t (seconds). */
void vol_light_from_params(const par_set_t *params, double t, vol_light_t *out);

/* Draws the scene in one flat colour with blending, at its own depth (the
 * counts view tints the visible surfaces through it). */
typedef void (*vol_flat_fn)(void *user, const vec4 rgba);

/* The stencil counts over the image: each visible pixel tinted by its
 * count (0, 1, 2, 3+, or wrapped below 0), a legend along the bottom of
 * `rect` and a title above it. */
void vol_draw_counts(dbg_t *dbg, dbg_rect_t rect, vol_flat_fn draw_flat, void *user, const char *title);

/* ---- the kit's implementation (library shadelab_volume) -----------------
 * Lab 06's solution (solutions/06_shadow_volumes/student.c), compiled with
 * these names: what lab 06's students write, for the labs after it. */

bool vol_build_adjacency(const mesh_cpu_t *mesh, vol_adjacency_t *adj, char *why, int why_size);
bool vol_faces_light(const mesh_cpu_t *mesh, int triangle, const vol_light_t *light);
int vol_find_silhouette(const mesh_cpu_t *mesh, const vol_adjacency_t *adj, const vol_light_t *light,
                        vol_segment_t *out);
int vol_extrude_silhouette(const mesh_cpu_t *mesh, const vol_segment_t *edges, int count, const vol_light_t *light,
                           float distance, vec3 *out);
void vol_ambient_pass_state(void);
void vol_zpass_stencil(bool single_pass, vol_draw_fn draw_volumes, void *user);
void vol_lit_pass_state(void);

#ifdef __cplusplus
}
#endif
#endif
