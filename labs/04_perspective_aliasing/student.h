/* Lab 04 — perspective aliasing: the functions you write in student.c
 * (going further, one GLSL function in shaders/cascade_blend.glsl, below).
 *
 * Conventions as in lab 01: cglm matrices, GL clip space. Light directions
 * are unit vectors from the scene towards the light. */
#ifndef LAB04_STUDENT_H
#define LAB04_STUDENT_H

#include <stdbool.h>

#include <cglm/cglm.h>

#define LAB04_CASTER_REACH 60.0f

/* The practical split scheme (PSSM): for m slices of the view range [n, f],
 *     c[i] = lambda * n * (f / n)^(i / m) + (1 - lambda) * (n + (f - n) * i / m)
 * for i = 0 .. m (so c[0] = n and c[m] = f). */
void split_distances(float n, float f, int m, float lambda, float *c);

/* A light camera for one slice: looks along -light_dir, orthographic, and
 * contains all `count` points of the slice's body (world space: the lab
 * passes the slice's cross-sections clipped to the scene), tightly unless
 * stabilised; its depth range reaches LAB04_CASTER_REACH units further
 * towards the light (and not the other way instead), so casters outside the
 * slice still throw their shadows into it. light_dir may be anything from
 * grazing to exactly (0, 1, 0). With `stabilize`, the box's size must not
 * depend on the camera's orientation (use the points' bounding sphere) and
 * its position must move in whole texels of a `resolution`-texel map, in a
 * light view that does not turn with the camera, so shadows do not shimmer
 * when the camera moves. */
void fit_cascade(const vec3 *points, int count, const vec3 light_dir, int resolution, bool stabilize, mat4 view,
                 mat4 proj);

/* Light-space perspective shadow maps: one matrix (projection * view,
 * mapping world to clip space like a light camera) for the `count` points
 * of the body to cover (the view frustum's corners, clipped to the scene),
 * seen by an eye at `eye` looking along `view_dir` (unit) with near/far
 * z_near/z_far, and lit from `light_dir`. The warp is a perspective
 * frustum whose axis is perpendicular to the light direction, along the
 * view direction projected into the light's image plane, with near distance
 *     n_opt = (z_near + sqrt(z_near * z_far)) / sin(gamma)
 * (gamma: angle between the view direction and light_dir, the direction
 * towards the light), or `n_override` when it is > 0. z_near and z_far are
 * those of the body: the eye's for the whole view, the slice's per cascade.
 * n runs along the warp's axis from the projection centre to the near side
 * of the body's light-space box; the centre sits sideways on the eye's line
 * and at the box's middle along the light; the far plane is the box's far
 * side (README, LiSPSM). As gamma -> 0 the warp must fade to a uniform
 * (orthographic) map. */
void lispsm_matrix(const vec3 *body, int count, const vec3 light_dir, const vec3 eye, const vec3 view_dir, float z_near,
                   float z_far, float n_override, mat4 out);

/* Going further (graded), in GLSL — shaders/cascade_blend.glsl:
 *
 *     vec2 cascade_blend(float d, float near, float split_far[4], int count, float band);
 *
 * d is the fragment's view depth (along the view direction from the eye).
 * Slice k (k = 0 .. count - 1, count 1..4) covers [a_k, b_k] with a_0 = near,
 * a_k = split_far[k - 1] and b_k = split_far[k]. It returns vec2(i, w): i the
 * slice holding d (the first k < count - 1 with d <= b_k, else count - 1, as
 * without blending; depths before near are in slice 0), w in [0, 1] the
 * weight of cascade i + 1, the shadow being (1 - w) lit_i + w lit_(i+1).
 * `band` is a FRACTION of the slice's length, 0..1: the band is the end of
 * slice i, from s = b_i - band (b_i - a_i) to the split b_i, and w rises
 * linearly across it, w = clamp((d - s) / (b_i - s), 0, 1): 0 before s, 1 at
 * the split, so the shadow is continuous in d. w = 0 in the last slice
 * (there is no next cascade), and everywhere when band <= 0. */

#endif
