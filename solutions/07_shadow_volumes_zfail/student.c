/* Lab 07 — shadow volumes, z-fail: the solution. */
#include "student.h"

#include <math.h>
#include <string.h>

#include "shadelab/gl.h"

void point_at_infinity(const vec3 v, const vol_light_t *light, vec4 out) {
    if (light->directional)
        glm_vec4_copy((vec4){-light->vector[0], -light->vector[1], -light->vector[2], 0.0f}, out);
    else
        glm_vec4_copy((vec4){v[0] - light->vector[0], v[1] - light->vector[1], v[2] - light->vector[2], 0.0f}, out);
}

static void point_here(const vec3 v, vec4 out) { glm_vec4_copy((vec4){v[0], v[1], v[2], 1.0f}, out); }

/* As in lab 06: the side continues the light-facing triangle's surface, so
 * it runs through the edge b -> a; the far ends are now at infinity. */
int extrude_to_infinity(const mesh_cpu_t *mesh, const vol_segment_t *edges, int count, const vol_light_t *light,
                        vec4 *out) {
    for (int e = 0; e < count; e++) {
        const float *a = mesh->positions[edges[e].v[0]], *b = mesh->positions[edges[e].v[1]];
        vec4 *q = out + VOL_VERTICES_PER_EDGE * e;
        point_here(b, q[0]);
        point_here(a, q[1]);
        point_at_infinity(a, light, q[2]);
        point_here(b, q[3]);
        point_at_infinity(a, light, q[4]);
        point_at_infinity(b, light, q[5]);
    }
    return VOL_VERTICES_PER_EDGE * count;
}

/* One cap: the triangles that face the light (near) or do not (far). */
static int cap(const mesh_cpu_t *mesh, const vol_light_t *light, bool near, vec4 *out) {
    int n = 0;
    for (int t = 0; t < mesh->index_count / 3; t++) {
        if (vol_faces_light(mesh, t, light) != near) continue;
        for (int k = 0; k < 3; k++) {
            const float *v = mesh->positions[mesh->indices[3 * t + k]];
            if (near)
                point_here(v, out[n++]);
            else
                point_at_infinity(v, light, out[n++]);
        }
    }
    return n;
}

int near_cap(const mesh_cpu_t *mesh, const vol_light_t *light, vec4 *out) { return cap(mesh, light, true, out); }
int far_cap(const mesh_cpu_t *mesh, const vol_light_t *light, vec4 *out) { return cap(mesh, light, false, out); }

/* glm_perspective's matrix with f -> infinity: (f + n) / (n - f) -> -1 and
 * 2 f n / (n - f) -> -2 n (Everitt and Kilgard 2002). */
void infinite_perspective(float fovy, float aspect, float znear, mat4 out) {
    float f = 1.0f / tanf(0.5f * fovy);
    glm_mat4_zero(out);
    out[0][0] = f / aspect;
    out[1][1] = f;
    out[2][2] = -1.0f;
    out[2][3] = -1.0f;
    out[3][2] = -2.0f * znear;
}

void zfail_stencil(bool single_pass, vol_draw_fn draw_volumes, void *user) {
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilMask(0xff);
    if (single_pass) {
        glDisable(GL_CULL_FACE);
        glStencilOpSeparate(GL_BACK, GL_KEEP, GL_INCR_WRAP, GL_KEEP);
        glStencilOpSeparate(GL_FRONT, GL_KEEP, GL_DECR_WRAP, GL_KEEP);
        draw_volumes(user);
    } else {
        /* Back faces behind the surface first: the count never dips below 0. */
        glEnable(GL_CULL_FACE);
        glCullFace(GL_FRONT);
        glStencilOp(GL_KEEP, GL_INCR, GL_KEEP);
        draw_volumes(user);
        glCullFace(GL_BACK);
        glStencilOp(GL_KEEP, GL_DECR, GL_KEEP);
        draw_volumes(user);
        glDisable(GL_CULL_FACE);
    }
}

/* z-pass counts from the near plane, so it is wrong exactly where the near
 * rectangle lies inside the volume — and a point there is in the caster's
 * shadow, so the caster meets the region between the rectangle and the
 * light: a pyramid with its apex at a point light, a prism along a
 * directional one. If the caster's box lies wholly outside one of that
 * region's planes, z-pass is safe. */
static bool outside(const mesh_bounds_t *b, const vec3 p, const vec3 n) {
    for (int k = 0; k < 8; k++) {
        vec3 c = {k & 1 ? b->max[0] : b->min[0], k & 2 ? b->max[1] : b->min[1], k & 4 ? b->max[2] : b->min[2]}, d;
        glm_vec3_sub(c, (float *)p, d);
        if (glm_vec3_dot(d, (float *)n) <= 0.0f) return false;
    }
    return true;
}

bool needs_zfail(const mesh_bounds_t *bounds, const vol_light_t *light, const vec3 eye, const vec3 near[4]) {
    (void)eye;
    vec3 inside = {0};
    for (int i = 0; i < 4; i++) glm_vec3_muladds((float *)near[i], 0.25f, inside);
    if (light->directional)
        glm_vec3_add(inside, (float *)light->vector, inside);
    else
        glm_vec3_lerp(inside, (float *)light->vector, 0.5f, inside);
    /* The near plane itself, then one plane per edge of the rectangle. */
    vec3 planes[5][2];
    int np = 0;
    vec3 e1, e2;
    glm_vec3_sub((float *)near[1], (float *)near[0], e1);
    glm_vec3_sub((float *)near[3], (float *)near[0], e2);
    glm_vec3_copy((float *)near[0], planes[np][0]);
    glm_vec3_cross(e1, e2, planes[np++][1]);
    for (int i = 0; i < 4; i++) {
        const float *a = near[i], *b = near[(i + 1) % 4];
        vec3 edge, towards;
        glm_vec3_sub((float *)b, (float *)a, edge);
        if (light->directional)
            glm_vec3_copy((float *)light->vector, towards);
        else
            glm_vec3_sub((float *)light->vector, (float *)a, towards);
        glm_vec3_copy((float *)a, planes[np][0]);
        glm_vec3_cross(edge, towards, planes[np++][1]);
    }
    for (int i = 0; i < np; i++) {
        if (glm_vec3_norm2(planes[i][1]) < 1e-12f) continue; /* the light in that plane: no plane */
        vec3 d;
        glm_vec3_sub(inside, planes[i][0], d);
        if (glm_vec3_dot(d, planes[i][1]) > 0.0f) glm_vec3_negate(planes[i][1]); /* normals point out */
        if (outside(bounds, planes[i][0], planes[i][1])) return false;
    }
    return true;
}

/* The light's scissor rectangle (going further). In eye space, the planes
 * through the eye that contain the y axis and touch the ball bound its
 * projection left and right; seen along y they are the two lines from the
 * eye tangent to the circle of radius r around (c_x, c_z). Their points of
 * contact project to the rectangle's sides; x and y swapped for the top and
 * bottom (Lengyel 2002). */
bool light_scissor(const vec3 light_pos, float radius, const mat4 view, const mat4 proj, float znear, int width,
                   int height, int rect[4]) {
    rect[0] = rect[1] = rect[2] = rect[3] = 0;
    vec4 c;
    glm_mat4_mulv((vec4 *)view, (vec4){light_pos[0], light_pos[1], light_pos[2], 1.0f}, c);
    if (c[2] - radius >= -znear) return false; /* wholly behind the near plane */
    if (c[2] + radius > -znear) {              /* reaches it: the tangent planes may bound nothing */
        rect[2] = width, rect[3] = height;
        return width > 0 && height > 0;
    }
    const int size[2] = {width, height};
    int lo[2], hi[2];
    for (int axis = 0; axis < 2; axis++) {
        /* The points of contact: at distance d = sqrt(L^2 - r^2) from the
         * eye, turned off the centre's direction by the angle whose sine is
         * r / L. */
        float u = c[axis], z = c[2], l2 = u * u + z * z, d = sqrtf(l2 - radius * radius);
        float from = INFINITY, to = -INFINITY;
        for (int k = -1; k <= 1; k += 2) {
            vec4 t = {c[0], c[1], (d * d * z + (float)k * radius * d * u) / l2, 1.0f}, clip;
            t[axis] = (d * d * u - (float)k * radius * d * z) / l2;
            glm_mat4_mulv((vec4 *)proj, t, clip);
            float window = (clip[axis] / clip[3] + 1.0f) * 0.5f * (float)size[axis];
            from = fminf(from, window), to = fmaxf(to, window);
        }
        /* Outwards to whole pixels, within the viewport. */
        lo[axis] = (int)floorf(fminf(fmaxf(from, 0.0f), (float)size[axis]));
        hi[axis] = (int)ceilf(fminf(fmaxf(to, 0.0f), (float)size[axis]));
        if (hi[axis] <= lo[axis]) return false; /* off screen */
    }
    rect[0] = lo[0], rect[1] = lo[1], rect[2] = hi[0] - lo[0], rect[3] = hi[1] - lo[1];
    return true;
}
