/* Camera: the orbit camera's matrices against cglm built by hand. */
#include <math.h>

#include <criterion/criterion.h>

#include "shadelab/cam.h"

static void expect_mat_eq(mat4 a, mat4 b, const char *what) {
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++)
            cr_expect_float_eq(a[c][r], b[c][r], 1e-5f, "%s[%d][%d]: %f vs %f", what, c, r, a[c][r], b[c][r]);
}

Test(cam, eye_position_from_angles) {
    cam_t c = {.target = {1, 2, 3}, .yaw = 90, .pitch = 0, .distance = 5};
    vec3 eye;
    cam_eye(&c, eye);
    cr_expect_float_eq(eye[0], 6.0f, 1e-5f, "yaw 90 puts the eye on +x");
    cr_expect_float_eq(eye[1], 2.0f, 1e-5f);
    cr_expect_float_eq(eye[2], 3.0f, 1e-5f);
    c.yaw = 0;
    c.pitch = 90; /* clamped below the pole */
    cam_orbit(&c, 0, 0);
    cam_eye(&c, eye);
    cr_expect(eye[1] > 6.9f && fabsf(eye[2] - 3.0f) > 1e-4f, "pitch is kept off the pole");
}

Test(cam, view_matches_lookat) {
    cam_t c = {.target = {0, 1, 0}, .yaw = 30, .pitch = 20, .distance = 8};
    mat4 view, want;
    vec3 eye;
    cam_view(&c, view);
    cam_eye(&c, eye);
    glm_lookat(eye, (vec3){0, 1, 0}, (vec3){0, 1, 0}, want);
    expect_mat_eq(view, want, "view");
    /* The target lies straight ahead on -z at the given distance. */
    vec3 t;
    glm_mat4_mulv3(view, (vec3){0, 1, 0}, 1.0f, t);
    cr_expect_float_eq(t[0], 0.0f, 1e-5f);
    cr_expect_float_eq(t[1], 0.0f, 1e-5f);
    cr_expect_float_eq(t[2], -8.0f, 1e-4f);
}

Test(cam, projection_defaults) {
    cam_t c = {.distance = 1};
    mat4 p, want;
    cam_proj(&c, 16.0f / 9.0f, p);
    glm_perspective(glm_rad(45.0f), 16.0f / 9.0f, 0.1f, 100.0f, want);
    expect_mat_eq(p, want, "proj");
}

Test(cam, presets_and_zoom) {
    cam_preset_t preset = {"p", "help", {1, 0, 0}, 45, 30, 10, 60};
    cam_t c = {0};
    cam_from_preset(&c, &preset);
    cr_expect_float_eq(c.distance, 10.0f, 1e-6f);
    cr_expect_float_eq(c.fov_y, 60.0f, 1e-6f);
    cam_zoom(&c, 0.5f);
    cr_expect_float_eq(c.distance, 5.0f, 1e-6f);
    cam_zoom(&c, -1.0f); /* ignored */
    cr_expect_float_eq(c.distance, 5.0f, 1e-6f);
}
