/* Lab 07 — the producer of the graded tests (see tests/common/producer.h):
 * what the student's code computes, handed to the judges as data. Renders
 * are the common case; this lab adds whole volumes built with the student's
 * functions on the kit's silhouettes, single points at infinity, the
 * infinite projection at several (fovy, aspect, near), the z-fail pass
 * state from two opposite start states, the mixed-mode choice, and the
 * light's scissor rectangle. */
#include <stdio.h>
#include <stdlib.h>

#include "cases.h"
#include "lab.h"
#include "producer.h"
#include "shadelab/log.h"

/* The volume of test mesh "mesh" for light "light": the sides from
 * extrude_to_infinity() on the kit's silhouette, then near_cap() and
 * far_cap(): "sides", "near", "far" (vertex counts), "vertices" (vec4). */
static void volume_case(prod_t *p) {
    int which = prod_in_int(p, "mesh");
    vol_light_t l;
    PROD_IN(p, "light", l);
    mesh_cpu_t m;
    if (which < 0 || which >= MESHES || !make_mesh(which, lab_def.world->root_dir, &m))
        prod_fail(p, "test mesh %d could not be made: %s", which, log_last_error());
    vol_adjacency_t adj;
    char why[256];
    if (!vol_adjacency_alloc(&adj, &m) || !vol_build_adjacency(&m, &adj, why, (int)sizeof why))
        prod_fail(p, "the kit's adjacency: %s", why);
    vol_segment_t *sil = malloc(sizeof *sil * (size_t)adj.edge_count);
    int ns = vol_find_silhouette(&m, &adj, &l, sil), tris = m.index_count / 3;
    int room = VOL_VERTICES_PER_EDGE * ns + 6 * tris;
    vec4 *v = calloc((size_t)room, sizeof(vec4));
    if (!sil || !v) prod_fail(p, "no memory");
    int sides =
        vol_checked_count(extrude_to_infinity(&m, sil, ns, &l, v), VOL_VERTICES_PER_EDGE * ns, "extrude_to_infinity()");
    int near = vol_checked_count(near_cap(&m, &l, v + sides), 3 * tris, "near_cap()");
    int far = vol_checked_count(far_cap(&m, &l, v + sides + near), 3 * tris, "far_cap()");
    PROD_OUT(p, "sides", sides);
    PROD_OUT(p, "near", near);
    PROD_OUT(p, "far", far);
    prod_out(p, "vertices", v, sizeof(vec4) * (size_t)(sides + near + far));
}

/* point_at_infinity() of "point" for each of "lights": "points" (vec4). */
static void infinity_case(prod_t *p) {
    vec3 v;
    PROD_IN(p, "point", v);
    int n;
    const vol_light_t *ls = prod_in_array(p, "lights", sizeof(vol_light_t), &n);
    vec4 out[16];
    if (n > 16) prod_fail(p, "at most 16 lights");
    for (int i = 0; i < n; i++) point_at_infinity(v, &ls[i], out[i]);
    prod_out(p, "points", out, sizeof(vec4) * (size_t)n);
}

/* infinite_perspective() for each of "cases" (fovy, aspect, near): "proj" (mat4 each). */
static void projection_case(prod_t *p) {
    int n;
    const float(*in)[3] = prod_in_array(p, "cases", sizeof(float[3]), &n);
    mat4 out[16];
    if (n > 16) prod_fail(p, "at most 16 projections");
    for (int i = 0; i < n; i++) infinite_perspective(in[i][0], in[i][1], in[i][2], out[i]);
    prod_out(p, "proj", out, sizeof(mat4) * (size_t)n);
}

/* ---- the z-fail pass's GL state ------------------------------------------------- */

/* zfail_stencil("single") from each start of glstate.h, the stencil at
 * STENCIL_BEFORE: "calls<s>" and "draws<s>". */
static void zfail_pass_case(prod_t *p) { prod_send_pass_draws(p, zfail_stencil, STENCIL_BEFORE); }

/* needs_zfail() for each of "cases": the same back with their answers. */
static void needs_zfail_case(prod_t *p) {
    int n;
    const zfail_case_t *in = prod_in_array(p, "cases", sizeof(zfail_case_t), &n);
    static zfail_case_t out[NEEDS_ZFAIL_MAX_CASES];
    if (n > NEEDS_ZFAIL_MAX_CASES) prod_fail(p, "at most %d cases", NEEDS_ZFAIL_MAX_CASES);
    for (int i = 0; i < n; i++) {
        out[i] = in[i];
        out[i].answer = needs_zfail(&out[i].bounds, &out[i].light, out[i].eye, (const vec3 *)out[i].near);
    }
    prod_out(p, "cases", out, sizeof(zfail_case_t) * (size_t)n);
}

/* light_scissor() for each of "cases": the same back with their answers. */
static void scissor_case(prod_t *p) {
    int n;
    const scissor_case_t *in = prod_in_array(p, "cases", sizeof(scissor_case_t), &n);
    static scissor_case_t out[SCISSOR_MAX_CASES];
    if (n > SCISSOR_MAX_CASES) prod_fail(p, "at most %d cases", SCISSOR_MAX_CASES);
    for (int i = 0; i < n; i++) {
        out[i] = in[i];
        for (int k = 0; k < 4; k++) out[i].rect[k] = RECT_UNSET;
        out[i].answer = light_scissor(out[i].light, out[i].radius, out[i].view, out[i].proj, out[i].znear, out[i].width,
                                      out[i].height, out[i].rect);
    }
    prod_out(p, "cases", out, sizeof(scissor_case_t) * (size_t)n);
}

PRODUCER_CASES({"volume", volume_case}, {"infinity", infinity_case}, {"projection", projection_case},
               {"zfail_pass", zfail_pass_case}, {"needs_zfail", needs_zfail_case}, {"scissor", scissor_case});
