/* Lab 03 — graded render tests: the shadow mask against the ray-cast truth
 * for a point light, looking at each of the six directions, for the default
 * light and one close to a wall. */
#include <stdio.h>

#include <criterion/criterion.h>

#include "judge.h"
#include "oracle.h"
#include "world.h"

#define W        400
#define H        300
#define BAND     3
#define REQUIRED 0.99

static void check_mask(const char *preset, const char *light, const char *name) {
    char pos[96];
    snprintf(pos, sizeof pos, "light_position=%s", light);
    const char *sets[] = {pos, NULL};
    app_t *app = judge_open(W, H, preset, sets);
    oracle_light_t ol = {.directional = false};
    lab03_light_position(app, ol.dir_or_pos);
    mask_stats_t s = oracle_check_mask(app, ol, BAND, REQUIRED, name);
    cr_expect(s.compared > W * H / 2, "too few pixels to compare (%d)", s.compared);
    cr_expect(s.agreement >= REQUIRED,
              "light at (%s), camera '%s': the shadow mask agrees with the ray-cast truth on %.2f%% of %d pixels "
              "(need %.0f%%): %d wrongly shadowed, %d wrongly lit. See %s_difference.png. The faces looked at "
              "here are the ones to check in the cube_faces and face_id views",
              light, preset, 100.0 * s.agreement, s.compared, 100.0 * REQUIRED, s.wrongly_shadowed, s.wrongly_lit,
              name);
    cr_expect(oracle_found_shadows(&s, 0.005, ORACLE_SHADOWS_FOUND),
              "light at (%s), camera '%s': of the %d pixels in shadow here, your mask has only %.1f%% in shadow "
              "(90%% needed). See %s_difference.png (green: wrongly lit)",
              light, preset, s.shadowed, 100.0 * s.shadowed_found, name);
    app_close(app);
}

#define CENTRE "0.3,2,0.4"
#define WALL   "3.3,2.6,-3.1"
#define MASK_TEST(preset, where, light)                                                                                \
    Test(render, preset##_##where, .timeout = 60) { check_mask(#preset, light, "render__" #preset "_" #where); }

MASK_TEST(look_px, centre, CENTRE)
MASK_TEST(look_nx, centre, CENTRE)
MASK_TEST(look_py, centre, CENTRE)
MASK_TEST(look_ny, centre, CENTRE)
MASK_TEST(look_pz, centre, CENTRE)
MASK_TEST(look_nz, centre, CENTRE)
MASK_TEST(overview, wall, WALL)
MASK_TEST(look_nx, wall, WALL)
MASK_TEST(look_pz, wall, WALL)
MASK_TEST(look_ny, wall, WALL)
