/* Lab 01 — Shadow mapping
 *
 * What it shows: the two-pass algorithm. Pass 1 renders the scene's depth
 * from the light into a depth texture (the shadow map). Pass 2 renders from
 * the eye; each fragment is projected into the light's view and its depth is
 * compared with the stored one: farther means something else is nearer to the
 * light, so the fragment is in shadow.
 *
 * Student code: light_matrices() in student.c (the light's camera),
 * shadow_coord() / shadow_lit() in shaders/shadow.glsl (the test) and,
 * going further, spot_cone_matrices() in spot_cone.c (the spot's camera
 * fitted to its cone).
 *
 * Controls: 1-7 views, L light type, K casters on/off, F spot fit, mouse orbits,
 * H help. Parameters, views, presets and the scene: world.c (or --list). */
#include <math.h>
#include <stdio.h>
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
    if (state.light.type == LIGHT_SPOT && par_i(p, "spot_fit") == 1)
        spot_cone_matrices(&state.light, par_f(p, "spot_angle"), &bounds, view, proj);
    else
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

/* The spot_cone view: the shadow map, the spot's cone edge where the light's
 * camera puts it, and how much of the map the cone uses. */
static void show_cone(app_t *app, dbg_t *dbg, dbg_rect_t rect) {
    int w, h;
    app_size(app, &w, &h);
    shadow_map_show(&state.map, dbg, rect);
    const vec3 yellow = {1.0f, 0.85f, 0.2f};
    if (state.light.type != LIGHT_SPOT) {
        dbg_text(dbg, rect.x + 8, 8, 2.0f, yellow, "directional light: no cone (L: spot light)");
        return;
    }
    vec3 axis, u, v, p;
    glm_vec3_sub(state.light.target, state.light.position, axis);
    float dist = glm_vec3_norm(axis);
    glm_vec3_normalize(axis);
    glm_vec3_ortho(axis, u);
    glm_vec3_normalize(u);
    glm_vec3_cross(axis, u, v);
    float half = glm_rad(0.5f * par_f(app_params(app), "spot_angle")), radius = 0.0f;
    /* The edge in the map's [-1, 1] square, drawn into the rect: x shrinks
     * by rect.w / w around the rect's centre (the rect spans the height). */
    mat4 to_rect = GLM_MAT4_IDENTITY_INIT;
    to_rect[0][0] = (float)rect.w / (float)w;
    to_rect[3][0] = (2.0f * (float)rect.x + (float)rect.w) / (float)w - 1.0f;
    vec3 prev = {0};
    bool prev_in = false;
    for (int i = 0; i <= 96; i++) {
        float phi = 2.0f * GLM_PIf * (float)i / 96.0f;
        for (int k = 0; k < 3; k++)
            p[k] = state.light.position[k] +
                   dist * (cosf(half) * axis[k] + sinf(half) * (cosf(phi) * u[k] + sinf(phi) * v[k]));
        vec4 c;
        glm_mat4_mulv(state.map.view_proj, (vec4){p[0], p[1], p[2], 1.0f}, c);
        vec3 ndc = {c[0] / c[3], c[1] / c[3], 0.0f};
        /* Only inside the map: beyond it the cone has no texels at all. */
        bool in = c[3] > 0.0f && fmaxf(fabsf(ndc[0]), fabsf(ndc[1])) <= 1.0f;
        if (in && prev_in) dbg_line(dbg, prev, ndc, yellow);
        if (c[3] > 0.0f) radius = fmaxf(radius, sqrtf(ndc[0] * ndc[0] + ndc[1] * ndc[1]));
        glm_vec3_copy(ndc, prev);
        prev_in = in;
    }
    dbg_flush_lines(dbg, to_rect, false);
    /* Share of the square [-1, 1]^2 inside the circle of that radius. */
    float r2 = radius * radius, area = GLM_PIf * r2;
    if (radius > 1.0f) area -= 4.0f * (r2 * acosf(fminf(1.0f / radius, 1.0f)) - sqrtf(r2 - 1.0f));
    char line[160];
    snprintf(line, sizeof line, "fit: %s   cone: %.0f%% of the map%s",
             par_i(app_params(app), "spot_fit") ? "cone" : "scene", radius < GLM_SQRT2f ? 25.0f * area : 100.0f,
             radius > 1.001f ? ", its edge leaves the map" : "");
    dbg_text(dbg, rect.x + 8, 8, 2.0f, yellow, line);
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
    } else if (!strcmp(view, "spot_cone")) {
        show_cone(app, dbg, (dbg_rect_t){(w - h) / 2, 0, h, h});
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
