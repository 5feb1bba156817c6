/* Lab 03 — cube shadow maps: the functions you write in student.c (the GLSL
 * half is in shaders/cube_shadow.glsl).
 *
 * Faces are numbered as OpenGL orders them: face k is
 * GL_TEXTURE_CUBE_MAP_POSITIVE_X + k, i.e. 0 +X, 1 -X, 2 +Y, 3 -Y, 4 +Z, 5 -Z. */
#ifndef LAB03_STUDENT_H
#define LAB03_STUDENT_H

#include <cglm/cglm.h>

/* The view matrix of cube face `face` seen from the light at `light_pos`:
 * a look-at along the face's axis, with the up vector that makes the
 * rendered image land in the face the way GL's cube-map sampling reads it
 * (REFERENCE: the face selection table; README, Background). */
void cube_face_view(int face, const vec3 light_pos, mat4 view);

/* The projection shared by all six faces: a square frustum that covers
 * exactly one face (a 90° field of view), from znear to zfar. */
void cube_face_proj(float znear, float zfar, mat4 proj);

/* Going further (graded): shaders/cube_layers.geom, the geometry shader of
 * the one-pass depth pass (passes = layered). Input: one world-space
 * triangle (g_world_pos[0..2]) and u_face_view_proj[k] =
 * cube_face_proj() * cube_face_view(k, light) for the six faces. Output:
 * for each face k, the triangle as a primitive of its own whose three
 * vertices all carry gl_Layer = k, gl_Position = u_face_view_proj[k] times
 * the corner, and v_world_pos = the corner in world space (what
 * stored_distance() reads). Every layer must end up holding exactly what
 * the six passes render into face k. A face that cannot see the triangle
 * may be skipped, never a face that can. */

#endif
