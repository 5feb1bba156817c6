/* Lab 03 — graded render tests: the shadow mask against the ray-cast truth
 * for a point light, for the default light and one close to a corner of the
 * room. The floor below the light (face -Y) is seen from the overview. */
#include <stdio.h>

#include <criterion/criterion.h>

#include "judge.h"
#include "oracle.h"
#include "world.h"

#define W        400
#define H        300
#define BAND     3
#define REQUIRED 0.99

/* The mask for the lab opened at `preset`, the light at `light` and the
 * further assignment `extra` (NULL: none), against the ray-cast truth. */
static void check_mask(const char *preset, const char *light, const char *extra, const char *name) {
    char pos[96];
    snprintf(pos, sizeof pos, "light_position=%s", light);
    const char *sets[] = {pos, extra, NULL};
    app_t *app = judge_open(W, H, preset, sets);
    oracle_light_t ol = {.directional = false};
    lab03_light_position(app, ol.dir_or_pos);
    float far = par_f(app_params(app), "far"), bias = par_f(app_params(app), "bias");
    mask_stats_t s = oracle_check_mask(app, ol, BAND, REQUIRED, name);
    cr_expect(s.compared > W * H / 2, "too few pixels to compare (%d)", s.compared);
    cr_expect(s.agreement >= REQUIRED,
              "light at (%s), u_far = %g, u_bias = %g, camera '%s': the shadow mask of cube_shadow_lit() agrees "
              "with the ray-cast truth on %.2f%% of %d pixels (need %.0f%%): %d wrongly shadowed, %d wrongly lit. "
              "See %s. The faces looked at here are the ones to check in the cube_faces and "
              "face_id views",
              light, far, bias, preset, 100.0 * s.agreement, s.compared, 100.0 * REQUIRED, s.wrongly_shadowed,
              s.wrongly_lit, report_path(name, "difference"));
    cr_expect(oracle_found_shadows(&s, 0.005, ORACLE_SHADOWS_FOUND),
              "light at (%s), u_far = %g, camera '%s': of the %d pixels in shadow here, the mask of "
              "cube_shadow_lit() has only %.1f%% in shadow (90%% needed). See %s (green: wrongly lit)",
              light, far, preset, s.shadowed, 100.0 * s.shadowed_found, report_path(name, "difference"));
    app_close(app);
}

/* The light in the middle of the room, at the lab's defaults; and close to
 * a corner of the room, where the walls are hit very obliquely, at a far
 * distance other than the default (the farthest corner of the room is 10.5
 * from it, so nothing is clamped at 12). */
#define CENTRE   "0.3,2,0.4"
#define WALL     "3.3,2.6,-3.1"
#define WALL_FAR "far=12"
#define MASK_TEST(preset, where, light, extra)                                                                         \
    Test(render, preset##_##where, .timeout = 60) { check_mask(#preset, light, extra, "render__" #preset "_" #where); }

MASK_TEST(look_px, centre, CENTRE, NULL)
MASK_TEST(look_nx, centre, CENTRE, NULL)
MASK_TEST(look_py, centre, CENTRE, NULL)
MASK_TEST(overview, centre, CENTRE, NULL)
MASK_TEST(look_pz, centre, CENTRE, NULL)
MASK_TEST(look_nz, centre, CENTRE, NULL)
MASK_TEST(overview, wall, WALL, WALL_FAR)
MASK_TEST(look_nx, wall, WALL, WALL_FAR)
MASK_TEST(look_pz, wall, WALL, WALL_FAR)
MASK_TEST(look_nz, wall, WALL, WALL_FAR)
