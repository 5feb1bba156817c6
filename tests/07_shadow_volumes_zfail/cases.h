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

/* zfail_stencil() runs once from each of these start states (produce.c), so
 * that state it forgets to set shows whichever way it was left:
 *   START_NEUTRAL   tests, blending and culling off, all writes off, depth
 *                   GL_ALWAYS, stencil GL_NEVER and GL_KEEP;
 *   START_OPPOSITE  all of them on: colour and depth writes, the depth test
 *                   with GL_GREATER, the stencil test with GL_NOTEQUAL 0 and
 *                   GL_INVERT everywhere, blending, culling of both sides.
 * Neither changes what the contract does not name (front face GL_CCW,
 * stencil write mask 0xff). Before the call the stencil buffer is cleared
 * to STENCIL_BEFORE: in mixed mode it holds the z-pass casters' counts,
 * which the z-fail pass adds to. */
enum { START_NEUTRAL, START_OPPOSITE, START_COUNT };
extern const char *const start_names[START_COUNT];
#define STENCIL_BEFORE 0x25

/* One draw of zfail_stencil() as GL holds it: tests/common/glstate's record
 * and what the judge needs besides it to judge the state by its effect. */
typedef struct pass_record_t {
    draw_state_t gl;
    GLint front_face;                /* GL_CCW or GL_CW: which winding GL calls front */
    GLint front_sfail, back_sfail;   /* the stencil operations where the stencil test fails */
    GLint back_ref, back_value_mask; /* glStencilFuncSeparate(GL_BACK, ...) */
    int colour_mask;                 /* bits 1, 2, 4, 8: red, green, blue, alpha written */
    int stencil_seen;                /* the stencil buffer at a pixel when the draw came */
} pass_record_t;

#define PASS_MAX_DRAWS 8

/* ---- needs_zfail ----------------------------------------------------------------- */

/* The most needs_zfail() cases one request carries. */
#define NEEDS_ZFAIL_MAX_CASES 128

#endif
