/* Lab 01 — Shadow mapping
 *
 * What it shows: the two-pass algorithm. Pass 1 renders the scene's depth
 * from the light into a depth texture (the shadow map). Pass 2 renders from
 * the eye; each fragment is projected into the light's view and its depth is
 * compared with the stored one: farther means something else is nearer to the
 * light, so the fragment is in shadow.
 *
 * Student code: light_matrices() in student.c (the light's camera) and
 * shadow_coord() / shadow_lit() in shaders/shadow.glsl (the test).
 *
 * Controls: 1-6 views, L light type, K casters on/off, mouse orbits,
 * H help. Parameters, views, presets and the scene: world.c (or --list). */
#include <math.h>
#include <string.h>

#include "lab.h"
#include "shadelab/gl.h"
#include "shadelab/shadow.h"

static struct {
    scene_t scene;
    shd_t scene_prog, depth_prog;
    shadow_map_t map;
    light_t light;
} state;

void lab01_light_camera(mat4 view, mat4 proj) {
    glm_mat4_copy(state.map.view, view);
    glm_mat4_copy(state.map.proj, proj);
}

/* ---- passes ------------------------------------------------------------ */

static void depth_pass(app_t *app) {
    par_set_t *p = app_params(app);
    lab01_light(p, &state.light);
    mesh_bounds_t bounds = lab01_bounds(&state.scene);
    mat4 view, proj;
    light_matrices(&state.light, &bounds, view, proj);
    shadow_map_set_camera(&state.map, view, proj);
    app_pass_begin(app, "shadow depth");
    shadow_map_resize(&state.map, 512 << par_i(p, "shadow_map_size"), 0);
    shadow_map_render(&state.map, &state.scene, &state.depth_prog);
    app_pass_end(app);
}

static void draw_scene(app_t *app, int mode, const mat4 view_proj, const vec3 eye) {
    const shd_t *s = &state.scene_prog;
    par_set_t *p = app_params(app);
    glEnable(GL_DEPTH_TEST);
    shd_use(s);
    shd_set_int(s, "u_mode", mode);
    shd_set_mat4(s, "u_view_proj", (const float *)view_proj);
    shd_set_float(s, "u_bias", par_f(p, "bias"));
    shd_set_float(s, "u_diff_range", 0.02f);
    light_set_uniforms(&state.light, par_f(p, "spot_angle"), eye, s);
    shadow_map_bind(&state.map, s, 0);
    scene_draw(&state.scene, s, false);
}

/* ---- lab ----------------------------------------------------------------- */

static bool init(app_t *app) {
    memset(&state, 0, sizeof state);
    return app_build_scene(app, &state.scene) && app_shader(app, &state.scene_prog, "world.vert", "scene.frag", NULL) &&
           app_shader(app, &state.depth_prog, "shadow_depth.vert", "shadow_depth.frag", NULL) &&
           shadow_map_resize(&state.map, 512 << par_i(app_params(app), "shadow_map_size"), 0);
}

static void frame(app_t *app) {
    depth_pass(app);
    app_bind_target(app);
    const app_camera_t *cam = app_camera(app);
    const char *view = app_view_name(app);
    int w, h;
    app_size(app, &w, &h);
    dbg_t *dbg = app_dbg(app);

    if (app_baseline_begin(app)) { /* what the ratios of --bench refer to */
        draw_scene(app, 1, cam->view_proj, cam->eye);
        app_baseline_end(app);
    }
    app_pass_begin(app, "eye pass");
    if (!strcmp(view, "shadow_map")) {
        shadow_map_show(&state.map, dbg, (dbg_rect_t){(w - h) / 2, 0, h, h});
    } else if (!strcmp(view, "light_view")) {
        /* The light's projection is square: show it square, like the map. */
        glViewport((w - h) / 2, 0, h, h);
        dbg_draw_sky(app_dbg(app));
        mat4 inv;
        glm_mat4_inv(state.map.view, inv);
        draw_scene(app, 1, state.map.view_proj, inv[3]);
    } else {
        int mode = !strcmp(view, "shadow_mask") ? 2 : !strcmp(view, "depth_difference") ? 3 : 0;
        /* Data views get a flat slate background, distinct from black = shadow. */
        glClearColor(0.16f, 0.18f, 0.26f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        if (mode == 0) dbg_draw_sky(app_dbg(app));
        draw_scene(app, mode, cam->view_proj, cam->eye);
    }
    app_pass_end(app);

    if (!strcmp(view, "depth_difference"))
        dbg_legend(dbg, (dbg_rect_t){w - 260, h - 60, 220, 16}, DBG_CMAP_DIVERGING, -0.02f, 0.02f,
                   "fragment - stored depth");
    if (!strcmp(view, "light_frustum")) {
        mat4 inv;
        glm_mat4_inv(state.map.view_proj, inv);
        dbg_frustum(dbg, inv, (vec3){1.0f, 0.85f, 0.2f});
        vec3 c = {0, 0.5f, 0}, tip;
        glm_vec3_scale(state.light.direction, 2.5f, tip);
        glm_vec3_add(c, tip, tip);
        dbg_line(dbg, c, state.light.type == LIGHT_SPOT ? state.light.position : tip, (vec3){1, 1, 1});
        dbg_flush_lines(dbg, cam->view_proj, false);
    }
    if (app_show_extras(app) && !strcmp(view, "final"))
        shadow_map_show(&state.map, dbg, (dbg_rect_t){w - 210, 10, 200, 200});
}

static void cleanup(app_t *app) {
    (void)app;
    scene_destroy(&state.scene);
    shd_destroy(&state.scene_prog);
    shd_destroy(&state.depth_prog);
    shadow_map_destroy(&state.map);
}

LAB_MAIN(.init = init, .frame = frame, .cleanup = cleanup);
