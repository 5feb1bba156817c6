/* Lab 02 — graded render tests with the student's recommended settings,
 * against the ray-cast ground truth: no acne on lit surfaces, no light
 * leaking at the casters' contacts; and a check of the error view itself. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <criterion/criterion.h>

#include "judge.h"
#include "oracle.h"
#include "shadelab/rt.h"
#include "world.h"

#define W        480
#define H        270
#define BAND     2
#define MAX_ACNE 0.005 /* of lit, light-facing pixels */
#define MAX_LEAK 0.005 /* of shadowed pixels in a caster's contact region */
#define CONTACT  0.3f  /* world units around a resting caster's footprint */

typedef struct truth_t {
    img_t mask, depth, truth, facing, band;
} truth_t;

static void render_truth(app_t *app, truth_t *t) {
    judge_render(app, "shadow_mask", &t->mask, NULL, NULL);
    judge_depth(app, &t->depth);
    light_t light;
    lab02_light(app_params(app), &light);
    oracle_light_t ol = {.directional = true};
    glm_vec3_copy(light.direction, ol.dir_or_pos);
    cr_assert(oracle_shadow_mask(app, &t->depth, ol, &t->truth));
    cr_assert(oracle_facing_mask(app, &t->depth, ol, &t->facing));
    oracle_edge_band(&t->truth, BAND, &t->band);
}

static void free_truth(truth_t *t) {
    img_free(&t->mask);
    img_free(&t->depth);
    img_free(&t->truth);
    img_free(&t->facing);
    img_free(&t->band);
}

static app_t *open_at(const char *preset, float elevation, int size_item) {
    char el[64], size[64];
    snprintf(el, sizeof el, "light_elevation=%g", elevation);
    snprintf(size, sizeof size, "shadow_map_size=%s", size_item == 1 ? "1024" : "2048");
    const char *sets[] = {"method=recommended", el, size, NULL};
    return judge_open(W, H, preset, sets);
}

/* Wrongly shadowed among the lit pixels that face the light. */
static void check_acne(float elevation, int size_item, const char *name) {
    app_t *app = open_at("overview", elevation, size_item);
    truth_t t = {0};
    render_truth(app, &t);
    long lit = 0, acne = 0;
    for (int i = 0; i < W * H; i++) {
        if (t.truth.data[i] < 0.5f || t.facing.data[i] < 0.5f || t.band.data[i] > 0.0f) continue;
        lit++;
        acne += t.mask.data[4 * i] < 0.5f;
    }
    double fraction = lit ? (double)acne / (double)lit : 1.0;
    if (fraction > MAX_ACNE) oracle_compare_mask(&t.truth, &t.band, &t.mask, 2.0, name);
    cr_expect(lit > W * H / 8, "too few lit pixels to judge (%ld)", lit);
    cr_expect(fraction <= MAX_ACNE,
              "light at %g°, %s map: %.2f%% of the lit surfaces facing the light are shadowed (acne; at most %.1f%% "
              "allowed). See %s (red). More slope-scaled bias or normal offset in recommended_bias — "
              "and check shadow_bias() in shaders/bias.glsl",
              elevation, size_item == 1 ? "1024" : "2048", 100.0 * fraction, 100.0 * MAX_ACNE,
              report_path(name, "difference"));
    free_truth(&t);
    app_close(app);
}

/* Light leaking in at the contacts: shadowed ground pixels near each
 * caster that rests on the ground, seen by the 'contact' camera. */
static void check_leaks(float elevation, int size_item, const char *name) {
    app_t *app = open_at("contact", elevation, size_item);
    truth_t t = {0};
    render_truth(app, &t);
    const scene_t *scene = app_scene(app);
    const app_camera_t *cam = app_camera(app);
    char worst[256] = "";
    double worst_fraction = 0.0;
    for (int o = 0; o < scene->count; o++) {
        const scene_object_t *obj = &scene->objects[o];
        /* World bounds of the object. */
        vec3 wmin = {INFINITY, INFINITY, INFINITY}, wmax = {-INFINITY, -INFINITY, -INFINITY};
        for (int v = 0; v < obj->mesh.vertex_count; v++) {
            vec3 p;
            glm_mat4_mulv3((vec4 *)obj->model, obj->mesh.positions[v], 1.0f, p);
            glm_vec3_minv(wmin, p, wmin);
            glm_vec3_maxv(wmax, p, wmax);
        }
        if (wmin[1] > 0.1f || wmax[1] < 0.001f) continue; /* not resting on the ground, or the ground */
        long region = 0, leaks = 0;
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                int i = y * W + x;
                if (t.truth.data[i] != 0.0f || t.facing.data[i] < 0.5f || t.band.data[i] > 0.0f) continue;
                vec3 p;
                rt_unproject(cam->inv_view_proj, x, y, t.depth.data[i], W, H, p);
                if (p[1] > 0.01f) continue; /* on the ground only */
                if (p[0] < wmin[0] - CONTACT || p[0] > wmax[0] + CONTACT || p[2] < wmin[2] - CONTACT ||
                    p[2] > wmax[2] + CONTACT)
                    continue;
                region++;
                leaks += t.mask.data[4 * i] > 0.5f;
            }
        if (!strcmp(obj->name, "tile") || !strcmp(obj->name, "fence"))
            cr_assert(region >= 50,
                      "test setup: the contact camera sees only %ld shadowed pixels near the %s at %g° — the leak "
                      "check would be blind there",
                      region, obj->name, elevation);
        double fraction = region ? (double)leaks / (double)region : 0.0;
        if (region >= 50 && fraction > worst_fraction) {
            worst_fraction = fraction;
            snprintf(worst, sizeof worst, "%s (%ld of %ld shadowed pixels near its contact are lit)", obj->name, leaks,
                     region);
        }
    }
    if (worst_fraction > MAX_LEAK) oracle_compare_mask(&t.truth, &t.band, &t.mask, 2.0, name);
    cr_expect(worst_fraction <= MAX_LEAK,
              "light at %g°, %s map: light leaks in under %s: %.2f%% (at most %.1f%% allowed). See "
              "%s (green). Too much bias or normal offset in recommended_bias lifts shadows off "
              "their casters (peter-panning); so do polygon offset and front-face culling on thin objects",
              elevation, size_item == 1 ? "1024" : "2048", worst, 100.0 * worst_fraction, 100.0 * MAX_LEAK,
              report_path(name, "difference"));
    free_truth(&t);
    app_close(app);
}

#define RENDER_TEST(elev, size_item, size_name)                                                                        \
    Test(render, recommended_##elev##deg_##size_name, .timeout = 90) {                                                 \
        check_acne(elev, size_item, "render__recommended_" #elev "deg_" #size_name "_acne");                           \
        check_leaks(elev, size_item, "render__recommended_" #elev "deg_" #size_name "_leaks");                         \
    }

RENDER_TEST(8, 1, 1024)
RENDER_TEST(8, 2, 2048)
RENDER_TEST(25, 1, 1024)
RENDER_TEST(25, 2, 2048)
RENDER_TEST(60, 1, 1024)
RENDER_TEST(60, 2, 2048)

/* Pixels the error view paints red (acne) and the scene's pixels (not sky). */
static void error_view(const char *method, long *red, long *scene, img_t *img) {
    char m[64];
    snprintf(m, sizeof m, "method=%s", method);
    const char *sets[] = {m, "light_elevation=10", NULL};
    app_t *app = judge_open(W, H, "overview", sets);
    judge_render(app, "error", img, NULL, NULL);
    *red = *scene = 0;
    for (int i = 0; i < W * H; i++) {
        const float *c = img->data + 4 * i;
        *red += c[0] > 0.9f && c[1] < 0.3f && c[2] < 0.3f;
        *scene += !(c[2] > c[0] + 0.1f); /* not sky-blue */
    }
    app_close(app);
}

/* The error view tells the two apart: with no bias at a low light it shows
 * acne — so no bias is applied when the uniforms are 0 — and with the
 * recommended settings nearly none. */
Test(render, error_view_shows_acne, .timeout = 60) {
    long red, scene, red_rec, scene_rec;
    img_t none = {0}, rec = {0};
    error_view("none", &red, &scene, &none);
    error_view("recommended", &red_rec, &scene_rec, &rec);
    if (red <= scene / 20) report_image("render__error_view_shows_acne", "none", &none);
    if (red_rec * 100 > scene_rec) report_image("render__error_view_shows_acne", "recommended", &rec);
    cr_expect(red > scene / 20,
              "with no bias at 10° the error view shows only %ld acne pixels of %ld: with all the bias uniforms 0, "
              "shadow_bias() must add nothing and the lookup point must be p",
              red, scene);
    cr_expect(red_rec * 100 <= scene_rec,
              "with the recommended settings at 10° the error view still shows %ld acne pixels of %ld (at most 1%%): "
              "recommended_bias and shadow_bias() must remove the acne that no bias shows",
              red_rec, scene_rec);
    img_free(&none), img_free(&rec);
}

Test(render, final_matches_reference, .timeout = 60) {
    /* Slope-scaled bias alone (no constant): the image depends on shadow_bias(). */
    const char *sets[] = {"method=slope_scaled", "bias_constant=0", NULL};
    app_t *app = judge_open(W, H, "overview", sets);
    img_t img = {0};
    judge_render(app, "final", &img, NULL, NULL);
    char golden[512], msg[1024];
    app_reference_name(app, app_find_view(app, "final"), golden, sizeof golden);
    double fraction =
        oracle_golden(SHADELAB_GOLDEN_DIR, golden, "render__final_matches_reference", &img, 0.1, msg, sizeof msg);
    cr_expect(fraction <= 0.01,
              "method slope_scaled, camera 'overview': the final image does not match the reference: %s. See %s; "
              "compare the triptych and error views with the README",
              msg, report_path("render__final_matches_reference", "difference"));
    img_free(&img);
    app_close(app);
}
