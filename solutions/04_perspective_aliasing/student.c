/* Lab 04 — perspective aliasing: reference solution. */
#include "student.h"

#include <math.h>

void split_distances(float n, float f, int m, float lambda, float *c) {
    for (int i = 0; i <= m; i++) {
        float t = (float)i / (float)m;
        c[i] = lambda * n * powf(f / n, t) + (1.0f - lambda) * (n + (f - n) * t);
    }
}

/* An up vector that is not parallel to d. */
static void up_for(const vec3 d, vec3 up) {
    if (fabsf(d[1]) > 0.99f)
        glm_vec3_copy((vec3){0, 0, 1}, up);
    else
        glm_vec3_copy((vec3){0, 1, 0}, up);
}

void fit_cascade(const vec3 *points, int count, const vec3 light_dir, int resolution, bool stabilize, mat4 view,
                 mat4 proj) {
    vec3 up, origin = {0, 0, 0}, back;
    up_for(light_dir, up);
    /* A rotation only, fixed in the world: camera moves cannot turn the grid. */
    glm_vec3_negate_to((float *)light_dir, back);
    glm_lookat(origin, back, up, view);
    vec3 lo = {INFINITY, INFINITY, INFINITY}, hi = {-INFINITY, -INFINITY, -INFINITY}, centre = {0};
    for (int i = 0; i < count; i++) {
        vec3 p;
        glm_mat4_mulv3(view, (float *)points[i], 1.0f, p);
        glm_vec3_minv(lo, p, lo);
        glm_vec3_maxv(hi, p, hi);
        glm_vec3_muladds(p, 1.0f / (float)count, centre);
    }
    if (stabilize) {
        /* Size from the bounding sphere (the same whatever the camera's
         * orientation), position snapped to whole texels. */
        float r = 0.0f;
        for (int i = 0; i < count; i++) {
            vec3 p;
            glm_mat4_mulv3(view, (float *)points[i], 1.0f, p);
            r = fmaxf(r, glm_vec3_distance(p, centre));
        }
        r = ceilf(r * 16.0f) / 16.0f; /* keep the size itself from creeping */
        float texel = 2.0f * r / (float)resolution;
        float cx = floorf(centre[0] / texel) * texel, cy = floorf(centre[1] / texel) * texel;
        lo[0] = cx - r, hi[0] = cx + r, lo[1] = cy - r, hi[1] = cy + r;
    }
    /* View space looks down -z: near/far are -z; reach towards the light. */
    glm_ortho(lo[0], hi[0], lo[1], hi[1], -hi[2] - LAB04_CASTER_REACH, -lo[2], proj);
}

void lispsm_matrix(const vec3 *body, int count, const vec3 light_dir, const vec3 eye, const vec3 view_dir, float z_near,
                   float z_far, float n_override, mat4 out) {
    float cos_g = glm_vec3_dot((float *)view_dir, (float *)light_dir);
    float sin_g = sqrtf(fmaxf(1.0f - cos_g * cos_g, 0.0f));
    /* Light space: looking along the light, with the view direction
     * projected into the image plane as "up" (the warp's axis). */
    vec3 axis, target, up = {0, 1, 0};
    glm_vec3_scale((float *)light_dir, cos_g, axis);
    glm_vec3_sub((float *)view_dir, axis, axis);
    if (glm_vec3_norm(axis) < 1e-3f) { /* view along the light: any axis; n is huge anyway */
        up_for(light_dir, up);
        glm_vec3_cross((float *)light_dir, up, axis);
    }
    glm_vec3_normalize(axis);
    mat4 light;
    glm_vec3_sub((float *)eye, (float *)light_dir, target);
    glm_lookat((float *)eye, target, axis, light);
    /* The body's box in light space: x across, y along the axis, z towards the light. */
    vec3 lo = {INFINITY, INFINITY, INFINITY}, hi = {-INFINITY, -INFINITY, -INFINITY};
    for (int i = 0; i < count; i++) {
        vec3 p;
        glm_mat4_mulv3(light, (float *)body[i], 1.0f, p);
        glm_vec3_minv(lo, p, lo);
        glm_vec3_maxv(hi, p, hi);
    }
    /* The warp: a perspective frustum along +y from a centre n before the
     * box. n -> infinity as gamma -> 0 makes it an orthographic map. */
    float n = n_override > 0.0f ? n_override : (z_near + sqrtf(z_near * z_far)) / fmaxf(sin_g, 1e-4f);
    /* Past ~50 body depths the warp is uniform in all but float precision. */
    float depth = fmaxf(hi[1] - lo[1], 1e-3f);
    n = fminf(n, 50.0f * depth);
    vec3 centre = {0.0f, lo[1] - n, 0.5f * (lo[2] + hi[2])}, ahead;
    glm_vec3_add(centre, (vec3){0, 1, 0}, ahead);
    mat4 warp_view, warp_proj, warp;
    glm_lookat(centre, ahead, (vec3){0, 0, 1}, warp_view);
    glm_frustum(-1.0f, 1.0f, -1.0f, 1.0f, n, n + depth, warp_proj);
    glm_mat4_mul(warp_proj, warp_view, warp);
    glm_mat4_mul(warp, light, warp); /* world -> warped clip */
    /* Fit the warped body into [-1, 1]^3: the map's image axes are the warp's
     * x and depth (along the view direction), the map's depth is the warp's
     * y with the light nearest (-y). */
    vec3 wlo = {INFINITY, INFINITY, INFINITY}, whi = {-INFINITY, -INFINITY, -INFINITY};
    for (int i = 0; i < count; i++) {
        vec4 c;
        glm_mat4_mulv(warp, (vec4){body[i][0], body[i][1], body[i][2], 1.0f}, c);
        vec3 q = {c[0] / c[3], c[2] / c[3], -c[1] / c[3]};
        glm_vec3_minv(wlo, q, wlo);
        glm_vec3_maxv(whi, q, whi);
    }
    /* clip' = A * clip, with A mapping (x, z, -y)/w affinely onto [-1, 1]. */
    mat4 a = GLM_MAT4_ZERO_INIT;
    float sx = 2.0f / (whi[0] - wlo[0]), sy = 2.0f / (whi[1] - wlo[1]), sz = 2.0f / (whi[2] - wlo[2]);
    a[0][0] = sx, a[3][0] = -sx * 0.5f * (whi[0] + wlo[0]);  /* x' from x */
    a[2][1] = sy, a[3][1] = -sy * 0.5f * (whi[1] + wlo[1]);  /* y' from z */
    a[1][2] = -sz, a[3][2] = -sz * 0.5f * (whi[2] + wlo[2]); /* z' from -y */
    a[3][3] = 1.0f;
    glm_mat4_mul(a, warp, out);
}
