/* Lab 09 — what lab.c exposes to the graded tests' producers (not student code). */
#ifndef LAB09_LAB_H
#define LAB09_LAB_H

#include "shadelab/tex.h"
#include "student.h"
#include "world.h"

/* A camera the passes draw through. */
typedef struct lab09_camera_t {
    mat4 view_proj, inv_view_proj;
    vec3 eye;
} lab09_camera_t;

/* mirror.frag's u_output: what the mirror pass writes. */
enum {
    OUTPUT_DISPLAY,
    OUTPUT_RADIANCE,
    OUTPUT_REFLECTION,
    OUTPUT_REFLECTION_COLOR,
    OUTPUT_FACE,
    OUTPUT_VERTEX_VS_PIXEL,
    OUTPUT_POSITION,
    OUTPUT_NORMAL,
    OUTPUT_VIEW
};

/* The mirror alone, into the bound target (depth-tested), looking up
 * `cube` (NULL: the source the parameters choose) at mip level lod (< 0:
 * the hardware's choice), as the parameters say (shading, builtin,
 * source's box projection). */
void lab09_draw_mirror(app_t *app, const lab09_camera_t *cam, const tex_t *cube, int output, float lod);

/* A cube map (GL_RGBA16F, radiance, mip-mapped) of face size `size`,
 * rendered through your cube_face_camera() from `centre`: the scene's
 * visible objects but the mirror, and the sky when `sky`. */
bool lab09_render_cube(app_t *app, const scene_t *scene, const vec3 centre, int size, bool sky, tex_t *cube);

#endif
