/* Lab 06 — graded tests of the GL half: the state of the three z-pass
 * passes (queried from GL while the lab's callback draws), and the rendered
 * result — the stencil count at every pixel against the number of volumes
 * around the visible point (ray-cast, tests/common/oracle.c), and the shadow
 * mask against the ray-cast ground truth. */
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
#include "world.h"

/* ---- pass state ---------------------------------------------------------------- */

Test(passes, ambient_state) {
    draw_state_t s;
    judge_pass_state("ambient_state", &s);
    cr_expect(s.colour, "the ambient pass writes colour (glColorMask)");
    cr_expect(s.depth_write, "the ambient pass writes depth (glDepthMask): the later passes test against it");
    cr_expect(s.depth_test, "the ambient pass needs the depth test");
    cr_expect(s.depth_func == GL_LESS || s.depth_func == GL_LEQUAL,
              "the ambient pass keeps the nearest surface (GL_LESS)");
    cr_expect(!s.stencil_test, "the ambient pass does not use the stencil");
    cr_expect(!s.blend, "the ambient pass replaces the background: no blending");
}

/* The checks every stencil-pass draw shares. */
static void check_counting_draw(const draw_state_t *s, int i) {
    cr_expect(!s->colour, "draw %d: colour writes must be off while counting", i);
    cr_expect(!s->depth_write, "draw %d: depth writes must be off (the volumes would hide each other)", i);
    cr_expect(s->depth_test, "draw %d: the depth test must be on: z-pass counts faces in front of the surface", i);
    cr_expect(s->depth_func == GL_LESS || s->depth_func == GL_LEQUAL,
              "draw %d: depth function GL_LESS: a face counts where it is in front of the surface", i);
    cr_expect(s->stencil_test, "draw %d: the stencil test must be enabled, or the stencil is not written", i);
    cr_expect(s->stencil_func == GL_ALWAYS && s->stencil_back_func == GL_ALWAYS,
              "draw %d: every fragment counts: glStencilFunc(GL_ALWAYS, ...)", i);
    cr_expect(s->write_mask == 0xff && s->back_write_mask == 0xff, "draw %d: glStencilMask(0xff)", i);
    cr_expect(s->front_zfail == GL_KEEP && s->back_zfail == GL_KEEP,
              "draw %d: z-pass changes nothing where the depth test fails (GL_KEEP), got %s / %s", i,
              gl_op_name(s->front_zfail), gl_op_name(s->back_zfail));
}

/* Which faces a draw rasterises. */
static bool draws_front(const draw_state_t *s) { return !s->cull || s->cull_mode == GL_BACK; }
static bool draws_back(const draw_state_t *s) { return !s->cull || s->cull_mode == GL_FRONT; }

Test(passes, stencil_two_pass) {
    gl_recorder_t r;
    judge_record_pass("stencil_pass", false, &r);
    cr_assert(r.count >= 1, "stencil_pass(false, ...) never called draw_volumes");
    int front = 0, back = 0;
    for (int i = 0; i < r.count; i++) {
        const draw_state_t *s = &r.calls[i];
        check_counting_draw(s, i);
        cr_expect(s->cull, "two-pass: each draw culls one side (glEnable(GL_CULL_FACE))");
        if (draws_front(s)) {
            front++;
            cr_expect(s->front_pass == GL_INCR || s->front_pass == GL_INCR_WRAP,
                      "draw %d draws front faces: they add 1 (GL_INCR), got %s", i, gl_op_name(s->front_pass));
        }
        if (draws_back(s)) {
            back++;
            cr_expect(s->back_pass == GL_DECR || s->back_pass == GL_DECR_WRAP,
                      "draw %d draws back faces: they subtract 1 (GL_DECR), got %s", i, gl_op_name(s->back_pass));
        }
    }
    if (r.count >= 1 && r.calls[0].cull && r.calls[0].cull_mode == GL_FRONT)
        cr_expect(
            r.calls[0].back_pass == GL_DECR_WRAP,
            "two-pass: back faces first with %s: a saturating decrement stops at 0, so a pixel's -1 before its +1 "
            "is lost; draw the front faces first (or wrap)",
            gl_op_name(r.calls[0].back_pass));
    cr_expect(r.count == 2 && front == 1 && back == 1,
              "two-pass: two draws, front faces in one and back faces in the other (got %d draws: %d with front, %d "
              "with back faces)",
              r.count, front, back);
}

Test(passes, stencil_single_pass) {
    gl_recorder_t r;
    judge_record_pass("stencil_pass", true, &r);
    cr_assert(r.count == 1, "stencil_pass(true, ...) should draw the volumes once, not %d times", r.count);
    const draw_state_t *s = &r.calls[0];
    check_counting_draw(s, 0);
    cr_expect(!s->cull, "single pass: both sides in one draw, so no face culling");
    cr_expect(s->front_pass == GL_INCR_WRAP, "single pass: front faces GL_INCR_WRAP (glStencilOpSeparate), got %s",
              gl_op_name(s->front_pass));
    cr_expect(s->back_pass == GL_DECR_WRAP,
              "single pass: back faces GL_DECR_WRAP, got %s — the order of +1 and -1 at a pixel is arbitrary, so "
              "the count may go below 0 on the way: saturating would lose it",
              gl_op_name(s->back_pass));
}

/* GL's stencil test: (ref & mask) FUNC (stencil & mask). */
static bool stencil_passes(GLint func, GLint ref, GLint mask, int stencil) {
    int r = ref & mask, s = stencil & mask;
    switch (func) {
    case GL_NEVER: return false;
    case GL_LESS: return r < s;
    case GL_LEQUAL: return r <= s;
    case GL_GREATER: return r > s;
    case GL_GEQUAL: return r >= s;
    case GL_EQUAL: return r == s;
    case GL_NOTEQUAL: return r != s;
    default: return true; /* GL_ALWAYS */
    }
}

Test(passes, lit_state) {
    draw_state_t s;
    judge_pass_state("lit_state", &s);
    cr_expect(s.colour, "the lit pass writes colour");
    cr_expect(s.stencil_test, "the lit pass is limited by the stencil test");
    /* Whatever the function, it must pass exactly where the count is 0. */
    static const int counts[] = {0, 1, 2, 3, 7, 128, 255};
    for (int i = 0; i < (int)(sizeof counts / sizeof counts[0]); i++)
        cr_expect(stencil_passes(s.stencil_func, s.stencil_ref, s.stencil_value_mask, counts[i]) == (counts[i] == 0),
                  "the lit pass must draw only where the count is 0 (glStencilFunc(GL_EQUAL, 0, 0xff)); with this "
                  "stencil function a count of %d %s",
                  counts[i], counts[i] ? "is lit too" : "is not lit");
    cr_expect(s.depth_test, "the lit pass shades the visible surfaces only: depth test on");
    cr_expect(s.depth_func == GL_EQUAL || s.depth_func == GL_LEQUAL,
              "the surfaces the ambient pass left: GL_EQUAL (or GL_LEQUAL)");
    /* The scene shader writes alpha 1, so GL_SRC_ALPHA is GL_ONE here. */
    cr_expect(s.blend && (s.blend_src == GL_ONE || s.blend_src == GL_SRC_ALPHA) && s.blend_dst == GL_ONE,
              "added to the ambient image: glEnable(GL_BLEND), glBlendFunc(GL_ONE, GL_ONE)");
}

/* ---- counts and masks -------------------------------------------------------------- */

#define W 400
#define H 225

static oracle_light_t light_of(app_t *app) {
    vol_light_t l;
    lab06_light(app, &l);
    return oracle_light(l.directional, l.vector);
}

/* Counts of 0, 1, 2, 3+ and wrapped, as the report images show them. */
static void count_image(const img_t *counts, img_t *out) {
    static const float colors[5][3] = {{0.25f, 0.45f, 0.85f},
                                       {0.98f, 0.80f, 0.20f},
                                       {0.96f, 0.45f, 0.12f},
                                       {0.82f, 0.08f, 0.32f},
                                       {0.7f, 0.25f, 0.95f}};
    img_alloc(out, counts->width, counts->height, 3);
    for (int i = 0; i < counts->width * counts->height; i++) {
        float v = counts->data[i];
        float *o = out->data + 3 * i;
        if (v < 0) {
            o[0] = 0.16f, o[1] = 0.18f, o[2] = 0.26f;
            continue;
        }
        int k = v >= 128 ? 4 : v >= 3 ? 3 : (int)v;
        memcpy(o, colors[k], sizeof colors[k]);
    }
}

/* Renders `preset` with the sets, compares the stencil with the counted
 * volumes outside a 1-pixel band around changes of the count. Returns the
 * number of compared pixels with a count of at least 2. */
static int check_counts(const char *name, const char *preset, const char *const *sets) {
    app_t *app = judge_open(W, H, preset, sets);
    img_t color = {0}, stencil = {0}, truth = {0}, band = {0};
    judge_render(app, "final", &color, NULL, &stencil);
    int eye_count = -1;
    cr_assert(oracle_volume_counts(app, light_of(app), W, H, &truth, &eye_count));
    cr_assert_eq(eye_count, 0, "%s: the eye is inside a volume; z-pass cannot work there (the preset is wrong)", name);
    oracle_edge_band(&truth, 1, &band);
    int compared = 0, agree = 0, deep = 0, worst_x = -1, worst_y = -1;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            float t = *img_px(&truth, x, y);
            if (t < 0 || *img_px(&band, x, y) > 0) continue;
            compared++;
            if (t >= 2) deep++;
            if (*img_px(&stencil, x, y) == t)
                agree++;
            else if (worst_x < 0)
                worst_x = x, worst_y = y;
        }
    double frac = compared ? (double)agree / compared : 0;
    if (frac < 0.995) {
        img_t e = {0}, a = {0};
        count_image(&truth, &e);
        count_image(&stencil, &a);
        report_image(name, "expected", &e);
        report_image(name, "actual", &a);
        img_free(&e);
        img_free(&a);
    }
    cr_expect(frac >= 0.995,
              "%s: the stencil holds the number of volumes around the visible point on %.2f%% of %d pixels (needs "
              "99.5%%); first wrong pixel (%d, %d): stencil %g, volumes %g",
              name, 100 * frac, compared, worst_x, worst_y, worst_x >= 0 ? *img_px(&stencil, worst_x, worst_y) : 0,
              worst_x >= 0 ? *img_px(&truth, worst_x, worst_y) : 0);
    /* The probe view lists the faces the stencil counted: their signs add up
     * to the stencil at the picked pixel. */
    int px, py;
    img_t depth = {0};
    lab06_probe_pixel(app, &px, &py);
    judge_depth(app, &depth);
    float d = *img_px(&depth, px, py);
    if (d < 1.0f && *img_px(&band, px, py) == 0) {
        const app_camera_t *cam = app_camera(app);
        vec3 p;
        rt_unproject(cam->inv_view_proj, px, py, d, W, H, p);
        float distance = glm_vec3_distance(p, (float *)cam->eye);
        wire_t in = {0}, out;
        judge_lab_request(app, &in);
        wire_add(&in, "distance", WIRE_BYTES, &distance, sizeof distance);
        judge_produce("probe_crossings", &in, &out);
        const lab06_crossing_t *hits;
        int n, sum = 0;
        judge_get_array(&out, "crossings", sizeof(lab06_crossing_t), &hits, &n);
        for (int i = 0; i < n; i++) sum += hits[i].sign;
        wire_free(&in), wire_free(&out);
        float s = *img_px(&stencil, px, py);
        cr_expect(sum == (s >= 128 ? s - 256 : s),
                  "%s: the probe's crossings at (%d, %d) add up to %d, the stencil holds %g", name, px, py, sum, s);
    }
    img_free(&depth);
    img_free(&color), img_free(&stencil), img_free(&truth), img_free(&band);
    app_close(app);
    return deep;
}

Test(counts, overview_point_light) {
    int deep = check_counts("counts__overview_point_light", "overview", NULL);
    cr_expect(deep > 200, "the overview must show overlapping volumes (counts of 2 or more): %d pixels", deep);
}

Test(counts, top_single_pass) {
    check_counts("counts__top_single_pass", "top", (const char *const[]){"stencil=single_pass", NULL});
}

Test(counts, low_directional) {
    check_counts("counts__low_directional", "low", (const char *const[]){"light_type=directional", NULL});
}

Test(counts, torus_point_light_twice) {
    int deep = check_counts("counts__torus_point_light_twice", "torus",
                            (const char *const[]){"light_position=-0.6,3.2,-1.5", NULL});
    cr_expect(deep > 100, "the light above the torus shines through it twice: counts of 2 (%d pixels)", deep);
}

static void check_mask(const char *name, const char *preset, const char *const *sets) {
    app_t *app = judge_open(W, H, preset, sets);
    img_t mask = {0};
    judge_render(app, "shadow_mask", &mask, NULL, NULL);
    mask_stats_t s = oracle_check_mask_image(app, &mask, light_of(app), 1, 0.995, name);
    const char *dir = getenv("SHADELAB_REPORT_DIR");
    cr_expect(s.agreement >= 0.995,
              "%s: the shadow mask agrees with ray casting on %.2f%% of %d pixels (needs 99.5%%): %d wrongly in "
              "shadow, %d wrongly lit (images: %s/%s_expected.png, _actual.png, _difference.png)",
              name, 100 * s.agreement, s.compared, s.wrongly_shadowed, s.wrongly_lit,
              dir ? dir : "$SHADELAB_REPORT_DIR", name);
    cr_expect(oracle_found_shadows(&s, 0.005, ORACLE_SHADOWS_FOUND),
              "%s: of the %d pixels in shadow here, your mask has only %.1f%% in shadow (%.0f%% needed)", name,
              s.shadowed, 100.0 * s.shadowed_found, 100.0 * ORACLE_SHADOWS_FOUND);
    /* The mask's ambient pass writes 0.25 and its lit pass 0.75: lit pixels
     * are 1 only if the lit pass adds. */
    int lit = 0, replaced = 0;
    for (int i = 0; i < W * H; i++) {
        float v = mask.data[4 * i];
        if (v > 0.5f) lit++;
        if (v > 0.5f && v < 0.9f) replaced++;
    }
    cr_expect(replaced <= lit / 100,
              "%s: %d of %d lit pixels hold the lit pass's 0.75 instead of 0.25 + 0.75: the lit pass replaces the "
              "ambient image instead of adding to it (glEnable(GL_BLEND), glBlendFunc(GL_ONE, GL_ONE))",
              name, replaced, lit);
    img_free(&mask);
    app_close(app);
}

Test(mask, matches_ray_casting) {
    check_mask("mask__overview_point", "overview", NULL);
    check_mask("mask__low_directional", "low", (const char *const[]){"light_type=directional", NULL});
    check_mask("mask__top_point_two_pass", "top", (const char *const[]){"light_position=1.5,3.0,-0.5", NULL});
}
