/* Lab 03 — graded tests of going further: the six faces in one layered
 * pass (shaders/cube_layers.geom, passes = layered). Each face of the cube
 * map the lab renders is compared texel by texel with distances ray-cast
 * from the light through the texel's centre, along the direction GL's
 * cube-map sampling reads there (OpenGL 4.5 core, §8.13, table 8.19); and
 * the shadow mask the lab then draws with it, with the ray-cast truth. */
#include <math.h>
#include <stdio.h>

#include <criterion/criterion.h>

#include "judge.h"
#include "oracle.h"
#include "shadelab/rt.h"
#include "world.h"

static const char *names[6] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};

/* The faces are 256 texels a side (cube_size's first item): small enough to
 * hand back, each texel still a fraction of a degree. */
#define SIDE      256
#define CUBE_SIZE "cube_size=256"
#define LIGHT     "0.3,2,0.4" /* the default: casters on every side */
#define FAR       15.0f
#define FAR_SET   "far=15"
#define REQUIRED  0.99  /* of the compared texels of every face */
#define SHOWN_FAR 10.0f /* report images: distances 0 .. 10 as black .. white */

/* A texel agrees when its distance (stored value × far) is within this of
 * the ray-cast one: the depth buffer's 24 bits and the rasteriser's
 * sub-pixel snapping are far below it, a wrong face or position far above. */
static float tolerance(float dist) { return 0.005f + 0.002f * dist; }

/* The direction GL's face selection reads at texel (x, row) of face f, rows
 * as tex_read gives them (row 0 is t = 1): the inverse of table 8.19. */
static void texel_direction(int f, int x, int row, vec3 d) {
    float sc = 2.0f * ((float)x + 0.5f) / SIDE - 1.0f, tc = 2.0f * ((float)(SIDE - 1 - row) + 0.5f) / SIDE - 1.0f;
    switch (f) {
    case 0: glm_vec3_copy((vec3){1.0f, -tc, -sc}, d); break;
    case 1: glm_vec3_copy((vec3){-1.0f, -tc, sc}, d); break;
    case 2: glm_vec3_copy((vec3){sc, 1.0f, tc}, d); break;
    case 3: glm_vec3_copy((vec3){sc, -1.0f, -tc}, d); break;
    case 4: glm_vec3_copy((vec3){sc, -tc, 1.0f}, d); break;
    default: glm_vec3_copy((vec3){-sc, -tc, -1.0f}, d); break;
    }
    glm_vec3_normalize(d);
}

/* The truth of one face: the distance to the first surface along each
 * texel's direction, and whether the texel is comparable: the surfaces of
 * its four neighbours are the same object at nearly the same distance, so
 * that the texel lies neither on a silhouette nor on a surface so oblique
 * that a fraction of a texel changes the distance much. */
typedef struct face_truth_t {
    float dist[SIDE * SIDE];
    int object[SIDE * SIDE];
    bool comparable[SIDE * SIDE];
    int compared;
} face_truth_t;

static void truth_faces(app_t *app, const vec3 light, face_truth_t *truth) {
    rt_scene_t *rt = rt_create_scene(app_scene(app), true);
    cr_assert(rt, "test setup: no ray-casting scene");
    for (int f = 0; f < 6; f++) {
        face_truth_t *t = &truth[f];
        for (int y = 0; y < SIDE; y++)
            for (int x = 0; x < SIDE; x++) {
                vec3 d;
                texel_direction(f, x, y, d);
                rt_hit_t hit;
                bool any = rt_trace(rt, light, d, 0.0f, INFINITY, &hit);
                t->dist[y * SIDE + x] = any ? hit.t : INFINITY;
                t->object[y * SIDE + x] = any ? hit.object : -1;
            }
        t->compared = 0;
        for (int y = 0; y < SIDE; y++)
            for (int x = 0; x < SIDE; x++) {
                int i = y * SIDE + x;
                bool ok = t->object[i] >= 0 && t->dist[i] < FAR;
                static const int nb[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
                for (int k = 0; k < 4 && ok; k++) {
                    int nx = x + nb[k][0], ny = y + nb[k][1];
                    if (nx < 0 || ny < 0 || nx >= SIDE || ny >= SIDE) continue;
                    int j = ny * SIDE + nx;
                    ok = t->object[j] == t->object[i] && fabsf(t->dist[j] - t->dist[i]) < 0.05f * t->dist[i];
                }
                t->comparable[i] = ok;
                t->compared += ok;
            }
    }
    rt_destroy(rt);
}

typedef struct face_stats_t {
    int agree, nearer, farther, cleared;
    double agreement;
} face_stats_t;

/* A face as rendered (stored distance / far per texel) against a truth. */
static face_stats_t compare_face(const img_t *face, const face_truth_t *t) {
    face_stats_t s = {0};
    for (int i = 0; i < SIDE * SIDE; i++) {
        float got = face->data[i * face->channels];
        if (got >= 0.99999f) s.cleared++;
        if (!t->comparable[i]) continue;
        float dist = got * FAR, want = t->dist[i];
        if (fabsf(dist - want) <= tolerance(want))
            s.agree++;
        else if (dist < want)
            s.nearer++;
        else
            s.farther++;
    }
    s.agreement = t->compared ? (double)s.agree / t->compared : 0.0;
    return s;
}

/* Six faces side by side, distances 0 .. SHOWN_FAR as grey, for the report. */
static void report_strip(const char *name, const char *suffix, const float *const dist[6], int stride, float scale) {
    img_t strip = {0};
    img_alloc(&strip, 6 * SIDE, SIDE, 3);
    for (int f = 0; f < 6; f++)
        for (int y = 0; y < SIDE; y++)
            for (int x = 0; x < SIDE; x++) {
                float v = dist[f][(y * SIDE + x) * stride] * scale / SHOWN_FAR;
                v = v < 0.0f ? 0.0f : v > 1.0f ? 1.0f : v;
                for (int c = 0; c < 3; c++) img_px(&strip, f * SIDE + x, y)[c] = v;
            }
    report_image(name, suffix, &strip);
    img_free(&strip);
}

Test(layered, every_face_matches_ray_cast, .timeout = 60) {
    const char *sets[] = {"light_position=" LIGHT, FAR_SET, CUBE_SIZE, "passes=layered", NULL};
    app_t *app = judge_open(64, 64, "overview", sets);
    vec3 light;
    lab03_light_position(app, light);
    static face_truth_t truth[6];
    truth_faces(app, light, truth);

    wire_t in = {0}, out;
    judge_lab_request(app, &in);
    judge_produce_limited("cube", &in, 4.0, &out);
    img_t layered[6] = {{0}}, six[6] = {{0}};
    for (int f = 0; f < 6; f++) {
        char name[8];
        snprintf(name, sizeof name, "face%d", f);
        judge_get_image(&out, name, SIDE, SIDE, &layered[f]);
        snprintf(name, sizeof name, "six%d", f);
        judge_get_image(&out, name, SIDE, SIDE, &six[f]);
    }

    const char *report = "layered__every_face_matches_ray_cast";
    bool reported = false;
    for (int f = 0; f < 6; f++) {
        cr_assert(truth[f].compared > SIDE * SIDE / 2, "test setup: only %d texels of face %s to compare",
                  truth[f].compared, names[f]);
        face_stats_t s = compare_face(&layered[f], &truth[f]);
        if (s.agreement >= REQUIRED) continue;
        if (!reported) {
            const float *want[6], *got[6];
            for (int k = 0; k < 6; k++) want[k] = truth[k].dist, got[k] = layered[k].data;
            report_strip(report, "expected", want, 1, 1.0f);
            report_strip(report, "actual", got, layered[0].channels, FAR);
            reported = true;
        }
        /* What the face holds instead, to say where the mistake is. */
        char why[512];
        int other = -1;
        for (int k = 0; k < 6 && other < 0; k++)
            if (k != f && compare_face(&layered[f], &truth[k]).agreement >= 0.9) other = k;
        face_stats_t by_six = compare_face(&six[f], &truth[f]);
        if (s.cleared > SIDE * SIDE * 99 / 100)
            snprintf(why, sizeof why,
                     "the layer holds nothing but the cleared far value: no triangle reached layer %d — every "
                     "vertex emitted for face %s needs gl_Layer = %d, for each of the six faces",
                     f, names[f], f);
        else if (other >= 0)
            snprintf(why, sizeof why,
                     "layer %d holds what face %s sees: the vertices sent to layer %d must be transformed by "
                     "u_face_view_proj[%d], the matrix of the same face as gl_Layer",
                     f, names[other], f, f);
        else if (by_six.agreement < REQUIRED)
            snprintf(why, sizeof why,
                     "the six passes get this face wrong too (%.1f%% agree): fix cube_face_view(), "
                     "cube_face_proj() and stored_distance() first (the faces:: and distance:: tests)",
                     100.0 * by_six.agreement);
        else
            snprintf(why, sizeof why,
                     "the six passes, with the same matrices, get it right, so the difference is in what the "
                     "geometry shader emits: each vertex needs gl_Position = u_face_view_proj[%d] × its world "
                     "position and v_world_pos = that world position (stored_distance() reads it), and each "
                     "face's triangle a primitive of its own (EndPrimitive())",
                     f);
        cr_expect(false,
                  "passes = layered (shaders/cube_layers.geom), light at (%s), u_far = %g: face %s of the cube map "
                  "agrees with the distances "
                  "ray-cast from the light on %.2f%% of %d texels (need %.0f%%, within 0.005 + 0.2%% of the "
                  "distance): %d hold a nearer surface, %d a farther one — %s. See %s "
                  "and %s (faces +X -X +Y -Y +Z -Z, distance 0..10 as black..white)",
                  LIGHT, FAR, names[f], 100.0 * s.agreement, truth[f].compared, 100.0 * REQUIRED, s.nearer, s.farther,
                  why, report_path(report, "actual"), report_path(report, "expected"));
    }
    for (int f = 0; f < 6; f++) img_free(&layered[f]), img_free(&six[f]);
    wire_free(&in), wire_free(&out);
    app_close(app);
}

/* The lab with passes = layered, end to end: the shadow mask drawn with the
 * layered cube against the ray-cast truth, as the render tests check it. */
Test(layered, shadow_mask_overview, .timeout = 60) {
    const char *sets[] = {"light_position=" LIGHT, "passes=layered", NULL};
    enum { W = 400, H = 300, BAND = 3 };
    app_t *app = judge_open(W, H, "overview", sets);
    oracle_light_t ol = {.directional = false};
    lab03_light_position(app, ol.dir_or_pos);
    const char *name = "layered__shadow_mask_overview";
    mask_stats_t s = oracle_check_mask(app, ol, BAND, REQUIRED, name);
    cr_expect(s.compared > W * H / 2, "too few pixels to compare (%d)", s.compared);
    cr_expect(s.agreement >= REQUIRED,
              "passes = layered, light at (%s), camera 'overview': the shadow mask drawn with the cube map of "
              "shaders/cube_layers.geom agrees with the ray-cast truth on %.2f%% of %d pixels (need %.0f%%): %d "
              "wrongly shadowed, %d wrongly lit. See %s; the cube_faces view with passes = layered shows the "
              "layers",
              LIGHT, 100.0 * s.agreement, s.compared, 100.0 * REQUIRED, s.wrongly_shadowed, s.wrongly_lit,
              report_path(name, "difference"));
    cr_expect(oracle_found_shadows(&s, 0.005, ORACLE_SHADOWS_FOUND),
              "passes = layered, light at (%s), camera 'overview': of the %d pixels in shadow here, the mask drawn "
              "with the cube map of shaders/cube_layers.geom has only %.1f%% in shadow (90%% needed). See %s "
              "(green: wrongly lit)",
              LIGHT, s.shadowed, 100.0 * s.shadowed_found, report_path(name, "difference"));
    app_close(app);
}
