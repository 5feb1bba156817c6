/* Lab 07 — graded tests: closed capped volumes, homogeneous extrusion, the
 * infinite projection, the z-fail pass state, z-fail against ray casting
 * where z-pass fails (eye in a volume, near plane cutting one), a far
 * receiver, and the mixed-mode choice against ray-cast answers. */
#include <math.h>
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

Test(projection, infinite_far_plane) {
    mat4 p, ref;
    float fovy = glm_rad(55.0f), aspect = 16.0f / 9.0f, n = 0.1f;
    wire_t in = {0}, out;
    wire_add(&in, "fovy", WIRE_BYTES, &fovy, sizeof fovy);
    wire_add(&in, "aspect", WIRE_BYTES, &aspect, sizeof aspect);
    wire_add(&in, "near", WIRE_BYTES, &n, sizeof n);
    judge_produce("projection", &in, &out);
    JUDGE_GET(&out, "proj", p);
    wire_free(&in), wire_free(&out);
    glm_perspective(fovy, aspect, n, 1e9f, ref);
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++)
            cr_expect(fabsf(p[c][r] - ref[c][r]) < 1e-4f * (1.0f + fabsf(ref[c][r])),
                      "element [column %d][row %d] is %g; the limit of the perspective matrix as far -> infinity has "
                      "%g (REFERENCE: third row (0, 0, -1, -2n), fourth (0, 0, -1, 0))",
                      c, r, p[c][r], ref[c][r]);
    /* The near plane maps to depth -1, points at infinity to +1 (never beyond). */
    vec4 near = {0.0f, 0.0f, -n, 1.0f}, inf = {0.3f, -0.2f, -1.0f, 0.0f}, cn, ci;
    glm_mat4_mulv(p, near, cn);
    glm_mat4_mulv(p, inf, ci);
    cr_expect(fabsf(cn[2] / cn[3] + 1.0f) < 1e-4f, "a point on the near plane must map to ndc z = -1, got %g",
              cn[2] / cn[3]);
    cr_expect(ci[3] > 0.0f && fabsf(ci[2] / ci[3] - 1.0f) < 1e-5f,
              "a point at infinity in front of the eye must map to ndc z = 1 (on the far plane, not beyond), got %g",
              ci[3] != 0 ? ci[2] / ci[3] : INFINITY);
}

/* ---- pass state ------------------------------------------------------------------------ */

static void check_zfail_draw(const draw_state_t *s, int i) {
    cr_expect(!s->colour && !s->depth_write, "draw %d: colour and depth writes off while counting", i);
    cr_expect(s->depth_test && (s->depth_func == GL_LESS || s->depth_func == GL_LEQUAL),
              "draw %d: depth test on (GL_LESS): z-fail counts where it fails, behind the surface", i);
    cr_expect(s->stencil_test && s->stencil_func == GL_ALWAYS && s->stencil_back_func == GL_ALWAYS,
              "draw %d: the stencil test on, GL_ALWAYS", i);
    cr_expect(s->front_pass == GL_KEEP && s->back_pass == GL_KEEP,
              "draw %d: z-fail changes nothing where the depth test passes (GL_KEEP as the third operation)", i);
}

Test(passes, zfail_two_pass) {
    gl_recorder_t r;
    judge_record_pass("zfail_pass", false, &r);
    cr_assert(r.count == 2, "two-pass: draw the volumes twice (got %d)", r.count);
    int back = 0, front = 0;
    for (int i = 0; i < r.count; i++) {
        const draw_state_t *s = &r.calls[i];
        check_zfail_draw(s, i);
        cr_expect(s->cull, "two-pass: each draw culls one side");
        if (s->cull_mode == GL_FRONT) {
            back++;
            cr_expect(s->back_zfail == GL_INCR || s->back_zfail == GL_INCR_WRAP,
                      "draw %d: back faces behind the surface add 1 (depth-fail GL_INCR)", i);
            if (i == 1)
                cr_expect(s->back_zfail == GL_INCR_WRAP, "back faces second with a saturating op: do them first");
        } else {
            front++;
            cr_expect(s->front_zfail == GL_DECR || s->front_zfail == GL_DECR_WRAP,
                      "draw %d: front faces behind the surface subtract 1 (depth-fail GL_DECR)", i);
            if (i == 0)
                cr_expect(
                    s->front_zfail == GL_DECR_WRAP,
                    "front faces first with saturating GL_DECR: the count would stop at 0; draw back faces first");
        }
    }
    cr_expect(back == 1 && front == 1, "one draw of back faces and one of front faces");
}

Test(passes, zfail_single_pass) {
    gl_recorder_t r;
    judge_record_pass("zfail_pass", true, &r);
    cr_assert(r.count == 1, "single pass: one draw (got %d)", r.count);
    check_zfail_draw(&r.calls[0], 0);
    cr_expect(!r.calls[0].cull, "single pass: no culling");
    cr_expect(r.calls[0].back_zfail == GL_INCR_WRAP && r.calls[0].front_zfail == GL_DECR_WRAP,
              "single pass: glStencilOpSeparate(GL_BACK, GL_KEEP, GL_INCR_WRAP, GL_KEEP) and GL_DECR_WRAP for front");
}

/* ---- rendering ------------------------------------------------------------------------- */

static oracle_light_t light_of(app_t *app) {
    vol_light_t l;
    lab07_light(app, &l);
    return oracle_light(l.directional, l.vector);
}

static double mask_agreement(const char *preset, const char *method, const char *name, double required) {
    const char *sets[] = {method, NULL};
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

static void zfail_beats_zpass(const char *preset, bool eye_inside) {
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
    double zfail = mask_agreement(preset, "method=zfail", name, 0.995);
    cr_expect(zfail >= 0.995, "%s, z-fail: the shadow mask agrees with ray casting on %.2f%% of pixels (needs 99.5%%)",
              preset, 100 * zfail);
    snprintf(name, sizeof name, "render__%s_zpass", preset);
    double zpass = mask_agreement(preset, "method=zpass", name, 0.0);
    cr_expect(zpass < 0.97, "%s: z-pass should be visibly wrong here (it agrees on %.2f%%): the test's premise", preset,
              100 * zpass);
}

Test(render, zfail_with_the_eye_in_shadow) { zfail_beats_zpass("eye_in_shadow", true); }
Test(render, zfail_with_the_near_plane_in_a_volume) { zfail_beats_zpass("near_plane", false); }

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
              "the far wall's shadows agree with ray casting on %d of %d pixels: volumes must reach infinity (w = 0) "
              "and the projection's far plane be at infinity",
              far_agree, far_total);
    img_free(&mask), img_free(&points), img_free(&truth);
    app_close(app);
}

Test(render, mixed_mode_matches_ray_casting) {
    double a = mask_agreement("eye_in_shadow", "method=mixed", "render__eye_in_shadow_mixed", 0.995);
    cr_expect(a >= 0.995, "mixed mode, eye in shadow: %.2f%% agree (needs 99.5%%)", 100 * a);
    a = mask_agreement("overview", "method=mixed", "render__overview_mixed", 0.995);
    cr_expect(a >= 0.995, "mixed mode, overview: %.2f%% agree (needs 99.5%%)", 100 * a);
}

/* ---- mixed mode --------------------------------------------------------------------------- */

/* For each preset and caster: where near-plane points lie in that caster's
 * volume, z-pass is wrong and needs_zfail must say true; a caster whose box,
 * grown by half a unit, is still clear of the region between the near plane
 * and the light must get false (z-pass is safe and cheaper). */
Test(mixed, picks_the_method_per_caster) {
    static const char *presets_checked[] = {"overview", "eye_in_shadow", "near_plane", "far_receiver"};
    /* Every preset's cases in one request: the student's answers come back
     * with them. */
    zfail_case_t cases[4 * VOL_CASTERS];
    int inside[4 * VOL_CASTERS];
    float dist[4 * VOL_CASTERS];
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
    wire_t in = {0}, out;
    wire_add(&in, "cases", WIRE_BYTES, cases, sizeof cases);
    judge_produce("needs_zfail", &in, &out);
    judge_get(&out, "cases", cases, sizeof cases);
    int needed = 0, spared = 0;
    for (int pi = 0; pi < 4; pi++)
        for (int c = 0; c < VOL_CASTERS; c++) {
            int i = pi * VOL_CASTERS + c;
            bool answer = cases[i].answer != 0;
            /* Where near-plane points lie in the caster's volume, z-pass is wrong there. */
            if (inside[i] > 0) {
                needed++;
                cr_expect(answer,
                          "preset %s: the near plane lies in the %s's volume (%d of 81 points), so z-pass is "
                          "wrong there: needs_zfail must be true",
                          presets_checked[pi], vol_caster_names[c], inside[i]);
            }
            /* Clearly clear: far from the near plane's region. */
            if (inside[i] == 0 && dist[i] > 6.0f && presets_checked[pi][0] == 'o') {
                spared++;
                cr_expect(!answer,
                          "preset %s: the %s is far from the near plane and its volume misses it: z-pass is "
                          "safe, needs_zfail should be false",
                          presets_checked[pi], vol_caster_names[c]);
            }
        }
    cr_assert(needed > 0 && spared > 0, "the presets must include both answers (%d needing z-fail, %d not)", needed,
              spared);
    wire_free(&in), wire_free(&out);
}
