/* Lab 11 — Irradiance environment maps: what you implement in C
 * (student.c).
 *
 * The environment reaches your code as a list of texels (sh_texels_t,
 * shadelab/sh.h): for each texel of the cube map, the unit direction w
 * through its centre and its radiance L times its solid angle dw. The sums
 * below run over that list. README: "What you implement". */
#ifndef LAB11_STUDENT_H
#define LAB11_STUDENT_H

#include <cglm/cglm.h> /* GLM_PIf is pi (M_PI is not C11) */

#include "shadelab/img.h"
#include "shadelab/sh.h"

/* (1) The cube's six N x N faces (GL order, rows as tex_read gives them:
 * row 0 at t = 1) as texels: t->count = 6 N^2 already allocated, to fill
 * in face, row, column order with each texel centre's unit direction and
 * its radiance times its EXACT solid angle (README, Texels). Lab 08's
 * env_cube_dir() and env_texel_solid_angle() are yours to use. */
void cube_texels(const img_t faces[6], sh_texels_t *t);

/* (2) Brute force, as HDRShop does it: the irradiance at unit normal n,
 * E(n) = sum over the texels of L dw max(0, n . w). */
void irradiance_at(const sh_texels_t *t, const vec3 n, vec3 e);

/* (3) The projection onto the first `bands` bands (1..5) of the real SH
 * basis (sh_basis): L_lm = sum of L dw Y_lm(w); out->bands = bands and
 * the coefficients above bands * bands zero. */
void project_sh(const sh_texels_t *t, int bands, sh_rgb_t *out);

/* (4) The irradiance at unit normal n from 9 coefficients (l->bands >= 3),
 * by Ramamoorthi & Hanrahan's quadratic form (README, Nine numbers). */
void irradiance_sh9(const sh_rgb_t *l, const vec3 n, vec3 e);

/* (5) The glossy prefilter: the environment seen through a normalised
 * Phong lobe of exponent s >= 0 about the unit direction r,
 * (s + 1) / (2 pi) * sum of L dw (r . w)^s over the texels in front of r
 * (r . w > 0; none behind it, also for s = 0) (README, Glossy). */
void phong_at(const sh_texels_t *t, const vec3 r, float s, vec3 out);

/* Going further: the clamped cosine's SH coefficient A_l for any band l >=
 * 0 (pi, 2 pi / 3, pi / 4, 0, -pi / 24, ...), derived, not tabulated
 * (README, Going further). The lab's "sh" method with 2 to 5 bands builds
 * its irradiance from it. */
float cosine_band(int l);

#endif
