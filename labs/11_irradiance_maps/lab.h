/* Lab 11 — what lab.c exposes to the graded tests' producers (not student code). */
#ifndef LAB11_LAB_H
#define LAB11_LAB_H

#include "shadelab/tex.h"
#include "student.h"
#include "world.h"

/* objects.frag's u_output: what the objects pass writes. */
enum {
    OUTPUT_DISPLAY,
    OUTPUT_RADIANCE,           /* linear, before the display */
    OUTPUT_NORMAL_COLOR,       /* n * 0.5 + 0.5 */
    OUTPUT_IRRADIANCE_DISPLAY, /* E / pi, shown */
    OUTPUT_SH_ERROR,           /* SH9 minus the map, signed heat */
    OUTPUT_IRRADIANCE,         /* E, linear */
    OUTPUT_NORMAL              /* n */
};

/* Six n x n faces of `in` averaged down to size x size (size divides n;
 * img_box_downsample, the same channels); out[k] allocated here. False
 * when it cannot be had. */
bool lab11_downsample(const img_t in[6], int size, img_t out[6]);

/* Your cube_texels() of six faces, into texels allocated here. */
bool lab11_texels(const img_t faces[6], sh_texels_t *t);

/* The brute-force irradiance map: for each texel centre of six size x size
 * faces, your irradiance_at() over the texels, on `threads` threads (0 =
 * one per core) with the progress shown (app may be NULL: the terminal
 * only; quiet: neither). out[k] allocated here; the time it took in
 * *seconds when not NULL. */
bool lab11_irradiance_map(app_t *app, const sh_texels_t *t, int size, int threads, bool quiet, img_t out[6],
                          double *seconds);

/* The glossy chain (world.h): level 0 = faces (LAB11_GLOSSY_SIZE), level
 * k your phong_at() at exponent lab11_glossy_exponent(k) over the
 * environment averaged to twice the level's size (at least 8). levels[k][f]
 * allocated here. */
bool lab11_glossy_chain(app_t *app, const img_t faces[6], int threads, bool quiet, img_t levels[LAB11_GLOSSY_LEVELS][6],
                        double *seconds);

/* How lab11_draw_objects draws: the camera, what it writes, and optional
 * replacements for what the lab made from the environment (NULL: the
 * lab's own): the irradiance map, the glossy chain, the nine
 * coefficients. */
typedef struct lab11_draw_t {
    const app_camera_t *camera;
    int output;
    const tex_t *irradiance, *glossy;
    const sh_rgb_t *sh;
    int lighting; /* LIGHTING_*, or -1: the parameter */
} lab11_draw_t;

/* The objects into the bound target (depth-tested), as the parameters say
 * (method, roughness, lighting). */
void lab11_draw_objects(app_t *app, const lab11_draw_t *d);

/* The environment shown and what the lab made of it (after the first
 * frame): its faces at LAB11_GLOSSY_SIZE, your coefficients (5 bands). */
const img_t *lab11_env_faces(void);
const sh_rgb_t *lab11_env_sh(void);

#endif
