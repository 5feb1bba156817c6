/* Lab 01 — shadow mapping: the functions you write in student.c (and,
 * going further, spot_cone.c).
 *
 * Conventions: right-handed world, y up, matrices as in cglm/GLM (column
 * major, GL clip space with z in [-1, 1]). */
#ifndef LAB01_STUDENT_H
#define LAB01_STUDENT_H

#include <cglm/cglm.h>

/* light_t (shadelab/light.h):
 *   type       LIGHT_DIRECTIONAL or LIGHT_SPOT
 *   direction  DIRECTIONAL: unit vector from the scene towards the light
 *   position   SPOT: where the light is
 *   target     SPOT: the point it is aimed at (the spot's axis) */
#include "shadelab/light.h"
#include "shadelab/mesh.h"

/* The light's camera for the depth pass.
 *
 * view: a look-at matrix from the light. For a directional light, look along
 *       -direction at the centre of `bounds`, from far enough away that the
 *       whole box is in front of the eye. For a spot light, look from
 *       `position` at `target`. Choose an up vector that is not parallel to
 *       the viewing direction (the light may be straight overhead).
 * proj: a projection whose clip volume contains every corner of `bounds`
 *       (so every vertex of the scene lands inside the shadow map and inside
 *       [near, far]), and is tight: the box should fill the map, not a corner
 *       of it (README, How it is graded, gives the margins).
 *       DIRECTIONAL: orthographic, from the box's extent in light view space.
 *       SPOT: symmetric perspective (aspect 1) along the spot's axis, with the
 *       field of view wide enough for every corner, near > 0 and far beyond
 *       the farthest corner. (The box is never behind the spot light.)
 *
 * bounds: the world-space box around everything that casts or receives. */
void light_matrices(const light_t *light, const mesh_bounds_t *bounds, mat4 view, mat4 proj);

/* Going further (spot_cone.c, graded separately): the spot light's camera
 * fitted to its cone instead of to the scene (the lab's spot_fit=cone).
 *
 * light: a LIGHT_SPOT (position, target: the cone's apex and its axis).
 * cone_angle_deg: the cone's full opening angle in degrees, 0 < angle < 180
 *       (the lab's spot_angle parameter); the light reaches only the points
 *       whose direction from the spot is within half this angle of the axis.
 * view: as light_matrices() for a spot: from position, looking at target.
 * proj: symmetric perspective, aspect 1, whose field of view is the smallest
 *       that holds the whole cone, whatever the scene: the cone's edge must
 *       touch the map's inscribed circle (within 5 % of the distance from the
 *       centre to the edge, never beyond it). near and far as light_matrices()
 *       chooses them for a spot, from the corners of `bounds` (near > 0 and at
 *       least half the nearest corner's depth, far past the farthest corner
 *       but not twice as far), so every point of the box inside the cone is in
 *       the map. Texels outside the cone are wasted: the light adds nothing
 *       there (lighting.glsl). */
void spot_cone_matrices(const light_t *light, float cone_angle_deg, const mesh_bounds_t *bounds, mat4 view, mat4 proj);

#endif
