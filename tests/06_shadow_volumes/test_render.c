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
#include "stencil_sim.h"
#include "world.h"

/* ---- pass state ---------------------------------------------------------------- */

/* Each pass function ran once from each start state of glstate.h; the
 * state is judged by what GL would do with it (stencil_sim.h), so any
 * encoding of the same effect passes. */

/* Whether all of red, green and blue are written. */
static bool writes_colour(const pass_record_t *r) { return (r->colour_mask & 7) == 7; }

/* The first pixel case (at most 3 faces of each side in front of the
 * surface, at least as many front faces as back ones as seen from an eye
 * outside every volume, and up to one of each behind it) whose final
 * stencil is not the number of volumes around the point; false if none. */
static bool wrong_pixel(const pass_record_t *calls, int count, stencil_pixel_t *bad, int *got) {
    for (int f = 0; f <= 3; f++)
        for (int b = 0; b <= f; b++)
            for (int hidden = 0; hidden < 4; hidden++)
                for (int order = 0; order < 3; order++) {
                    stencil_pixel_t c = {
                        .front = f, .back = b, .hidden_front = hidden & 1, .hidden_back = hidden >> 1, .order = order};
                    int s = stencil_simulate(calls, count, &c);
                    if (s != f - b) {
                        *bad = c, *got = s;
                        return true;
                    }
                }
    return false;
}

/* The checks every draw of the stencil pass shares. */
static void check_counting_draw(const char *who, const pass_record_t *r, int i) {
    const draw_state_t *s = &r->gl;
    stencil_check_counting_draw(who, r, i);
    cr_expect(s->depth_test && (s->depth_func == GL_LESS || s->depth_func == GL_LEQUAL),
              "%s, draw %d: z-pass counts only the faces in front of the visible surface, so the depth test must "
              "be on and pass for those alone (depth test %s, function 0x%x)",
              who, i, stencil_onoff(s->depth_test), s->depth_func);
}

/* Whether the count that the draws leave is right at every pixel case. */
static void check_counts_simulated(const char *who, const pass_record_t *calls, int n) {
    stencil_pixel_t c;
    int got;
    if (!wrong_pixel(calls, n, &c, &got)) return;
    char draws[1024];
    stencil_describe_draws(calls, n, draws, sizeof draws);
    cr_expect(false,
              "%s: at a pixel where the eye ray enters %d volume%s and leaves %d in front of the surface (%d front "
              "and %d back faces behind it; %s), the stencil ends at %d, not %d (8 bits: a count that saturates "
              "stops at 0 or 255; which operations undo each other in any order?)%s",
              who, c.front, c.front == 1 ? "" : "s", c.back, c.hidden_front, c.hidden_back,
              stencil_order_names[c.order], got, c.front - c.back, draws);
}

static const stencil_pass_check_t pass_check = {"stencil_pass", "stencil_pass", check_counting_draw,
                                                check_counts_simulated};

Test(passes, stencil_two_pass) { stencil_check_pass(&pass_check, false); }
Test(passes, stencil_single_pass) { stencil_check_pass(&pass_check, true); }

Test(passes, ambient_state) {
    wire_t out;
    judge_produce("ambient_state", NULL, &out);
    for (int start = 0; start < START_COUNT; start++) {
        pass_record_t r = stencil_state_of(&out, start);
        const draw_state_t *s = &r.gl;
        const char *from = start_names[start];
        cr_expect(writes_colour(&r), "ambient_pass_state() %s: the ambient pass writes colour (glColorMask)", from);
        cr_expect(s->depth_write,
                  "ambient_pass_state() %s: the ambient pass writes depth (glDepthMask): the later passes test "
                  "against it",
                  from);
        cr_expect(s->depth_test && (s->depth_func == GL_LESS || s->depth_func == GL_LEQUAL),
                  "ambient_pass_state() %s: the ambient pass keeps the nearest surface: which depth test does that? "
                  "(depth test %s, function 0x%x)",
                  from, stencil_onoff(s->depth_test), s->depth_func);
        cr_expect(stencil_inert(&r),
                  "ambient_pass_state() %s: the ambient pass does not use the stencil (the test is on and rejects or "
                  "changes values)",
                  from);
        bool replaces =
            !s->blend || (r.blend_equation == GL_FUNC_ADD && s->blend_src == GL_ONE && s->blend_dst == GL_ZERO);
        cr_expect(replaces, "ambient_pass_state() %s: the ambient pass replaces the background: no blending", from);
    }
    wire_free(&out);
}

Test(passes, lit_state) {
    wire_t out;
    judge_produce("lit_state", NULL, &out);
    for (int start = 0; start < START_COUNT; start++) {
        pass_record_t r = stencil_state_of(&out, start);
        const draw_state_t *s = &r.gl;
        const char *from = start_names[start];
        cr_expect(writes_colour(&r), "lit_pass_state() %s: the lit pass writes colour", from);
        cr_expect(s->stencil_test, "lit_pass_state() %s: the lit pass is limited by the stencil test", from);
        /* Whatever the function, it must pass exactly where the count is 0,
         * for the scene's surfaces (counter-clockwise on screen). */
        stencil_face_t f = stencil_face(&r, true);
        int wrong = -1;
        for (int v = 0; v < 256 && wrong < 0; v++)
            if (stencil_passes(f.func, f.ref, f.mask, v) != (v == 0)) wrong = v;
        if (s->stencil_test)
            cr_expect(wrong < 0,
                      "lit_pass_state() %s: the lit pass must draw only where the count is 0; with this stencil "
                      "function a count of %d %s",
                      from, wrong, wrong ? "is lit too" : "is not lit");
        cr_expect(s->depth_test && (s->depth_func == GL_EQUAL || s->depth_func == GL_LEQUAL),
                  "lit_pass_state() %s: the lit pass shades exactly the surfaces the ambient pass left: the depth "
                  "test must pass for the depth already there and nothing else (depth test %s, function 0x%x)",
                  from, stencil_onoff(s->depth_test), s->depth_func);
        /* The scene shader writes alpha 1, so GL_SRC_ALPHA is GL_ONE here. */
        cr_expect(s->blend && r.blend_equation == GL_FUNC_ADD &&
                      (s->blend_src == GL_ONE || s->blend_src == GL_SRC_ALPHA) && s->blend_dst == GL_ONE,
                  "lit_pass_state() %s: the light is added to the ambient image: blending on, one times the source "
                  "plus one times the destination (blending %s)",
                  from, stencil_onoff(s->blend));
        /* The counts must come through the lit pass as the stencil pass
         * left them (the counts view, and every further light, read them). */
        bool keeps = (f.write_mask & 0xff) == 0 || (f.sfail == GL_KEEP && f.zfail == GL_KEEP && f.zpass == GL_KEEP);
        cr_expect(keeps,
                  "lit_pass_state() %s: the lit pass changes the stencil (operations 0x%x, 0x%x, 0x%x where the "
                  "stencil test fails, the depth test fails and both pass; write mask 0x%x): it must leave the "
                  "counts as the stencil pass made them",
                  from, f.sfail, f.zfail, f.zpass, f.write_mask);
    }
    wire_free(&out);
}

/* ---- counts and masks -------------------------------------------------------------- */

#define W 400
#define H 225

static oracle_light_t light_of(app_t *app) {
    vol_light_t l;
    lab06_light(app, &l);
    return oracle_light(l.directional, l.vector);
}

/* Counts of 0, 1, 2, 3+ and wrapped, as the report images show them;
 * where the truth has no surface (the sky) both pictures show the
 * background alike. */
static void count_image(const img_t *counts, const img_t *truth, img_t *out) {
    static const float colors[5][3] = {{0.25f, 0.45f, 0.85f},
                                       {0.98f, 0.80f, 0.20f},
                                       {0.96f, 0.45f, 0.12f},
                                       {0.82f, 0.08f, 0.32f},
                                       {0.7f, 0.25f, 0.95f}};
    img_alloc(out, counts->width, counts->height, 3);
    for (int i = 0; i < counts->width * counts->height; i++) {
        float v = counts->data[i];
        float *o = out->data + 3 * i;
        if (v < 0 || truth->data[i] < 0) {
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
        count_image(&truth, &truth, &e);
        count_image(&stencil, &truth, &a);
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
    cr_expect(s.agreement >= 0.995,
              "%s: the shadow mask agrees with ray casting on %.2f%% of %d pixels (needs 99.5%%): %d wrongly in "
              "shadow, %d wrongly lit (images: %s, _actual.png, _difference.png)",
              name, 100 * s.agreement, s.compared, s.wrongly_shadowed, s.wrongly_lit, report_path(name, "expected"));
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
              "ambient image instead of adding to it: which blending adds the two?",
              name, replaced, lit);
    img_free(&mask);
    app_close(app);
}

Test(mask, matches_ray_casting) {
    check_mask("mask__overview_point", "overview", NULL);
    check_mask("mask__low_directional", "low", (const char *const[]){"light_type=directional", NULL});
    check_mask("mask__top_point_two_pass", "top", (const char *const[]){"light_position=1.5,3.0,-0.5", NULL});
}

/* ---- extrusion on the GPU (going further) ------------------------------------------ */

/* The lab with extrusion=gpu: the volumes that shaders/extrude.geom emits
 * while the stencil pass draws must count exactly what the CPU's do —
 * the ray-cast number of volumes — and shadow the same pixels. */
Test(gpu_extrusion, counts_and_mask) {
    int deep = check_counts("gpu_extrusion__overview_point", "overview", (const char *const[]){"extrusion=gpu", NULL});
    cr_expect(deep > 200, "the overview must show overlapping volumes (counts of 2 or more): %d pixels", deep);
    check_counts("gpu_extrusion__low_directional_single_pass", "low",
                 (const char *const[]){"extrusion=gpu", "light_type=directional", "stencil=single_pass", NULL});
    check_mask("gpu_extrusion__mask_top", "top",
               (const char *const[]){"extrusion=gpu", "light_position=1.5,3.0,-0.5", NULL});
}
