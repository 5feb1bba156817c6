/* Lab 01 — graded render tests: the shadow mask against a ray-cast ground
 * truth, and the final image against the reference rendered from the
 * solution; going further, the mask inside a spot's cone with the map fitted
 * to the cone. */
#include <math.h>
#include <stdio.h>

#include <criterion/criterion.h>

#include "judge.h"
#include "oracle.h"
#include "shadelab/rt.h"
#include "world.h"

#define W        480
#define H        270
#define BAND     3    /* pixels ignored on each side of a true shadow edge */
#define REQUIRED 0.99 /* agreement outside the band */

static void check_mask(const char *preset, const char *light_type, const char *name) {
    char type[64];
    snprintf(type, sizeof type, "light_type=%s", light_type);
    const char *sets[] = {type, NULL};
    app_t *app = judge_open(W, H, preset, sets);
    light_t light;
    lab01_light(app_params(app), &light);
    oracle_light_t ol = {.directional = light.type == LIGHT_DIRECTIONAL};
    glm_vec3_copy(ol.directional ? light.direction : light.position, ol.dir_or_pos);
    mask_stats_t s = oracle_check_mask(app, ol, BAND, REQUIRED, name);
    cr_expect(s.compared > W * H / 4, "too few scene pixels to compare (%d): is the scene drawn?", s.compared);
    cr_expect(s.agreement >= REQUIRED,
              "%s light, camera '%s': the shadow mask agrees with the ray-cast truth on %.2f%% of %d pixels "
              "(need %.0f%%): %d pixels are shadowed that the light reaches, %d are lit that are blocked. "
              "See %s (red: wrongly shadowed, green: wrongly lit). Check shadow_coord() and "
              "shadow_lit() in shaders/shadow.glsl, and that light_matrices() covers the scene",
              light_type, preset, 100.0 * s.agreement, s.compared, 100.0 * REQUIRED, s.wrongly_shadowed, s.wrongly_lit,
              report_path(name, "difference"));
    cr_expect(oracle_found_shadows(&s, 0.005, ORACLE_SHADOWS_FOUND),
              "%s light, camera '%s': of the %d pixels in shadow here, your mask has only %.1f%% in shadow (%.0f%% "
              "needed). See %s (green: wrongly lit)",
              light_type, preset, s.shadowed, 100.0 * s.shadowed_found, 100.0 * ORACLE_SHADOWS_FOUND,
              report_path(name, "difference"));
    app_close(app);
}

Test(render, mask_directional_overview, .timeout = 60) {
    check_mask("overview", "directional", "render__mask_directional_overview");
}
Test(render, mask_directional_low, .timeout = 60) { check_mask("low", "directional", "render__mask_directional_low"); }
Test(render, mask_directional_contact, .timeout = 60) {
    check_mask("contact", "directional", "render__mask_directional_contact");
}
Test(render, mask_spot_overview, .timeout = 60) { check_mask("overview", "spot", "render__mask_spot_overview"); }
Test(render, mask_spot_low, .timeout = 60) { check_mask("low", "spot", "render__mask_spot_low"); }
Test(render, mask_spot_top, .timeout = 60) { check_mask("top", "spot", "render__mask_spot_top"); }

static void check_golden(const char *preset, const char *light_type, const char *name) {
    char type[64];
    snprintf(type, sizeof type, "light_type=%s", light_type);
    const char *sets[] = {type, NULL};
    app_t *app = judge_open(W, H, preset, sets);
    img_t img = {0};
    judge_render(app, "final", &img, NULL, NULL);
    char golden[512], msg[1024];
    app_reference_name(app, app_find_view(app, "final"), golden, sizeof golden);
    /* A pixel differs when a channel is off by more than 0.1; allow 1% of
     * pixels to differ (rasterisation on another driver, edge pixels). */
    double fraction = oracle_golden(SHADELAB_GOLDEN_DIR, golden, name, &img, 0.1, msg, sizeof msg);
    cr_expect(fraction <= 0.01,
              "%s light, camera '%s': the final image does not match the reference: %s. See %s, "
              "and compare the shadow_mask and light_frustum views with the README's pictures",
              light_type, preset, msg, report_path(name, "difference"));
    img_free(&img);
    app_close(app);
}

Test(render, final_matches_reference_directional, .timeout = 60) {
    check_golden("overview", "directional", "render__final_matches_reference_directional");
}
Test(render, final_matches_reference_spot, .timeout = 60) {
    check_golden("low", "spot", "render__final_matches_reference_spot");
}

/* ---- going further: the spot's map fitted to its cone ---------------------- */

/* A spot close above the scene with a 50° cone, and the smallest map: the
 * scene's corners need a field of view of about 150°, so fitted to the scene
 * the cone gets a few dozen texels across and its surfaces break into acne
 * at the lab's bias; fitted to the cone, it gets all 512. Only pixels well
 * inside the cone are compared: outside it the light adds nothing. */
#define CONE_POSITION "1,5,1"
#define CONE_ANGLE    "50"
#define CONE_CAMERA   "contact"
#define CONE_INSIDE   0.95 /* of the half angle: the pixels compared */

Test(render, mask_spot_cone, .timeout = 60) {
    const char *name = "render__mask_spot_cone";
    const char *sets[] = {"light_type=spot",        "spot_fit=cone",
                          "spot_angle=" CONE_ANGLE, "spot_position=" CONE_POSITION,
                          "shadow_map_size=512",    NULL};
    app_t *app = judge_open(W, H, CONE_CAMERA, sets);
    light_t light;
    lab01_light(app_params(app), &light);
    float cos_inside = cosf((float)CONE_INSIDE * glm_rad(0.5f * par_f(app_params(app), "spot_angle")));
    vec3 axis;
    glm_vec3_sub(light.target, light.position, axis);
    glm_vec3_normalize(axis);

    img_t mask = {0}, depth = {0}, truth = {0}, band = {0};
    judge_render(app, "shadow_mask", &mask, NULL, NULL);
    judge_depth(app, &depth);
    cr_assert(oracle_shadow_mask(app, &depth, oracle_light(false, light.position), &truth),
              "the ray-cast ground truth could not be computed");
    oracle_edge_band(&truth, BAND, &band);
    /* What the cone does not reach is left out, like the background. */
    int inside = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            float *t = img_px(&truth, x, y);
            if (*t < 0.0f) continue;
            vec3 p, d;
            rt_unproject(app_camera(app)->inv_view_proj, x, y, *img_px(&depth, x, y), W, H, p);
            glm_vec3_sub(p, light.position, d);
            if (glm_vec3_dot(d, axis) > cos_inside * glm_vec3_norm(d))
                inside++;
            else
                *t = -1.0f;
        }
    cr_assert(inside > W * H / 4, "too few scene pixels inside the cone to compare (%d): is the scene drawn?", inside);
    mask_stats_t s = oracle_compare_mask(&truth, &band, &mask, REQUIRED, name);
    cr_expect(s.agreement >= REQUIRED && oracle_found_shadows(&s, 0.005, ORACLE_SHADOWS_FOUND),
              "spot light at (" CONE_POSITION ") with a " CONE_ANGLE
              "° cone, spot_fit=cone, a 512 x 512 map, camera '" CONE_CAMERA
              "': inside the cone the shadow mask agrees with the ray-cast truth on %.2f%% of %d pixels "
              "(need %.0f%%): %d are shadowed that the light reaches, %d lit that are blocked; %.1f%% of the %d "
              "shadowed ones are in shadow (%.0f%% needed). See %s (red: wrongly shadowed, green: wrongly lit). The "
              "map's texels go where spot_cone_matrices() puts them: does the cone fill the map, and does all of it "
              "fit in (spot_cone view)?",
              100.0 * s.agreement, s.compared, 100.0 * REQUIRED, s.wrongly_shadowed, s.wrongly_lit,
              100.0 * s.shadowed_found, s.shadowed, 100.0 * ORACLE_SHADOWS_FOUND, report_path(name, "difference"));
    img_free(&mask), img_free(&depth), img_free(&truth), img_free(&band);
    app_close(app);
}
