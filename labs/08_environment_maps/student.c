/* Lab 08 — environment maps: your C code (see student.h for what each
 * function must return, the README for the formulas). */
#include "student.h"

#include <math.h>

#include "shadelab/env.h"

void dir_to_latlong(const vec3 d, vec2 uv) {
    (void)d;
    /* TODO(lab): azimuth and polar angle to (u, v). */
    uv[0] = uv[1] = 0.5f;
}

void latlong_to_dir(const vec2 uv, vec3 d) {
    (void)uv;
    /* TODO(lab): (u, v) back to a unit direction. */
    glm_vec3_copy((vec3){0.0f, 0.0f, -1.0f}, d);
}

void dir_to_ball(const vec3 d, vec2 uv) {
    (void)d;
    /* TODO(lab): the ball's normal for d, then its image position. */
    uv[0] = uv[1] = 0.5f;
}

bool ball_to_dir(const vec2 uv, vec3 d) {
    (void)uv;
    /* TODO(lab): the normal at (u, v), and the view ray reflected off it. */
    glm_vec3_copy((vec3){0.0f, 0.0f, 1.0f}, d);
    return true;
}

int cube_face(const vec3 d, vec2 st) {
    (void)d;
    /* TODO(lab): the major axis picks the face; sc, tc and ma give (s, t). */
    st[0] = st[1] = 0.5f;
    return 0;
}

void cube_dir(int face, const vec2 st, vec3 d) {
    (void)face, (void)st;
    /* TODO(lab): the table read backwards. */
    glm_vec3_copy((vec3){1.0f, 0.0f, 0.0f}, d);
}

void latlong_to_cube(const img_t *latlong, int size, img_t faces[6]) {
    (void)latlong, (void)size, (void)faces;
    /* TODO(lab): every texel of every face holds the panorama in the
     * direction through the texel's centre. Until then the faces stay grey. */
}

double cube_texel_solid_angle(int size, int x, int y) {
    (void)size, (void)x, (void)y;
    /* TODO(lab) (optional, graded separately): F(a, b) at the texel's four corners. */
    return 0.0;
}
