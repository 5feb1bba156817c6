/* Lab 07 — shadow volumes, z-fail: your code (see student.h and the README's
 * "What you implement"). Each stub runs: until you fill them in, the volumes
 * have no caps and no ends at infinity, z-fail counts nothing, and the lab
 * draws every volume with z-pass. */
#include "student.h"

#include <math.h>

#include "shadelab/gl.h"

void point_at_infinity(const vec3 v, const vol_light_t *light, vec4 out) {
    (void)light;
    /* TODO(lab): the direction away from the light, with w = 0. */
    glm_vec4_copy((vec4){v[0], v[1], v[2], 1.0f}, out);
}

int extrude_to_infinity(const mesh_cpu_t *mesh, const vol_segment_t *edges, int count, const vol_light_t *light,
                        vec4 *out) {
    (void)mesh, (void)edges, (void)count, (void)light, (void)out;
    /* TODO(lab): two triangles per edge, tiling the side from the edge to its ends at infinity and facing
     * out of the volume, as lab 06's quads do. */
    return 0;
}

int near_cap(const mesh_cpu_t *mesh, const vol_light_t *light, vec4 *out) {
    (void)mesh, (void)light, (void)out;
    /* TODO(lab): the light-facing triangles, w = 1. */
    return 0;
}

int far_cap(const mesh_cpu_t *mesh, const vol_light_t *light, vec4 *out) {
    (void)mesh, (void)light, (void)out;
    /* TODO(lab): the other triangles, each vertex at infinity. */
    return 0;
}

void infinite_perspective(float fovy, float aspect, float znear, mat4 out) {
    /* TODO(lab): the limit of the perspective matrix as the far plane goes to infinity. */
    glm_perspective(fovy, aspect, znear, 100.0f, out);
}

void zfail_stencil(bool single_pass, vol_draw_fn draw_volumes, void *user) {
    (void)single_pass, (void)draw_volumes, (void)user;
    /* TODO(lab): count the faces behind the visible surface: back +1, front -1 where the depth test fails. */
}

bool needs_zfail(const mesh_bounds_t *bounds, const vol_light_t *light, const vec3 eye, const vec3 near[4]) {
    (void)bounds, (void)light, (void)eye, (void)near;
    /* TODO(lab): could the caster's volume reach the near-plane rectangle? */
    return false;
}

bool light_scissor(const vec3 light_pos, float radius, const mat4 view, const mat4 proj, float znear, int width,
                   int height, int rect[4]) {
    (void)light_pos, (void)radius, (void)view, (void)proj, (void)znear;
    /* TODO(lab): going further — the screen rectangle the light's ball can reach (README, Going further).
     * The whole viewport is safe but saves nothing. */
    rect[0] = rect[1] = 0;
    rect[2] = width, rect[3] = height;
    return true;
}
