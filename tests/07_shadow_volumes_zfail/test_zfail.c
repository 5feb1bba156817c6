/* Lab 07 — graded tests: closed capped volumes, homogeneous extrusion, the
 * infinite projection, the z-fail pass state, z-fail against ray casting
 * where z-pass fails (eye in a volume, near plane cutting one), a far
 * receiver, and the mixed-mode choice against ray-cast answers. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <criterion/criterion.h>

#include "cases.h"
#include "glstate.h"
#include "judge.h"
#include "oracle.h"
#include "shadelab/gl.h"
#include "shadelab/log.h"
#include "shadelab/rt.h"
#include "stencil_sim.h"
#include "student.h"
#include "world.h"

#define W 400
#define H 225

static void mesh(int which, mesh_cpu_t *m) {
    cr_assert(make_mesh(which, lab_world.root_dir, m), "test mesh %s: %s", mesh_names[which], log_last_error());
}

/* A whole volume from the student's functions on the kit's silhouette, as
 * the producer builds it for test mesh `which`. */
typedef struct volume_t {
    vec4 *v;
    int sides, near, far;
} volume_t;

static void build_volume(int which, const mesh_cpu_t *m, const vol_light_t *l, volume_t *vol) {
    vol_adjacency_t adj;
    char why[256];
    cr_assert(vol_adjacency_alloc(&adj, m) && vol_build_adjacency(m, &adj, why, (int)sizeof why));
    vol_segment_t *sil = malloc(sizeof *sil * (size_t)adj.edge_count);
    int ns = vol_find_silhouette(m, &adj, l, sil);
    int tris = m->index_count / 3;
    wire_t in = {0}, out;
    wire_add(&in, "mesh", WIRE_BYTES, &which, sizeof which);
    wire_add(&in, "light", WIRE_BYTES, l, sizeof *l);
    judge_produce("volume", &in, &out);
    JUDGE_GET(&out, "sides", vol->sides);
    JUDGE_GET(&out, "near", vol->near);
    JUDGE_GET(&out, "far", vol->far);
    const vec4 *v;
    int n;
    judge_get_array(&out, "vertices", sizeof(vec4), &v, &n);
    cr_assert_eq(vol->sides, VOL_VERTICES_PER_EDGE * ns, "extrude_to_infinity: %d edges give %d vertices, got %d", ns,
                 VOL_VERTICES_PER_EDGE * ns, vol->sides);
    cr_assert(vol->near >= 0 && vol->near <= 3 * tris && vol->near % 3 == 0, "near_cap returned %d", vol->near);
    cr_assert(vol->far >= 0 && vol->far <= 3 * tris && vol->far % 3 == 0, "far_cap returned %d", vol->far);
    cr_assert_eq(n, vol->sides + vol->near + vol->far, "the lab's process sent %d vertices", n);
    vol->v = malloc(sizeof(vec4) * (size_t)(n > 0 ? n : 1));
    memcpy(vol->v, v, sizeof(vec4) * (size_t)n);
    free(sil);
    vol_adjacency_free(&adj);
    wire_free(&in), wire_free(&out);
}

/* ---- caps and extrusion ---------------------------------------------------------------- */

/* A homogeneous vertex as a key: points by position, points at infinity by
 * their unit direction (any positive multiple is the same point). */
static void key_of(const vec4 v, float out[4]) {
    if (fabsf(v[3]) < 1e-6f) {
        float n = sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        for (int k = 0; k < 3; k++) out[k] = n > 0 ? v[k] / n : 0;
        out[3] = 0;
    } else {
        for (int k = 0; k < 3; k++) out[k] = v[k] / v[3];
        out[3] = 1;
    }
}

/* Every edge of the volume's triangles used exactly once in each direction
 * (triangles whose three vertices are one point — a directional light's far
 * cap — have no edges). */
static void check_closed(const volume_t *vol, const char *what) {
    int n = vol->sides + vol->near + vol->far;
    float(*keys)[4] = malloc(sizeof *keys * (size_t)n);
    int *id = malloc(sizeof(int) * (size_t)n), ids = 0;
    for (int i = 0; i < n; i++) {
        key_of(vol->v[i], keys[i]);
        id[i] = -1;
        for (int j = 0; j < i && id[i] < 0; j++)
            if (fabsf(keys[i][0] - keys[j][0]) + fabsf(keys[i][1] - keys[j][1]) + fabsf(keys[i][2] - keys[j][2]) <
                    1e-6f &&
                keys[i][3] == keys[j][3])
                id[i] = id[j];
        if (id[i] < 0) id[i] = ids++;
    }
    int bad = 0, first_a = -1, first_b = -1, fw = 0, bw = 0;
    /* Triangles with a repeated vertex (a directional light's sides and far
     * cap meet in one point at infinity) cover nothing and have no edges. */
#define DEGENERATE(t)                                                                                                  \
    (id[3 * (t)] == id[3 * (t) + 1] || id[3 * (t) + 1] == id[3 * (t) + 2] || id[3 * (t)] == id[3 * (t) + 2])
    for (int t = 0; t < n / 3 && !bad; t++)
        for (int k = 0; k < 3 && !bad; k++) {
            if (DEGENERATE(t)) break;
            int a = id[3 * t + k], b = id[3 * t + (k + 1) % 3];
            int forward = 0, backward = 0;
            for (int u = 0; u < n / 3; u++)
                for (int q = 0; q < 3 && !DEGENERATE(u); q++) {
                    int c = id[3 * u + q], d = id[3 * u + (q + 1) % 3];
                    forward += c == a && d == b;
                    backward += c == b && d == a;
                }
            if (forward != backward || forward < 1) {
                bad = 1, first_a = a, first_b = b, fw = forward, bw = backward;
                if (getenv("DEBUG_CLOSED"))
                    for (int u = 0; u < n / 3; u++)
                        for (int q = 0; q < 3; q++) {
                            int c = id[3 * u + q], d = id[3 * u + (q + 1) % 3];
                            if ((c == a && d == b) || (c == b && d == a))
                                fprintf(stderr, "tri %d (%s) %d %d %d: (%g %g %g %g) (%g %g %g %g) (%g %g %g %g)\n", u,
                                        3 * u < vol->sides               ? "side"
                                        : 3 * u < vol->sides + vol->near ? "near"
                                                                         : "far",
                                        id[3 * u], id[3 * u + 1], id[3 * u + 2], vol->v[3 * u][0], vol->v[3 * u][1],
                                        vol->v[3 * u][2], vol->v[3 * u][3], vol->v[3 * u + 1][0], vol->v[3 * u + 1][1],
                                        vol->v[3 * u + 1][2], vol->v[3 * u + 1][3], vol->v[3 * u + 2][0],
                                        vol->v[3 * u + 2][1], vol->v[3 * u + 2][2], vol->v[3 * u + 2][3]);
                        }
            }
        }
    cr_expect(!bad,
              "%s: the volume (sides + near cap + far cap) is not closed: an edge is used %d times one way and %d "
              "the other (a closed volume uses every edge as often one way as the other: once each, or twice where "
              "the silhouette passes a vertex twice); vertices %d-%d",
              what, fw, bw, first_a, first_b);
    free(keys);
    free(id);
}

Test(caps, volumes_are_closed) {
    for (int which = 0; which < MESHES; which++) {
        mesh_cpu_t m;
        mesh(which, &m);
        for (int li = 0; li < LIGHTS; li++) {
            volume_t vol;
            build_volume(which, &m, &lights[li], &vol);
            char what[64];
            snprintf(what, sizeof what, "%s, %s light %d", mesh_names[which],
                     lights[li].directional ? "directional" : "point", li);
            check_closed(&vol, what);
            free(vol.v);
        }
        mesh_free(&m);
    }
}

Test(caps, near_and_far_caps) {
    mesh_cpu_t m;
    mesh(MESH_BUNNY, &m);
    int tris = m.index_count / 3;
    for (int li = 0; li < LIGHTS; li++) {
        const vol_light_t *l = &lights[li];
        volume_t vol;
        build_volume(MESH_BUNNY, &m, l, &vol);
        int facing = 0;
        for (int t = 0; t < tris; t++) facing += vol_faces_light(&m, t, l);
        cr_expect_eq(vol.near, 3 * facing, "the near cap is the %d light-facing triangles (%d vertices), got %d",
                     facing, 3 * facing, vol.near);
        cr_expect_eq(vol.far, 3 * (tris - facing), "the far cap is the %d other triangles, got %d vertices",
                     tris - facing, vol.far);
        for (int i = 0; i < vol.near; i++)
            cr_assert(vol.v[vol.sides + i][3] == 1.0f, "near cap vertex %d has w = %g: the near cap lies on the caster",
                      i, vol.v[vol.sides + i][3]);
        for (int i = 0; i < vol.far; i++)
            cr_assert(vol.v[vol.sides + vol.near + i][3] == 0.0f,
                      "far cap vertex %d has w = %g: the far cap is at infinity", i,
                      vol.v[vol.sides + vol.near + i][3]);
        free(vol.v);
    }
    mesh_free(&m);
}

Test(extrusion, homogeneous_w_zero) {
    vec3 v = {1.0f, 2.0f, 3.0f};
    vol_light_t ls[2] = {{false, {0.5f, 4.0f, 1.0f}}, {true, {0.0f, 0.8f, 0.6f}}};
    vec4 pts[2], p;
    wire_t in = {0}, out;
    wire_add(&in, "point", WIRE_BYTES, v, sizeof(vec3));
    wire_add(&in, "lights", WIRE_BYTES, ls, sizeof ls);
    judge_produce("infinity", &in, &out);
    judge_get(&out, "points", pts, sizeof pts);
    wire_free(&in), wire_free(&out);
    glm_vec4_copy(pts[0], p);
    cr_expect(p[3] == 0.0f, "a point at infinity has w = 0, got %g", p[3]);
    vec3 away = {0.5f, -2.0f, 2.0f};
    float len = sqrtf(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    cr_expect(len > 0 && fabsf(glm_vec3_dot(p, away) / (len * glm_vec3_norm(away)) - 1.0f) < 1e-5f,
              "point light: (v - l, 0) points away from the light; got (%g, %g, %g)", p[0], p[1], p[2]);
    glm_vec4_copy(pts[1], p);
    len = sqrtf(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    cr_expect(p[3] == 0.0f && len > 0 && fabsf(p[1] / len + 0.8f) < 1e-5f && fabsf(p[2] / len + 0.6f) < 1e-5f,
              "directional light towards d: (-d, 0); got (%g, %g, %g, %g)", p[0], p[1], p[2], p[3]);
    /* The sides: two ends on the edge (w = 1), the rest at infinity along a - l / b - l. */
    mesh_cpu_t m;
    mesh(MESH_BOX, &m);
    for (int li = 0; li < LIGHTS; li++) {
        const vol_light_t *l = &lights[li];
        volume_t vol;
        build_volume(MESH_BOX, &m, l, &vol);
        for (int q = 0; q < vol.sides / VOL_VERTICES_PER_EDGE; q++) {
            const vec4 *s = vol.v + VOL_VERTICES_PER_EDGE * q;
            int finite = 0, infinite = 0;
            for (int k = 0; k < 6; k++) {
                if (s[k][3] == 1.0f)
                    finite++;
                else
                    infinite++;
            }
            cr_assert(
                finite == 3 && infinite == 3,
                "side %d: each of its two triangles has edge ends (w = 1) and ends at infinity (w = 0): %d and %d", q,
                finite, infinite);
            /* Each point at infinity lies along the light's ray through an end of the edge. */
            for (int k = 0; k < 6; k++) {
                if (s[k][3] != 0.0f) continue;
                bool along = false;
                for (int j = 0; j < 6 && !along; j++) {
                    if (s[j][3] != 1.0f) continue;
                    vec3 ray;
                    if (l->directional)
                        glm_vec3_negate_to((float *)l->vector, ray);
                    else
                        glm_vec3_sub((float *)s[j], (float *)l->vector, ray);
                    float c = glm_vec3_dot((float *)s[k], ray) / (glm_vec3_norm((float *)s[k]) * glm_vec3_norm(ray));
                    along = c > 1.0f - 1e-5f;
                }
                cr_assert(along, "side %d, vertex %d: a point at infinity not in the light's direction from the edge",
                          q, k);
            }
        }
        free(vol.v);
    }
    mesh_free(&m);
}

/* ---- projection ---------------------------------------------------------------------- */

/* Several (fovy in degrees, aspect, near), none of them all the lab's
 * defaults, so that a number taken from the worked example shows. */
static const float projections[][3] = {
    {55.0f, 16.0f / 9.0f, 0.1f}, {30.0f, 0.75f, 0.37f}, {90.0f, 1.0f, 1.5f}, {70.0f, 2.35f, 0.013f}};
#define PROJECTIONS ((int)(sizeof projections / sizeof projections[0]))

Test(projection, infinite_far_plane) {
    float in[PROJECTIONS][3];
    for (int i = 0; i < PROJECTIONS; i++)
        in[i][0] = glm_rad(projections[i][0]), in[i][1] = projections[i][1], in[i][2] = projections[i][2];
    wire_t win = {0}, out;
    wire_add(&win, "cases", WIRE_BYTES, in, sizeof in);
    judge_produce("projection", &win, &out);
    mat4 got[PROJECTIONS];
    judge_get(&out, "proj", got, sizeof got);
    wire_free(&win), wire_free(&out);
    for (int i = 0; i < PROJECTIONS; i++) {
        float fovy = in[i][0], aspect = in[i][1], n = in[i][2];
        mat4 ref;
        float(*p)[4] = got[i];
        glm_perspective(fovy, aspect, n, 1e9f, ref);
        int wrong = 0;
        for (int c = 0; c < 4; c++)
            for (int r = 0; r < 4; r++)
                if (!(fabsf(p[c][r] - ref[c][r]) < 1e-4f * (1.0f + fabsf(ref[c][r]))) && wrong++ == 0)
                    cr_expect(false,
                              "infinite_perspective(fovy %g deg, aspect %g, near %g): element [column %d][row %d] is "
                              "%g; the limit of the perspective matrix as far -> infinity has %g (take each "
                              "element's limit as f grows; the near plane must still map to -1)",
                              projections[i][0], aspect, n, c, r, p[c][r], ref[c][r]);
        /* The near plane maps to depth -1, points at infinity to +1 (never beyond). */
        vec4 near = {0.0f, 0.0f, -n, 1.0f}, inf = {0.3f, -0.2f, -1.0f, 0.0f}, cn, ci;
        glm_mat4_mulv(p, near, cn);
        glm_mat4_mulv(p, inf, ci);
        cr_expect(cn[3] != 0 && fabsf(cn[2] / cn[3] + 1.0f) < 1e-4f,
                  "infinite_perspective(fovy %g deg, aspect %g, near %g): a point on the near plane must map to ndc "
                  "z = -1, got %g",
                  projections[i][0], aspect, n, cn[3] != 0 ? cn[2] / cn[3] : INFINITY);
        cr_expect(ci[3] > 0.0f && fabsf(ci[2] / ci[3] - 1.0f) < 1e-5f,
                  "infinite_perspective(fovy %g deg, aspect %g, near %g): a point at infinity in front of the eye "
                  "must map to ndc z = 1 (on the far plane, not beyond), got %g",
                  projections[i][0], aspect, n, ci[3] != 0 ? ci[2] / ci[3] : INFINITY);
    }
}

/* ---- pass state ------------------------------------------------------------------------ */

/* zfail_stencil() ran from each start state of glstate.h; its draws are
 * judged by what GL would do with them, so any encoding of the same effect
 * passes (GL_LEQUAL for GL_LESS, GL_GEQUAL with the counting moved to the
 * depth-pass slot, glFrontFace(GL_CW) with the face names swapped, wrapping
 * operations in either order ...). */

/* The first pixel case whose final stencil is not the count before plus
 * the number of volumes that hold the visible point; false if none.
 * Behind the surface there are at least as many back faces as front ones
 * (the ray leaves every volume that holds the point); in front, anything
 * (the eye may be inside volumes). */
static bool wrong_pixel(const pass_record_t *calls, int count, stencil_pixel_t *bad, int *got) {
    for (int before = 0; before <= 2; before += 2)
        for (int f = 0; f <= 2; f++)
            for (int b = 0; b <= 2; b++)
                for (int hb = 0; hb <= 2; hb++)
                    for (int hf = 0; hf <= hb; hf++)
                        for (int order = 0; order < 3; order++) {
                            stencil_pixel_t c = {f, b, hf, hb, before, order};
                            int s = stencil_simulate(calls, count, &c);
                            if (s != before + hb - hf) {
                                *bad = c, *got = s;
                                return true;
                            }
                        }
    return false;
}

/* The checks every draw of the pass shares. */
static void check_zfail_draw(const char *who, const pass_record_t *r, int i) {
    const draw_state_t *s = &r->gl;
    stencil_check_counting_draw(who, r, i);
    cr_expect(s->depth_test && stencil_depth_passes(s, true) != stencil_depth_passes(s, false),
              "%s, draw %d: the depth test must be on and tell the volume faces behind the visible surface from "
              "those in front of it (depth test %s, function 0x%x)",
              who, i, stencil_onoff(s->depth_test), s->depth_func);
    cr_expect(r->stencil_seen == STENCIL_BEFORE,
              "%s, draw %d: the stencil held %d before the pass and %d when the volumes were drawn: zfail_stencil() "
              "adds to the counts already there (mixed mode's z-pass casters share the buffer), it does not clear "
              "them",
              who, i, STENCIL_BEFORE, r->stencil_seen);
}

/* Whether the count the draws leave is right at every pixel case. */
static void check_counts_simulated(const char *who, const pass_record_t *calls, int n) {
    stencil_pixel_t c;
    int got;
    if (!wrong_pixel(calls, n, &c, &got)) return;
    char draws[1024];
    stencil_describe_draws(calls, n, draws, sizeof draws);
    cr_expect(false,
              "%s: at a pixel with %d front and %d back faces of the volumes behind the visible surface (%d and %d in "
              "front of it; %s), starting from %d the stencil ends at %d, not %d: z-fail counts where the depth test "
              "fails, back faces +1 and front faces -1, and nothing in front of the surface (8 bits: a decrement "
              "that saturates stops at 0; which operations undo each other in any order?)%s",
              who, c.hidden_front, c.hidden_back, c.front, c.back, stencil_order_names[c.order], c.before, got,
              c.before + c.hidden_back - c.hidden_front, draws);
}

static const stencil_pass_check_t pass_check = {"zfail_pass", "zfail_stencil", check_zfail_draw,
                                                check_counts_simulated};

Test(passes, zfail_two_pass) { stencil_check_pass(&pass_check, false); }
Test(passes, zfail_single_pass) { stencil_check_pass(&pass_check, true); }

/* ---- rendering ------------------------------------------------------------------------- */

static oracle_light_t light_of(app_t *app) {
    vol_light_t l;
    lab07_light(app, &l);
    return oracle_light(l.directional, l.vector);
}

/* The shadow mask of preset with the parameter assignments sets (NULL-ended)
 * against ray casting: the fraction of pixels that agree. */
static double mask_agreement(const char *preset, const char *const *sets, const char *name, double required) {
    app_t *app = judge_open(W, H, preset, sets);
    mask_stats_t s = oracle_check_volume_mask(app, light_of(app), 1, required, name);
    app_close(app);
    return s.agreement;
}

/* The number of near-rectangle sample points inside some volume, and the
 * eye's own count. */
static int near_points_in_shadow(app_t *app, int *eye_count, int only) {
    vec3 q[4];
    lab07_near_rectangle(app, q);
    oracle_light_t l = light_of(app);
    oracle_counter_t *counter = oracle_counter_create(app, only);
    *eye_count = oracle_counter_at(counter, l, app_camera(app)->eye);
    int inside = 0;
    for (int j = 0; j <= 8; j++)
        for (int i = 0; i <= 8; i++) {
            vec3 a, b, p;
            glm_vec3_lerp(q[0], q[1], (float)i / 8, a);
            glm_vec3_lerp(q[3], q[2], (float)i / 8, b);
            glm_vec3_lerp(a, b, (float)j / 8, p);
            inside += oracle_counter_at(counter, l, p) > 0;
        }
    oracle_counter_destroy(counter);
    return inside;
}

/* With the eye inside a volume (eye_inside) or the near plane cutting one,
 * z-fail with the stencil counted as `stencil` (two_pass, single_pass)
 * agrees with ray casting, where z-pass does not. */
static void zfail_beats_zpass(const char *preset, bool eye_inside, const char *stencil) {
    app_t *app = judge_open(W, H, preset, NULL);
    int eye, near = near_points_in_shadow(app, &eye, -1);
    if (eye_inside)
        cr_assert(eye > 0, "preset %s: the eye should be inside a volume", preset);
    else
        cr_assert(eye == 0 && near > 0,
                  "preset %s: the eye outside every volume, the near plane cutting one (eye %d, %d "
                  "near points in shadow)",
                  preset, eye, near);
    app_close(app);
    char name[96];
    snprintf(name, sizeof name, "render__%s_zfail", preset);
    double zfail = mask_agreement(preset, (const char *const[]){"method=zfail", stencil, NULL}, name, 0.995);
    cr_expect(zfail >= 0.995,
              "%s, z-fail (%s): the shadow mask agrees with ray casting on %.2f%% of pixels (needs 99.5%%): check "
              "point_at_infinity(), extrude_to_infinity(), near_cap()/far_cap(), infinite_perspective() and "
              "zfail_stencil(%s)",
              preset, stencil, 100 * zfail, strstr(stencil, "single") ? "true" : "false");
    snprintf(name, sizeof name, "render__%s_zpass", preset);
    double zpass = mask_agreement(preset, (const char *const[]){"method=zpass", NULL}, name, 0.0);
    cr_expect(zpass < 0.97, "%s: z-pass should be visibly wrong here (it agrees on %.2f%%): the test's premise", preset,
              100 * zpass);
}

/* The two ways of counting, one preset each: every render draws the volumes
 * of both kinds of pass. */
Test(render, zfail_with_the_eye_in_shadow) { zfail_beats_zpass("eye_in_shadow", true, "stencil=two_pass"); }
Test(render, zfail_with_the_near_plane_in_a_volume) { zfail_beats_zpass("near_plane", false, "stencil=single_pass"); }

/* The far wall, 60 units away, gets the knot's shadow only from volumes
 * that reach infinity, seen through a projection whose far plane is there. */
Test(render, far_receiver_is_shadowed) {
    app_t *app = judge_open(W, H, "far_receiver", (const char *const[]){"method=zfail", NULL});
    img_t mask = {0}, points = {0}, truth = {0};
    judge_render(app, "shadow_mask", &mask, NULL, NULL);
    /* The visible points from eye rays: the judge's own projection stops
     * short of infinity, rays do not. */
    cr_assert(oracle_visible_points(app, W, H, &points));
    cr_assert(oracle_volume_counts(app, light_of(app), W, H, &truth, NULL));
    for (int i = 0; i < W * H; i++) truth.data[i] = truth.data[i] < 0 ? -1.0f : truth.data[i] == 0 ? 1.0f : 0.0f;
    int far_shadow = 0, far_agree = 0, far_total = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            const float *p = img_px(&points, x, y);
            float t = *img_px(&truth, x, y);
            if (isnan(p[0]) || t < 0) continue;
            if (p[2] > -50.0f) continue; /* only the far wall */
            far_total++;
            far_shadow += t == 0.0f;
            far_agree += (img_px(&mask, x, y)[0] > 0.5f) == (t > 0.5f);
        }
    cr_assert(far_total > 1000, "test setup: the far wall is not in view (%d pixels)", far_total);
    cr_assert(far_shadow > 200, "test setup: the preset should show a shadow on the far wall (%d pixels)", far_shadow);
    cr_expect(far_agree >= 0.99 * far_total,
              "the far wall's shadows agree with ray casting on %d of %d pixels: volumes must reach infinity (w = 0: "
              "point_at_infinity(), far_cap()) and the projection's far plane be at infinity (infinite_perspective())",
              far_agree, far_total);
    img_free(&mask), img_free(&points), img_free(&truth);
    app_close(app);
}

Test(render, mixed_mode_matches_ray_casting) {
    const char *const mixed[] = {"method=mixed", NULL};
    double a = mask_agreement("eye_in_shadow", mixed, "render__eye_in_shadow_mixed", 0.995);
    cr_expect(a >= 0.995,
              "mixed mode, eye in shadow: %.2f%% agree (needs 99.5%%): needs_zfail() must pick z-fail for the casters "
              "whose volumes hold near-plane points, and zfail_stencil() add to the z-pass counts",
              100 * a);
    a = mask_agreement("overview", mixed, "render__overview_mixed", 0.995);
    cr_expect(a >= 0.995,
              "mixed mode, overview: %.2f%% agree (needs 99.5%%): z-pass and z-fail counts share one stencil buffer "
              "(zfail_stencil() adds to it), and needs_zfail() decides per caster",
              100 * a);
}

/* ---- mixed mode --------------------------------------------------------------------------- */

/* needs_zfail() is judged on two sets of cases, sent in one request:
 *   - each preset's casters, with the lab's light, against the ray-cast
 *     counts at 81 points of the near rectangle;
 *   - synthetic boxes, point and directional lights, eyes in and beside the
 *     boxes' shadows, near planes from 0.05 to 1.5 units, where the truth
 *     is computed for any caster that fills its box: true is required where
 *     the segment from a near-rectangle point to the light (a ray along d
 *     for a directional light) crosses the box (shrunk by 1e-3), false
 *     where the box's bounding sphere, grown by half a unit, lies wholly
 *     outside one of the planes of the region between the near rectangle
 *     and the light. Between the two the answer is free: a conservative
 *     test may say true. */

#define SYNTHETIC 96

static float rnd(uint32_t *seed, float lo, float hi) {
    *seed = *seed * 1664525u + 1013904223u;
    return lo + (hi - lo) * (float)(*seed >> 8) / 16777216.0f;
}

static void random_unit(uint32_t *seed, vec3 out) {
    do {
        for (int k = 0; k < 3; k++) out[k] = rnd(seed, -1.0f, 1.0f);
    } while (glm_vec3_norm2(out) > 1.0f || glm_vec3_norm2(out) < 0.01f);
    glm_vec3_normalize(out);
}

/* The near rectangle of an eye looking along forward (not vertical), in
 * the order of student.h: bottom-left, bottom-right, top-right, top-left. */
static void near_rectangle(const vec3 eye, const vec3 forward, float fovy, float aspect, float n, vec3 out[4]) {
    vec3 f, right, up, centre;
    glm_vec3_normalize_to((float *)forward, f);
    glm_vec3_cross(f, (vec3){0.0f, 1.0f, 0.0f}, right);
    glm_vec3_normalize(right);
    glm_vec3_cross(right, f, up);
    glm_vec3_scale(f, n, centre);
    glm_vec3_add(centre, (float *)eye, centre);
    float h = n * tanf(0.5f * fovy), w = h * aspect;
    static const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (int i = 0; i < 4; i++)
        for (int k = 0; k < 3; k++) out[i][k] = centre[k] + corners[i][0] * w * right[k] + corners[i][1] * h * up[k];
}

/* Whether the segment from p to the light (the ray along d) crosses box b
 * shrunk by `shrink` on every side: slab test. */
static bool shadowed_by_box(const vec3 p, const vol_light_t *l, const mesh_bounds_t *b, float shrink) {
    float t0 = 0.0f, t1 = l->directional ? 1e6f : 1.0f;
    for (int k = 0; k < 3; k++) {
        float lo = b->min[k] + shrink, hi = b->max[k] - shrink;
        float d = l->directional ? l->vector[k] : l->vector[k] - p[k];
        if (fabsf(d) < 1e-12f) {
            if (p[k] < lo || p[k] > hi) return false;
            continue;
        }
        float ta = (lo - p[k]) / d, tb = (hi - p[k]) / d;
        if (ta > tb) {
            float t = ta;
            ta = tb, tb = t;
        }
        t0 = ta > t0 ? ta : t0;
        t1 = tb < t1 ? tb : t1;
        if (t0 > t1) return false;
    }
    return true;
}

/* How many of 9 x 9 points of the near rectangle are in the shadow of a
 * caster that fills the case's box. */
static int near_points_behind_box(const zfail_case_t *k) {
    int inside = 0;
    for (int j = 0; j <= 8; j++)
        for (int i = 0; i <= 8; i++) {
            vec3 a, b, p;
            glm_vec3_lerp((float *)k->near[0], (float *)k->near[1], (float)i / 8, a);
            glm_vec3_lerp((float *)k->near[3], (float *)k->near[2], (float)i / 8, b);
            glm_vec3_lerp(a, b, (float)j / 8, p);
            inside += shadowed_by_box(p, &k->light, &k->bounds, 1e-3f);
        }
    return inside;
}

/* Whether the box's bounding sphere grown by margin lies wholly outside one
 * of the planes of the region between the near rectangle and the light: the
 * rectangle's own plane and one through each edge, towards the light. */
static bool clear_of_region(const zfail_case_t *k, float margin) {
    vec3 centre, inside = {0}, e1, e2, n;
    glm_vec3_center((float *)k->bounds.min, (float *)k->bounds.max, centre);
    float radius = 0.5f * glm_vec3_distance((float *)k->bounds.min, (float *)k->bounds.max) + margin;
    for (int i = 0; i < 4; i++) glm_vec3_muladds((float *)k->near[i], 0.25f, inside);
    if (k->light.directional)
        glm_vec3_add(inside, (float *)k->light.vector, inside);
    else
        glm_vec3_lerp(inside, (float *)k->light.vector, 0.5f, inside);
    for (int i = -1; i < 4; i++) {
        const float *a = k->near[i < 0 ? 0 : i];
        if (i < 0) {
            glm_vec3_sub((float *)k->near[1], (float *)k->near[0], e1);
            glm_vec3_sub((float *)k->near[3], (float *)k->near[0], e2);
        } else {
            glm_vec3_sub((float *)k->near[(i + 1) % 4], (float *)a, e1);
            if (k->light.directional)
                glm_vec3_copy((float *)k->light.vector, e2);
            else
                glm_vec3_sub((float *)k->light.vector, (float *)a, e2);
        }
        glm_vec3_cross(e1, e2, n);
        float len = glm_vec3_norm(n);
        if (len < 1e-6f) continue;
        glm_vec3_scale(n, 1.0f / len, n);
        vec3 d;
        glm_vec3_sub(inside, (float *)a, d);
        if (glm_vec3_dot(d, n) > 0.0f) glm_vec3_negate(n);
        glm_vec3_sub(centre, (float *)a, d);
        if (glm_vec3_dot(d, n) > radius) return true;
    }
    return false;
}

static void synthetic_case(zfail_case_t *k, const vec3 centre, const vec3 half, const vol_light_t *l, const vec3 eye,
                           const vec3 forward, float fovy_deg, float n) {
    *k = (zfail_case_t){.light = *l};
    glm_vec3_sub((float *)centre, (float *)half, k->bounds.min);
    glm_vec3_add((float *)centre, (float *)half, k->bounds.max);
    glm_vec3_copy((float *)eye, k->eye);
    near_rectangle(eye, forward, glm_rad(fovy_deg), 16.0f / 9.0f, n, k->near);
}

/* SYNTHETIC cases: two chosen ones, then pseudo-random ones (a fixed seed). */
static void synthetic_cases(zfail_case_t *out) {
    /* The near rectangle right under a box lit from above, the eye beside
     * the box's shadow: only a large near plane reaches into it. */
    synthetic_case(&out[0], (vec3){0.0f, 4.5f, 0.0f}, (vec3){0.5f, 0.5f, 0.5f}, &(vol_light_t){false, {0, 10, 0}},
                   (vec3){1.5f, 1.0f, 0.0f}, (vec3){-1.0f, 0.0f, 0.0f}, 60.0f, 1.5f);
    /* The lab's default directional light (azimuth 20, elevation 35), the eye
     * three units behind a box, away from the light. */
    vol_light_t sun = {
        true, {cosf(glm_rad(35)) * sinf(glm_rad(20)), sinf(glm_rad(35)), cosf(glm_rad(35)) * cosf(glm_rad(20))}};
    vec3 c = {0.5f, 1.0f, -0.5f}, eye;
    glm_vec3_scale(sun.vector, -3.0f, eye);
    glm_vec3_add(eye, c, eye);
    synthetic_case(&out[1], c, (vec3){0.5f, 0.3f, 0.7f}, &sun, eye, (vec3){0.3f, -0.2f, -1.0f}, 55.0f, 0.1f);
    static const float nears[3] = {0.05f, 0.5f, 1.5f};
    uint32_t seed = 0x07c0ffeeu;
    for (int i = 2; i < SYNTHETIC; i++) {
        vec3 centre = {rnd(&seed, -4, 4), rnd(&seed, 0.5f, 3), rnd(&seed, -4, 4)};
        vec3 half = {rnd(&seed, 0.1f, 1), rnd(&seed, 0.1f, 1), rnd(&seed, 0.1f, 1)}, away, side, eye, forward;
        vol_light_t l = {i % 2 == 1, {0}};
        if (l.directional) {
            float az = rnd(&seed, 0, 2 * GLM_PIf), el = glm_rad(rnd(&seed, 10, 80));
            glm_vec3_copy((vec3){cosf(el) * cosf(az), sinf(el), cosf(el) * sinf(az)}, l.vector);
            glm_vec3_negate_to(l.vector, away);
        } else {
            vec3 u;
            random_unit(&seed, u);
            u[1] = fabsf(u[1]) + 0.2f;
            glm_vec3_normalize(u);
            glm_vec3_scale(u, rnd(&seed, 2, 8), u);
            glm_vec3_add(centre, u, l.vector);
            glm_vec3_normalize_to(u, away);
            glm_vec3_negate(away);
        }
        /* The eye in the box's shadow or beside it. */
        float r = glm_vec3_norm(half);
        random_unit(&seed, side);
        glm_vec3_muladds(away, -glm_vec3_dot(side, away), side);
        glm_vec3_normalize(side);
        glm_vec3_copy(centre, eye);
        glm_vec3_muladds(away, r + rnd(&seed, 0.2f, 3), eye);
        /* One case in four well beside the shadow, looking away from the box:
         * mostly ones that must be false. */
        bool beside = i % 4 >= 2 && (i / 4) % 2 == 1;
        glm_vec3_muladds(side, beside ? r + rnd(&seed, 1.5f, 5) : r * rnd(&seed, 0, 1.6f), eye);
        /* Looking at the box, across the shadow or anywhere, never straight up or down. */
        int look = beside ? 2 : (i / 2) % 3, tries = 0;
        do {
            if (++tries > 8) look = 2; /* that way is too steep: any other */
            if (look == 0)
                glm_vec3_sub(centre, eye, forward);
            else if (look == 1)
                glm_vec3_copy(side, forward);
            else
                random_unit(&seed, forward);
            vec3 jitter;
            random_unit(&seed, jitter);
            glm_vec3_normalize(forward);
            glm_vec3_muladds(jitter, 0.3f, forward);
            glm_vec3_normalize(forward);
            vec3 to_box;
            glm_vec3_sub(centre, eye, to_box);
            if (beside && glm_vec3_dot(forward, to_box) > 0.0f) glm_vec3_negate(forward);
        } while (fabsf(forward[1]) > 0.9f);
        synthetic_case(&out[i], centre, half, &l, eye, forward, rnd(&seed, 40, 90), nears[(i / 6) % 3]);
    }
}

Test(mixed, picks_the_method_per_caster) {
    static const char *presets_checked[] = {"overview", "eye_in_shadow", "near_plane", "far_receiver"};
    enum { PRESET_CASES = 4 * VOL_CASTERS, CASES = PRESET_CASES + SYNTHETIC };
    /* Every case in one request: the student's answers come back with them. */
    static zfail_case_t cases[CASES];
    int inside[CASES];
    float dist[PRESET_CASES];
    for (int pi = 0; pi < 4; pi++) {
        app_t *app = judge_open(W, H, presets_checked[pi], NULL);
        vec3 near[4];
        lab07_near_rectangle(app, near);
        vol_light_t l;
        lab07_light(app, &l);
        for (int c = 0; c < VOL_CASTERS; c++) {
            zfail_case_t *k = &cases[pi * VOL_CASTERS + c];
            int eye;
            inside[pi * VOL_CASTERS + c] = near_points_in_shadow(app, &eye, c);
            k->bounds = lab07_caster_bounds(app, c);
            k->light = l;
            glm_vec3_copy((float *)app_camera(app)->eye, k->eye);
            memcpy(k->near, near, sizeof near);
            vec3 centre;
            glm_vec3_center(k->bounds.min, k->bounds.max, centre);
            dist[pi * VOL_CASTERS + c] = glm_vec3_distance(centre, k->eye);
        }
        app_close(app);
    }
    synthetic_cases(cases + PRESET_CASES);
    for (int i = PRESET_CASES; i < CASES; i++) inside[i] = near_points_behind_box(&cases[i]);
    wire_t in = {0}, out;
    wire_add(&in, "cases", WIRE_BYTES, cases, sizeof cases);
    judge_produce("needs_zfail", &in, &out);
    static zfail_case_t answered[CASES];
    judge_get(&out, "cases", answered, sizeof answered);
    wire_free(&in), wire_free(&out);
    int needed = 0, spared = 0, wrong_true = 0, wrong_false = 0;
    for (int pi = 0; pi < 4; pi++)
        for (int c = 0; c < VOL_CASTERS; c++) {
            int i = pi * VOL_CASTERS + c;
            bool answer = answered[i].answer != 0;
            /* Where near-plane points lie in the caster's volume, z-pass is wrong there. */
            if (inside[i] > 0) {
                needed++;
                cr_expect(answer,
                          "needs_zfail(), preset %s: the near plane lies in the %s's volume (%d of 81 points), so "
                          "z-pass is wrong there: needs_zfail must be true",
                          presets_checked[pi], vol_caster_names[c], inside[i]);
            }
            /* Clearly clear: far from the near plane's region. */
            if (inside[i] == 0 && dist[i] > 6.0f && presets_checked[pi][0] == 'o') {
                spared++;
                cr_expect(!answer,
                          "needs_zfail(), preset %s: the %s is far from the near plane and its volume misses it: "
                          "z-pass is safe, needs_zfail should be false",
                          presets_checked[pi], vol_caster_names[c]);
            }
        }
    cr_assert(needed > 0 && spared > 0, "the presets must include both answers (%d needing z-fail, %d not)", needed,
              spared);
    int must[2][2] = {{0}}; /* [directional][must be true] */
    for (int i = PRESET_CASES; i < CASES; i++) {
        const zfail_case_t *k = &cases[i];
        bool answer = answered[i].answer != 0, clear = clear_of_region(k, 0.5f);
        cr_assert(!(inside[i] > 0 && clear), "test setup: synthetic case %d is both shadowed and clear", i);
        if (inside[i] == 0 && !clear) continue;
        must[k->light.directional][inside[i] > 0]++;
        if (inside[i] > 0 && !answer && wrong_false++ == 0)
            cr_expect(
                false,
                "needs_zfail(): a box (%g, %g, %g)-(%g, %g, %g), a %s light (%g, %g, %g), the eye at (%g, %g, %g) "
                "with its near rectangle around (%g, %g, %g): %d of 81 near-plane points are in the shadow of "
                "a caster that fills the box, so z-pass may be wrong and needs_zfail must be true (the region "
                "between the whole near rectangle and the light, %s)",
                k->bounds.min[0], k->bounds.min[1], k->bounds.min[2], k->bounds.max[0], k->bounds.max[1],
                k->bounds.max[2], k->light.directional ? "directional" : "point", k->light.vector[0],
                k->light.vector[1], k->light.vector[2], k->eye[0], k->eye[1], k->eye[2],
                0.5f * (k->near[0][0] + k->near[2][0]), 0.5f * (k->near[0][1] + k->near[2][1]),
                0.5f * (k->near[0][2] + k->near[2][2]), inside[i],
                k->light.directional ? "a prism towards the light, along d" : "a pyramid to the light");
        if (clear && answer && wrong_true++ == 0)
            cr_expect(
                false,
                "needs_zfail(): a box (%g, %g, %g)-(%g, %g, %g), a %s light (%g, %g, %g), the eye at (%g, %g, %g): "
                "the box lies well outside one plane of the region between the near rectangle and the light, "
                "so z-pass is safe and needs_zfail should be false",
                k->bounds.min[0], k->bounds.min[1], k->bounds.min[2], k->bounds.max[0], k->bounds.max[1],
                k->bounds.max[2], k->light.directional ? "directional" : "point", k->light.vector[0],
                k->light.vector[1], k->light.vector[2], k->eye[0], k->eye[1], k->eye[2]);
    }
    cr_expect(wrong_false + wrong_true == 0,
              "needs_zfail(): %d synthetic cases answered false where z-fail is needed, "
              "%d true where z-pass is clearly safe",
              wrong_false, wrong_true);
    if (getenv("DEBUG_NEEDS_ZFAIL"))
        fprintf(stderr, "synthetic: point %d true %d false, directional %d true %d false\n", must[0][1], must[0][0],
                must[1][1], must[1][0]);
    cr_assert(must[0][1] >= 5 && must[1][1] >= 5 && must[0][0] >= 5 && must[1][0] >= 5,
              "test setup: the synthetic cases must include both answers for both lights (point %d true, %d false; "
              "directional %d true, %d false)",
              must[0][1], must[0][0], must[1][1], must[1][0]);
}
