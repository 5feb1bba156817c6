/* Lab 03 — graded test of cube_shadow_lit() (shaders/cube_shadow.glsl) on
 * its own: the student's function against a cube map whose faces hold known
 * stored values, at lights, far distances and biases other than the lab's
 * defaults. A ray-cast mask cannot see which bias a comparison uses (the
 * truth has none), nor a far distance that equals the default; this can. */
#include <math.h>
#include <stdio.h>

#include <criterion/criterion.h>

#include "cases.h"
#include "judge.h"
#include "student.h"

static const char *names[6] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};

/* The face GL's cube-map sampling picks for direction r (OpenGL 4.5 core,
 * §8.13: the component of largest magnitude). */
static int major_face(const vec3 r) {
    float ax = fabsf(r[0]), ay = fabsf(r[1]), az = fabsf(r[2]);
    if (ax >= ay && ax >= az) return r[0] > 0 ? 0 : 1;
    if (ay >= az) return r[1] > 0 ? 2 : 3;
    return r[2] > 0 ? 4 : 5;
}

/* One configuration: the light, the lab's parameters, and the distance to
 * the nearest surface that each face of the cube map records. */
typedef struct lit_config_t {
    vec3 light;
    float far, bias;
    float distance[6];
} lit_config_t;

static const lit_config_t configs[] = {
    {{0.7f, -1.3f, 2.1f}, 13.0f, 0.11f, {1.0f, 1.5f, 2.0f, 2.5f, 3.0f, 3.5f}},
    {{-2.2f, 0.4f, -0.9f}, 37.0f, 0.023f, {3.1f, 1.2f, 4.4f, 0.8f, 2.6f, 5.3f}},
    {{1.6f, 2.9f, -0.4f}, 7.5f, 0.37f, {2.2f, 0.9f, 1.4f, 3.3f, 0.6f, 1.8f}},
    /* No bias at all: the comparison alone. */
    {{-0.6f, 1.1f, 3.3f}, 24.0f, 0.0f, {1.7f, 2.9f, 0.7f, 1.3f, 3.9f, 2.4f}},
};
#define CONFIGS ((int)(sizeof configs / sizeof configs[0]))

/* A direction inside face f: its axis plus the other two axes by (u, v). */
static void face_direction(int f, float u, float v, vec3 r) {
    glm_vec3_zero(r);
    r[f / 2] = f % 2 ? -1.0f : 1.0f;
    r[(f / 2 + 1) % 3] = u;
    r[(f / 2 + 2) % 3] = v;
    glm_vec3_normalize(r);
}

/* The points of a configuration: on every face, one just nearer than the
 * recorded distance + bias (lit) and one just farther (in shadow), margin
 * delta; on two faces, one well in front of the surface and one well behind
 * it, near the face's corner. The directions are off-centre and asymmetric,
 * so that a lookup along another vector lands on another face. */
static int config_points(const lit_config_t *c, float delta, vec3 *pts) {
    int n = 0;
    for (int f = 0; f < 6; f++) {
        vec3 r;
        face_direction(f, 0.31f, -0.17f, r);
        for (int side = -1; side <= 1; side += 2) {
            glm_vec3_scale(r, c->distance[f] + c->bias + (float)side * delta, pts[n]);
            glm_vec3_add(pts[n], (float *)c->light, pts[n]);
            n++;
        }
    }
    for (int i = 0; i < 2; i++) {
        int f = i ? 5 : 2;
        vec3 r;
        face_direction(f, 0.85f, -0.8f, r);
        for (int k = 0; k < 2; k++) {
            glm_vec3_scale(r, c->distance[f] * (k ? 1.6f : 0.5f) + (k ? c->bias : 0.0f), pts[n]);
            glm_vec3_add(pts[n], (float *)c->light, pts[n]);
            n++;
        }
    }
    return n;
}

Test(lit, compares_with_bias_and_far, .timeout = 30) {
    lit_job_t jobs[CONFIGS];
    float deltas[CONFIGS];
    for (int k = 0; k < CONFIGS; k++) {
        const lit_config_t *c = &configs[k];
        lit_job_t *job = &jobs[k];
        memset(job, 0, sizeof *job);
        glm_vec3_copy((float *)c->light, job->light);
        job->far = c->far;
        job->bias = c->bias;
        /* What the depth pass stores: distance / far. */
        for (int f = 0; f < 6; f++) job->faces[f] = c->distance[f] / c->far;
        /* Far above float rounding, well below any bias that is not u_bias. */
        deltas[k] = fmaxf(0.01f, 0.25f * c->bias);
        job->count = config_points(c, deltas[k], (vec3 *)job->points);
        cr_assert(job->count <= LIT_POINTS_MAX, "test setup: too many points");
    }
    wire_t in = {0}, out;
    wire_add(&in, "jobs", WIRE_BYTES, jobs, sizeof jobs);
    judge_produce("lit", &in, &out);
    const float(*results)[4];
    int total = 0, wanted = 0;
    for (int k = 0; k < CONFIGS; k++) wanted += jobs[k].count;
    judge_get_array(&out, "results", sizeof *results, &results, &total);
    cr_assert_eq(total, wanted, "the producer sent %d results for %d points", total, wanted);
    int wrong = 0, shown = 0, at = 0;
    char text[3000] = "";
    size_t len = 0;
    for (int k = 0; k < CONFIGS; k++) {
        const lit_config_t *c = &configs[k];
        for (int i = 0; i < jobs[k].count; i++, at++) {
            vec3 d;
            glm_vec3_sub(jobs[k].points[i], (float *)c->light, d);
            int f = major_face(d);
            float dist = glm_vec3_norm(d), surface = c->distance[f];
            /* The ground truth: lit unless the point is farther than the
             * recorded surface plus the bias, all in world units. */
            float want = dist > surface + c->bias ? 0.0f : 1.0f, got = results[at][0];
            cr_assert(fabsf(dist - (surface + c->bias)) > 0.5f * deltas[k], "test setup: point %d is on the edge", i);
            if (fabsf(got - want) < 1e-3f) continue;
            wrong++;
            if (shown++ < 5 && len < sizeof text - 400)
                len += (size_t)snprintf(
                    text + len, sizeof text - len,
                    "\n  light (%.1f, %.1f, %.1f), u_far = %g, u_bias = %g: the face %s holds %.4f (a surface %.3f "
                    "from the light); a point at distance %.4f from the light towards (%.2f, %.2f, %.2f) must be %s, "
                    "got %g",
                    c->light[0], c->light[1], c->light[2], c->far, c->bias, names[f], surface / c->far, surface, dist,
                    d[0] / dist, d[1] / dist, d[2] / dist, want ? "lit (1)" : "in shadow (0)", got);
        }
    }
    cr_expect(wrong == 0,
              "cube_shadow_lit() is wrong at %d of %d points, with a cube map whose faces each hold one stored "
              "value:%s%s",
              wrong, total, text, shown > 5 ? "\n  ..." : "");
    wire_free(&in), wire_free(&out);
}
