/* Lab 10 — what lab.c exposes to the graded tests' producers (not student code). */
#ifndef LAB10_LAB_H
#define LAB10_LAB_H

#include "shadelab/tex.h"
#include "student.h"
#include "world.h"

/* glass.frag's u_output: what the glass pass writes. */
enum {
    OUTPUT_DISPLAY,
    OUTPUT_RADIANCE,
    OUTPUT_REFRACTION,       /* t at the front surface */
    OUTPUT_REFRACTION_COLOR, /* t * 0.5 + 0.5 */
    OUTPUT_TIR,              /* (total reflection at the front, at the back, a back surface found) as 0 / 1 */
    OUTPUT_TIR_COLOR,
    OUTPUT_FRESNEL, /* (R, T) at the front */
    OUTPUT_FRESNEL_HEAT,
    OUTPUT_SCHLICK_ERROR,
    OUTPUT_DEVIATION_HEAT,
    OUTPUT_POSITION,
    OUTPUT_NORMAL,
    OUTPUT_EXIT_POINT,
    OUTPUT_EXIT_DIRECTION, /* the direction the ray leaves in (after a total reflection: the reflected one) */
    OUTPUT_DEVIATION       /* degrees */
};

/* How lab10_draw_glass draws: the camera, the cube the glass looks up
 * (NULL: the surroundings; always at its finest level, as the ray-traced
 * reference sees it), and what it writes. */
typedef struct lab10_glass_draw_t {
    const app_camera_t *camera;
    const tex_t *cube;
    int output;
    const float *ior_rgb; /* optional: these indices for red, green and blue (dispersion on) instead of yours */
} lab10_glass_draw_t;

/* The glass alone into the bound target (depth-tested), as the parameters
 * say (material, dispersion, fresnel, interfaces, absorption): with two
 * interfaces its back faces are drawn first into a target of the bound
 * viewport's size. False (message logged) when its program does not
 * compile. */
bool lab10_draw_glass(app_t *app, const lab10_glass_draw_t *draw);

/* The indices the glass pass uses for red, green and blue: your
 * dispersion_indices() of the material with dispersion on, n_d thrice
 * without. */
void lab10_ior_rgb(app_t *app, vec3 out);

#endif
