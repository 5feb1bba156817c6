/* Lab 09 — Reflection mapping: what you implement in C (student.c).
 *
 * The GLSL half is shaders/reflect.glsl. README: "What you implement". */
#ifndef LAB09_STUDENT_H
#define LAB09_STUDENT_H

#include <cglm/cglm.h>

/* The matrix that takes object-space normals to world space for an object
 * placed by `model` (a rotation, translation and any scale, also
 * non-uniform): a normal must stay perpendicular to the surface's tangents
 * after they are transformed by the model matrix. Any positive multiple of
 * the right matrix is accepted (the shader normalises). The translation
 * plays no part. */
void normal_matrix(const mat4 model, mat3 out);

/* The camera of face `face` (0..5 in GL order: +X, -X, +Y, -Y, +Z, -Z) of
 * a cube map rendered from `centre` into that face (an FBO with the face
 * attached: window row 0, the bottom, is t = 0; column 0 is s = 0). The
 * point centre + d for a direction d that the cube-map table puts on
 * `face` at (s, t) must land at NDC (2s - 1, 2t - 1), in front of the
 * camera; depth runs from near to far as in any perspective camera. */
void cube_face_camera(int face, const vec3 centre, float near, float far, mat4 view, mat4 proj);

#endif
