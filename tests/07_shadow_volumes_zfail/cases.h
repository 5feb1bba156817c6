/* Lab 07 — what the producer (produce.c) and the judges share: the test
 * meshes and lights, and the layout of the records between them. */
#ifndef LAB07_CASES_H
#define LAB07_CASES_H

#include <stdbool.h>

#include "glstate.h"
#include "shadelab/gl.h"
#include "shadelab/volume.h"

enum { MESH_BOX, MESH_TORUS, MESH_BUNNY, MESHES };
extern const char *const mesh_names[MESHES];

/* A test mesh, welded, placed off the axes; the bunny from root/assets. */
bool make_mesh(int which, const char *root, mesh_cpu_t *m);

#define LIGHTS 3
extern const vol_light_t lights[LIGHTS];

/* One needs_zfail() call ("needs_zfail"): its arguments and its answer. */
typedef struct zfail_case_t {
    mesh_bounds_t bounds;
    vol_light_t light;
    vec3 eye, near[4];
    int answer;
} zfail_case_t;

/* ---- the z-fail pass's GL state ------------------------------------------------- */

/* zfail_stencil() runs once from each start state of glstate.h, the
 * stencil buffer cleared to STENCIL_BEFORE first: in mixed mode it holds
 * the z-pass casters' counts, which the z-fail pass adds to. */
#define STENCIL_BEFORE 0x25

/* ---- needs_zfail ----------------------------------------------------------------- */

/* The most needs_zfail() cases one request carries. */
#define NEEDS_ZFAIL_MAX_CASES 128

/* ---- light_scissor (going further) --------------------------------------------------- */

/* One light_scissor() call ("scissor"): its arguments and its answer (rect
 * is filled with RECT_UNSET before the call). */
typedef struct scissor_case_t {
    vec3 light;
    float radius;
    mat4 view, proj;
    float znear;
    int width, height;
    int answer, rect[4];
} scissor_case_t;

#define SCISSOR_MAX_CASES 256
#define RECT_UNSET        (-12345)

#endif
