/* Lab 01 — graded render tests: the shadow mask against a ray-cast ground
 * truth, and the final image against the reference rendered from the
 * solution. */
#include <math.h>
#include <stdio.h>

#include <criterion/criterion.h>

#include "judge.h"
#include "oracle.h"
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
