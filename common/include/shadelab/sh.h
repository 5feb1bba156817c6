/* sh — functions on the sphere: real spherical harmonics, and the
 * convolutions that turn an environment into irradiance.
 *
 * Conventions (lab 11's README, Background):
 *   - The real SH basis Y_lm of Ramamoorthi & Hanrahan, written in a unit
 *     direction's components (x, y, z) exactly as their paper gives them
 *     (their formulas take z up; the kit applies them to world x, y, z
 *     unchanged: any orthonormal basis serves, and rotation does not care
 *     which axis is "up"). Bands l = 0..4, coefficient index l*l + l + m
 *     (SH_INDEX), m = -l..l: 9 coefficients for 3 bands (SH9), 25 for 5.
 *   - An environment's coefficients are L_lm = the integral of L(w) Y_lm(w)
 *     over the sphere, summed over texels with each texel's exact solid
 *     angle. The irradiance E(n) = the integral of L(w) max(0, n . w) dw
 *     (a constant L = 1 gives E = pi).
 *
 * The basis, evaluation, rotation and windowing (sh.c) are framework code.
 * The projection, the irradiance from coefficients (Ramamoorthi &
 * Hanrahan's quadratic form and the general band-by-band form), the
 * brute-force convolution and the glossy prefilter are lab 11's answers
 * (library shadelab_sh: lab 11's solution compiled with these names, and
 * sh_reference.c): lab 11's students write them, the labs after it link
 * that library. */
#ifndef SHADELAB_SH_H
#define SHADELAB_SH_H

#include <stdbool.h>

#include <cglm/cglm.h>

#include "shadelab/img.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SH_MAX_BANDS   5
#define SH_MAX_COEFFS  (SH_MAX_BANDS * SH_MAX_BANDS)
#define SH_INDEX(l, m) ((l) * (l) + (l) + (m))

/* The coefficients of an RGB function on the sphere, bands 0..bands-1
 * (bands * bands of them; the rest are zero). */
typedef struct sh_rgb_t {
    int bands; /* 1..SH_MAX_BANDS */
    float c[SH_MAX_COEFFS][3];
} sh_rgb_t;

/* ---- the basis (sh.c) ----------------------------------------------------------- */

/* Y_lm(d) for every coefficient of `bands` bands (1..5) into y[0 ..
 * bands*bands - 1]; d a unit vector. */
void sh_basis(const vec3 d, int bands, float *y);
/* The same in double precision (the oracles and the framework's tests). */
void sh_basis_d(const double d[3], int bands, double *y);
/* The function's value in direction d (unit): the sum of c_lm Y_lm(d). */
void sh_eval(const sh_rgb_t *f, const vec3 d, vec3 out);

/* The coefficients of the function turned by the rotation `rot`: out(w) =
 * in(rot^T w), so that what `in` has in direction d, `out` has in
 * direction rot d. Each band mixes only among itself; computed by
 * evaluating `in` at the rotated nodes of a quadrature rule that is exact
 * for products of two band-4 functions, and projecting again (exact up to
 * rounding, bands 0..4). in and out may be the same. */
void sh_rotate(const sh_rgb_t *in, const mat3 rot, sh_rgb_t *out);

/* Hann windowing against ringing: band l scaled by (1 + cos(pi l / w)) / 2
 * for l < w, 0 from w on (w = the window's width in bands, >= 1; w =
 * bands + 1 keeps every band, softened). */
void sh_window_hann(sh_rgb_t *f, int width);

/* The quadrature rule sh_rotate uses, for anyone who integrates band-4
 * products exactly: node k's unit direction and weight (the weights sum to
 * 4 pi). SH_QUADRATURE nodes. */
#define SH_QUADRATURE 50
void sh_quadrature_node(int k, vec3 d, float *weight);

/* ---- the environment as texels (lab 11's answers: shadelab_sh) ------------------ */

/* An environment as a list of texels: the unit direction through each
 * texel's centre and its radiance times its solid angle (L dw), in
 * separate arrays so that the sums over them vectorise. */
typedef struct sh_texels_t {
    int count;
    float *x, *y, *z; /* the direction */
    float *r, *g, *b; /* radiance x solid angle */
} sh_texels_t;

/* Room for `count` texels (zero-filled); false when it cannot be had. */
bool sh_texels_alloc(sh_texels_t *t, int count);
void sh_texels_free(sh_texels_t *t);

/* Six N x N cube faces (GL order, rows as tex_read gives them) as
 * texels: 6 N^2 of them, in face, row, column order. */
void sh_texels_from_faces(const img_t faces[6], sh_texels_t *t);
/* A lat-long image (env.h's convention) as texels, each row's exact solid
 * angle (2 pi / W)(cos theta_top - cos theta_bottom). t must hold W x H. */
void sh_texels_from_latlong(const img_t *latlong, sh_texels_t *t);

/* The projection onto `bands` bands: L_lm = sum of L dw Y_lm(w). */
void sh_project(const sh_texels_t *t, int bands, sh_rgb_t *out);
/* The irradiance E(n) from at least 3 bands of coefficients by
 * Ramamoorthi & Hanrahan's quadratic form (bands 0..2 only). */
void sh_irradiance9(const sh_rgb_t *l, const vec3 n, vec3 e);
/* The clamped cosine's coefficient A_l for band l (l >= 0): pi, 2 pi / 3,
 * pi / 4, 0, -pi / 24, ... (zero for odd l > 1). */
float sh_cosine_band(int l);
/* The irradiance's coefficients E_lm = A_l L_lm, band by band (every band
 * of l): sh_eval of the result gives E(n). */
void sh_irradiance_coeffs(const sh_rgb_t *l, sh_rgb_t *e);

/* Brute force, for one direction: the irradiance E(n) = sum of L dw
 * max(0, n . w), and the glossy prefilter with a normalised Phong lobe of
 * exponent s (>= 0), (s + 1) / (2 pi) sum of L dw max(0, r . w)^s. */
void sh_irradiance_at(const sh_texels_t *t, const vec3 n, vec3 e);
void sh_phong_at(const sh_texels_t *t, const vec3 r, float s, vec3 out);

#ifdef __cplusplus
}
#endif
#endif
