/* Lab 08 — environment maps: the C half of your work (the GLSL half, with
 * the same rules, is shaders/env_map.glsl). Conventions (env.h, README):
 * +y up; 2D map coordinates (u, v) are image coordinates, u to the right
 * and v down from the image's top row, both in [0, 1]. */
#ifndef LAB08_STUDENT_H
#define LAB08_STUDENT_H

#include <stdbool.h>

#include <cglm/cglm.h>

#include "shadelab/img.h"

/* Directions passed in may have any length but zero (normalise them
 * first where a formula needs a unit vector); directions returned are unit
 * vectors.
 *
 * Lat-long (equirectangular) map. For a direction d: v = theta / pi with
 * theta the angle from +y (v = 0 looks straight up), and u = 1/2 +
 * phi / (2 pi) with phi = atan2(d.x, -d.z): the centre column u = 1/2
 * looks along -z, u = 3/4 along +x, u = 1/4 along -x. latlong_to_dir is
 * its inverse. */
void dir_to_latlong(const vec3 d, vec2 uv);
void latlong_to_dir(const vec2 uv, vec3 d);

/* Mirror ball, photographed by an orthographic camera on +z looking along
 * -z, filling the square image (image right +x, image up +y). A direction
 * d is seen where the ball's normal is halfway between d and the way back
 * to the camera, (0, 0, 1): n = normalize(d / |d| + (0, 0, 1)), at (u, v) =
 * (1/2 + n.x / 2, 1/2 - n.y / 2). ball_to_dir is its inverse (a unit
 * vector); it returns false for a point outside the ball's disc. */
void dir_to_ball(const vec3 d, vec2 uv);
bool ball_to_dir(const vec2 uv, vec3 d);

/* Cube map, by the OpenGL specification's table (README): the face
 * (0..5 = +X, -X, +Y, -Y, +Z, -Z, GL_TEXTURE_CUBE_MAP_POSITIVE_X + face)
 * is the axis of the largest |component| of d (any length but zero) with
 * its sign, and (s, t) in [0, 1]^2 come from the table's sc, tc and ma.
 * Exact ties (|x| = |y| ...) may pick either face. cube_dir is the
 * inverse: the unit direction through (s, t) of a face. */
int cube_face(const vec3 d, vec2 st);
void cube_dir(int face, const vec2 st, vec3 d);

/* Fills the six faces of a cube map from a lat-long image: faces[k] is
 * already allocated, size x size, 3 channels (grey until you fill it),
 * and holds face k. Row 0 of a face image is uploaded last: it is the row
 * at t = 1; column 0 is at s = 0. Each texel holds the panorama in the
 * direction through the texel's centre, interpolated bilinearly between
 * the panorama's pixels and wrapping around in u (its left and right edges
 * meet). The kit's env_bilinear() (shadelab/env.h) interpolates an image
 * at pixel coordinates x = u * width, y = v * height, pixel centres at
 * + 0.5, and can wrap in x. */
void latlong_to_cube(const img_t *latlong, int size, img_t faces[6]);

/* Going further (graded separately): the exact solid angle, in
 * steradians, of texel (x, y) of a cube face of size x size texels (the
 * same for every face, and for either row order). With (a, b) =
 * (2s - 1, 2t - 1) the texel's corners, a0 < a1 and b0 < b1, it is F at the
 * corners combined as the README shows, with F(a, b) =
 * atan2(a b, sqrt(a^2 + b^2 + 1)). Compute in double: within 1e-5 of the
 * true value, and the texels of one face add up to 4 pi / 6 within 1e-6. */
double cube_texel_solid_angle(int size, int x, int y);

#endif
