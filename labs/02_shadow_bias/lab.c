/* Lab 02 — Shadow bias: acne, peter-panning and how to fix them
 *
 * What it shows: comparing a surface's depth with the depth it stored itself
 * goes wrong in two directions. Without bias, sampling and quantisation make
 * lit surfaces shadow themselves in stripes (acne), worst where the light
 * grazes them. With too much bias, shadows detach from their casters and
 * light leaks under thin objects (peter-panning). The lab compares each fix
 * (constant, slope-scaled, normal offset, polygon offset, front-face culling)
 * against a ray-cast ground truth.
 *
 * Student code: shaders/bias.glsl (shadow_bias, shadow_lookup_point and,
 * going further, receiver_plane_bias) and student.c (texel size, depth-pass
 * state, recommended settings).
 *
 * Controls: 1-7 views, M next method, mouse orbits, H help. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lab.h"
#include "shadelab/gl.h"
#include "shadelab/rt.h"
#include "shadelab/shadow.h"
#include "shadelab/ui.h"

static const unsigned depth_formats[] = {GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT32F};

static struct {
    scene_t scene;
    rt_scene_t *rt;
    shd_t scene_prog, depth_prog;
    shadow_map_t map;
    light_t light;
    tex_t error_tex;
    double error_acne, error_leak; /* of the last error view: fractions */
} state;

/* ---- settings ------------------------------------------------------- */

static bias_settings_t settings_for(const par_set_t *p, int method) {
    bias_settings_t s = {0};
    switch (method) {
    case M_CONSTANT: s.constant = par_f(p, "bias_constant"); break;
    case M_SLOPE:
        s.constant = par_f(p, "bias_constant");
        s.slope = par_f(p, "bias_slope");
        s.slope_max = par_f(p, "bias_slope_max");
        break;
    case M_NORMAL: s.normal_offset = par_f(p, "normal_offset"); break;
    case M_POLYGON:
        s.offset_factor = par_f(p, "offset_factor");
        s.offset_units = par_f(p, "offset_units");
        break;
    case M_FRONT: s.cull_front = true; break;
    case M_RECOMMENDED: s = recommended_bias; break;
    case M_RECEIVER:
        s.receiver_plane = true;
        s.constant = par_f(p, "receiver_constant");
        break;
    default: break;
    }
    return s;
}

bias_settings_t lab02_settings(const par_set_t *p) { return settings_for(p, par_i(p, "method")); }

/* ---- passes ------------------------------------------------------------- */

static void depth_pass(app_t *app, const bias_settings_t *s) {
    par_set_t *p = app_params(app);
    lab02_light(p, &state.light);
    mesh_bounds_t bounds = scene_bounds(&state.scene, false);
    mat4 view, proj;
    shadow_fit_directional(state.light.direction, &bounds, view, proj);
    shadow_map_set_camera(&state.map, view, proj);
    shadow_map_resize(&state.map, 512 << par_i(p, "shadow_map_size"), depth_formats[par_i(p, "depth_format")]);
    app_pass_begin(app, "shadow depth");
    depth_pass_state(s);
    shadow_map_render(&state.map, &state.scene, &state.depth_prog);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    app_pass_end(app);
}

static void draw_scene(int mode, const bias_settings_t *b, const mat4 view_proj, const vec3 eye) {
    const shd_t *s = &state.scene_prog;
    const shadow_map_t *m = &state.map;
    glEnable(GL_DEPTH_TEST);
    shd_use(s);
    shd_set_int(s, "u_mode", mode);
    shd_set_mat4(s, "u_view_proj", (const float *)view_proj);
    shd_set_float(s, "u_bias_constant", b->constant);
    shd_set_float(s, "u_bias_slope", b->slope);
    shd_set_float(s, "u_bias_slope_max", b->slope_max);
    shd_set_float(s, "u_normal_offset", b->normal_offset);
    shd_set_float(s, "u_texel_world", shadow_texel_world(m->proj, m->size));
    shd_set_float(s, "u_view_texel_world", 2.0f / fabsf(m->proj[0][0]) / (float)m->size);
    shd_set_float(s, "u_light_depth_range", m->zfar - m->znear);
    shd_set_float(s, "u_texel_range", mode == 5 ? 8.0f : 3.0f);
    shd_set_int(s, "u_receiver_plane", b->receiver_plane);
    shd_set_float(s, "u_texel", 1.0f / (float)m->size);
    light_set_uniforms(&state.light, 180.0f, eye, s);
    shadow_map_bind(m, s, 0);
    scene_draw(&state.scene, s, false);
}

/* Lit frame for one setting into a rect of the target (the triptych's thirds). */
static void final_in_rect(app_t *app, const bias_settings_t *b, dbg_rect_t r) {
    int w, h;
    app_size(app, &w, &h);
    depth_pass(app, b);
    app_bind_target(app);
    glViewport(r.x, h - r.y - r.h, r.w, r.h);
    dbg_draw_sky(app_dbg(app));
    /* Always at the contact preset: the thin casters show peter-panning best. */
    cam_t cam = {0};
    cam_from_preset(&cam, &app_world(app)->presets[2]);
    mat4 proj, view, vp;
    cam_view(&cam, view);
    cam_proj(&cam, (float)r.w / (float)r.h, proj);
    glm_mat4_mul(proj, view, vp);
    draw_scene(0, b, vp, app_camera(app)->eye);
    glViewport(0, 0, w, h);
}

/* The error view: the shadow mask against the ray-cast truth, painted over
 * a grey copy of the final image. */
static void error_view(app_t *app, const bias_settings_t *b) {
    int w, h;
    app_size(app, &w, &h);
    const app_camera_t *cam = app_camera(app);
    img_t mask = {0}, depth = {0}, truth = {0}, final = {0}, facing = {0};
    glClearColor(0.16f, 0.18f, 0.26f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    draw_scene(1, b, cam->view_proj, cam->eye);
    bool ok = app_read_color(app, &mask) && app_read_depth(app, &depth) &&
              rt_shadow_mask(state.rt, &depth, cam->inv_view_proj, true, state.light.direction, &truth);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    draw_scene(3, b, cam->view_proj, cam->eye);
    ok = ok && app_read_color(app, &facing);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    dbg_draw_sky(app_dbg(app));
    draw_scene(0, b, cam->view_proj, cam->eye);
    ok = ok && app_read_color(app, &final);
    long lit = 0, shadowed = 0, acne = 0, leak = 0;
    for (int i = 0; ok && i < w * h; i++) {
        float t = truth.data[i], m = mask.data[4 * i], lit_side = facing.data[4 * i], *c = final.data + 4 * i;
        float grey = 0.25f + 0.5f * (0.3f * c[0] + 0.59f * c[1] + 0.11f * c[2]);
        if (t < 0.0f) continue; /* background: keep the sky */
        c[0] = c[1] = c[2] = grey;
        /* Surfaces turned away from the light are dark whatever the mask says. */
        if (lit_side < 0.5f) continue;
        if (t > 0.5f)
            lit++;
        else
            shadowed++;
        if (t > 0.5f && m < 0.5f) { /* shadowed although the light reaches it */
            c[0] = 1.0f, c[1] = 0.15f, c[2] = 0.1f;
            acne++;
        } else if (t < 0.5f && m > 0.5f) { /* lit although something blocks the light */
            c[0] = 0.1f, c[1] = 0.9f, c[2] = 1.0f;
            leak++;
        }
    }
    state.error_acne = lit ? (double)acne / (double)lit : 0.0;
    state.error_leak = shadowed ? (double)leak / (double)shadowed : 0.0;
    tex_destroy(&state.error_tex);
    if (ok && tex_create(&state.error_tex, &(tex_desc_t){.width = w, .height = h, .image = &final}))
        dbg_draw_texture(app_dbg(app), &state.error_tex, NULL);
    img_free(&mask);
    img_free(&depth);
    img_free(&truth);
    img_free(&final);
    img_free(&facing);
    char text[160];
    snprintf(text, sizeof text, "wrongly shadowed (acne): %.2f%% of lit pixels", 100.0 * state.error_acne);
    dbg_fill(app_dbg(app), (dbg_rect_t){20, h - 62, 14, 14}, (vec4){1.0f, 0.15f, 0.1f, 1.0f});
    dbg_text(app_dbg(app), 42, h - 60, 1.5f, (vec3){1, 1, 1}, text);
    snprintf(text, sizeof text, "wrongly lit (leaks): %.2f%% of shadowed pixels", 100.0 * state.error_leak);
    dbg_fill(app_dbg(app), (dbg_rect_t){20, h - 36, 14, 14}, (vec4){0.1f, 0.9f, 1.0f, 1.0f});
    dbg_text(app_dbg(app), 42, h - 34, 1.5f, (vec3){1, 1, 1}, text);
}

/* ---- lab ----------------------------------------------------------------- */

static bool init(app_t *app) {
    memset(&state, 0, sizeof state);
    if (!app_build_scene(app, &state.scene)) return false;
    mesh_cpu_t world;
    if (!scene_world_mesh(&state.scene, false, &world)) return false;
    state.rt = rt_create(&world);
    mesh_free(&world);
    return state.rt && app_shader(app, &state.scene_prog, "world.vert", "scene.frag", NULL) &&
           app_shader(app, &state.depth_prog, "shadow_depth.vert", "shadow_depth.frag", NULL);
}

static void frame(app_t *app) {
    par_set_t *p = app_params(app);
    bias_settings_t b = lab02_settings(p);
    const app_camera_t *cam = app_camera(app);
    const char *view = app_view_name(app);
    int w, h;
    app_size(app, &w, &h);
    dbg_t *dbg = app_dbg(app);

    if (!strcmp(view, "triptych")) {
        /* Not enough (none), the recommended settings, and far too much. */
        bias_settings_t none = {0}, rec = recommended_bias, much = {.constant = 0.03f, .normal_offset = 4.0f};
        const bias_settings_t *sets[3] = {&none, &rec, &much};
        const char *labels[3] = {"no bias", "recommended", "too much"};
        for (int i = 0; i < 3; i++) {
            dbg_rect_t r = {i * w / 3, 0, w / 3 - (i < 2 ? 2 : 0), h};
            final_in_rect(app, sets[i], r);
            dbg_text(dbg, r.x + 12, 14, 1.5f, (vec3){1, 1, 1}, labels[i]);
        }
        depth_pass(app, &b); /* leave the map of the chosen method for the inset */
        return;
    }
    depth_pass(app, &b);
    app_bind_target(app);
    if (app_baseline_begin(app)) { /* what the ratios of --bench refer to */
        draw_scene(4, &b, cam->view_proj, cam->eye);
        app_baseline_end(app);
    }
    app_pass_begin(app, "eye pass");
    if (!strcmp(view, "shadow_map")) {
        shadow_map_show(&state.map, dbg, (dbg_rect_t){(w - h) / 2, 0, h, h});
    } else if (!strcmp(view, "error")) {
        error_view(app, &b);
    } else {
        int mode = !strcmp(view, "shadow_mask")     ? 1
                   : !strcmp(view, "depth_texels")  ? 2
                   : !strcmp(view, "receiver_bias") ? 5
                                                    : 0;
        glClearColor(0.16f, 0.18f, 0.26f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        if (mode == 0) dbg_draw_sky(app_dbg(app));
        draw_scene(mode, &b, cam->view_proj, cam->eye);
        if (mode == 2)
            dbg_legend(dbg, (dbg_rect_t){w - 260, h - 60, 220, 16}, DBG_CMAP_DIVERGING, -3.0f, 3.0f,
                       "depth difference in texels");
        if (mode == 5)
            dbg_legend(dbg, (dbg_rect_t){w - 260, h - 60, 220, 16}, DBG_CMAP_HEAT, 0.0f, 8.0f,
                       "receiver-plane bias in texels");
    }
    app_pass_end(app);
    if (app_show_extras(app) && !strcmp(view, "final"))
        shadow_map_show(&state.map, dbg, (dbg_rect_t){w - 210, 10, 200, 200});
}

static void ui(app_t *app) {
    bias_settings_t b = lab02_settings(app_params(app));
    ui_text("settings in use: const %.4g, slope %.4g (max %.4g)", b.constant, b.slope, b.slope_max);
    ui_text("normal offset %.2g texels, polygon offset %.3g / %.3g%s%s", b.normal_offset, b.offset_factor,
            b.offset_units, b.cull_front ? ", back faces only" : "", b.receiver_plane ? ", receiver plane" : "");
    if (!strcmp(app_view_name(app), "error"))
        ui_text("acne %.2f%%   leaks %.2f%%", 100.0 * state.error_acne, 100.0 * state.error_leak);
}

/* --report: acne and leaks per method and light elevation, as Markdown. */
static void report(app_t *app, FILE *out) {
    static const float elevations[] = {8.0f, 15.0f, 25.0f, 45.0f, 60.0f};
    const int n = (int)(sizeof elevations / sizeof elevations[0]);
    par_set_t *p = app_params(app);
    fprintf(out, "| method |");
    for (int e = 0; e < n; e++) fprintf(out, " %g° acne / leaks |", elevations[e]);
    fprintf(out, "\n|---|");
    for (int e = 0; e < n; e++) fprintf(out, "---|");
    fprintf(out, "\n");
    const par_def_t *method = &app_world(app)->params[0];
    for (int m = 0; m < M_COUNT; m++) {
        fprintf(out, "| `%s` |", method->items[m]);
        for (int e = 0; e < n; e++) {
            float v[3] = {(float)m, 0, 0}, el[3] = {elevations[e], 0, 0};
            par_set_value(p, 0, v);
            par_set_value(p, par_find(p, "light_elevation"), el);
            app_render(app, app_find_view(app, "error"), NULL);
            fprintf(out, " %.2f %% / %.2f %% |", 100.0 * state.error_acne, 100.0 * state.error_leak);
        }
        fprintf(out, "\n");
    }
}

static void cleanup(app_t *app) {
    (void)app;
    rt_destroy(state.rt);
    scene_destroy(&state.scene);
    shd_destroy(&state.scene_prog);
    shd_destroy(&state.depth_prog);
    shadow_map_destroy(&state.map);
    tex_destroy(&state.error_tex);
}

LAB_MAIN(.init = init, .frame = frame, .cleanup = cleanup, .ui = ui, .report = report);
