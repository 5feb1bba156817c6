/* Lab 04 — Perspective aliasing: cascaded shadow maps and LiSPSM
 *
 * What it shows: a uniform shadow map spreads its texels evenly over the
 * whole view, but perspective makes nearby ground large on screen: one
 * texel there covers many pixels (stair-stepping), while far away many
 * texels fall into one pixel. Splitting the view range into slices, each
 * with its own map (cascades), and warping the map with a perspective of its
 * own (LiSPSM) put the texels where the pixels are. The aliasing view
 * measures it per pixel.
 *
 * Student code: student.c (split distances, cascade fitting with
 * stabilisation, the LiSPSM matrix); going further, shaders/cascade_blend.glsl
 * (blending between cascades over a band before each split).
 *
 * Controls: 1-9 views, M next method, B blend, mouse orbits, H help. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lab.h"
#include "shadelab/gl.h"
#include "shadelab/rt.h"
#include "shadelab/shadow.h"

static struct {
    scene_t scene;
    app_variants_t scene_progs; /* scene.frag per view mode and blend setting */
    shd_t depth_prog;
    shadow_array_t cascades; /* the maps, layers of one array texture */
    int count;
    float split_far[4];
    float blend_band; /* 0: switch at the splits; else the band, a fraction of each slice */
    vec3 light;
    vec3 frusta[4][8]; /* slices, for the overview */
} state;

/* ---- light cameras ------------------------------------------------------- */

/* Corners of the view frustum between distances a and b. */
static void slice_corners(app_t *app, float a, float b, vec3 out[8]) {
    const app_camera_t *c = app_camera(app);
    int w, h;
    app_size(app, &w, &h);
    cam_t *cam = app_cam(app);
    float ty = tanf(glm_rad((cam->fov_y > 0 ? cam->fov_y : 45.0f) * 0.5f)), tx = ty * (float)w / (float)h;
    vec3 fwd = {-c->view[0][2], -c->view[1][2], -c->view[2][2]}, right = {c->view[0][0], c->view[1][0], c->view[2][0]},
         up = {c->view[0][1], c->view[1][1], c->view[2][1]};
    for (int i = 0; i < 8; i++) {
        float d = i & 4 ? b : a;
        for (int k = 0; k < 3; k++)
            out[i][k] = c->eye[k] + fwd[k] * d + right[k] * (i & 1 ? tx : -tx) * d + up[k] * (i & 2 ? ty : -ty) * d;
    }
}

/* The part of a slice that holds geometry: the frustum's cross-sections at
 * BODY_STEPS distances from a to b, each clamped to the scene's box (their
 * hull approximates slice ∩ scene), then the same pushed towards the light,
 * so casters outside the slice are inside the map's depth range. */
#define BODY_STEPS  8
#define BODY_POINTS (BODY_STEPS * 4 * 2)

static int body_points(app_t *app, float a, float b, vec3 out[BODY_POINTS]) {
    mesh_bounds_t box = scene_bounds(&state.scene, false);
    int n = 0;
    for (int k = 0; k < BODY_STEPS; k++) {
        /* Geometric steps: cross-sections grow with distance. */
        float d = a * powf(b / a, (float)k / (float)(BODY_STEPS - 1));
        vec3 c[8];
        slice_corners(app, d, d, c);
        for (int i = 0; i < 4; i++, n++) {
            glm_vec3_maxv(c[i], box.min, out[n]);
            glm_vec3_minv(out[n], box.max, out[n]);
        }
    }
    for (int i = 0; i < n; i++) {
        vec3 push;
        glm_vec3_scale(state.light, LAB04_CASTER_REACH, push);
        glm_vec3_add(out[i], push, out[n + i]);
    }
    return 2 * n;
}

/* An orthographic light camera fitted to points in light space. */
static void fit_points(const vec3 *p, int n, mat4 view, mat4 proj) {
    vec3 up = {0, 1, 0}, origin = {0, 0, 0}, back;
    if (fabsf(state.light[1]) > 0.99f) glm_vec3_copy((vec3){0, 0, 1}, up);
    glm_vec3_negate_to(state.light, back);
    glm_lookat(origin, back, up, view);
    vec3 lo = {INFINITY, INFINITY, INFINITY}, hi = {-INFINITY, -INFINITY, -INFINITY};
    for (int i = 0; i < n; i++) {
        vec3 q;
        glm_mat4_mulv3(view, (float *)p[i], 1.0f, q);
        glm_vec3_minv(lo, q, lo);
        glm_vec3_maxv(hi, q, hi);
    }
    glm_ortho(lo[0], hi[0], lo[1], hi[1], -hi[2], -lo[2], proj);
}

int lab04_light_maps(mat4 view_proj[4], float split_far[4]) {
    for (int i = 0; i < state.count; i++) {
        glm_mat4_copy(state.cascades.maps[i].view_proj, view_proj[i]);
        split_far[i] = state.split_far[i];
    }
    return state.count;
}

static bool light_cameras(app_t *app) {
    par_set_t *p = app_params(app);
    lab04_light(p, state.light);
    int method = par_i(p, "method");
    state.count = method == M_CASCADES || method == M_BOTH ? par_i(p, "cascades") : 1;
    float c[5];
    if (state.count > 1)
        split_distances(LAB04_NEAR, LAB04_FAR, state.count, par_f(p, "lambda"), c);
    else
        c[0] = LAB04_NEAR, c[1] = LAB04_FAR;
    /* Equal total texels: n maps of side total / sqrt(n). */
    int total = 1024 << par_i(p, "resolution");
    int size = (int)lroundf((float)total / sqrtf((float)state.count));
    const app_camera_t *cam = app_camera(app);
    vec3 view_dir = {-cam->view[0][2], -cam->view[1][2], -cam->view[2][2]};
    state.blend_band = par_b(p, "blend") ? par_f(p, "blend_band") : 0.0f;
    if (!shadow_array_resize(&state.cascades, state.count, size, 0)) return false;
    for (int i = 0; i < state.count; i++) {
        vec3 corners[8], body[BODY_POINTS];
        /* Blending reads map i in the band at the end of slice i - 1, so its
         * map must cover that band too: the slices overlap by it. */
        float start = i > 0 ? c[i] - state.blend_band * (c[i] - c[i - 1]) : c[i];
        slice_corners(app, start, c[i + 1], corners);
        memcpy(state.frusta[i], corners, sizeof corners);
        state.split_far[i] = c[i + 1];
        mat4 view, proj, vp;
        if (method == M_LISPSM || method == M_BOTH) {
            int n = body_points(app, start, c[i + 1], body);
            lispsm_matrix(body, n, state.light, cam->eye, view_dir, fmaxf(start, LAB04_NEAR), c[i + 1],
                          par_f(p, "lispsm_n"), vp);
            glm_mat4_identity(view);
            glm_mat4_copy(vp, proj);
        } else if (method == M_UNIFORM) {
            /* The fair baseline: an orthographic box fitted tightly, in light
             * space, to the same body LiSPSM gets. */
            int n = body_points(app, start, c[i + 1], body);
            fit_points(body, n, view, proj);
        } else {
            /* The cross-sections only: the cascade reaches towards the light itself. */
            int n = body_points(app, start, c[i + 1], body) / 2;
            fit_cascade((const vec3 *)body, n, state.light, size, par_b(p, "stabilize"), view, proj);
        }
        shadow_map_set_camera(&state.cascades.maps[i], view, proj);
    }
    return true;
}

/* ---- passes --------------------------------------------------------------- */

static void depth_passes(app_t *app) {
    app_pass_begin(app, "shadow depth");
    for (int i = 0; i < state.count; i++) shadow_map_render(&state.cascades.maps[i], &state.scene, &state.depth_prog);
    app_pass_end(app);
}

/* scene.frag for a view mode, with or without blending (init compiles the
 * two of the final view, so that an error in cascade_blend.glsl stops the
 * lab at once). */
static const shd_t *scene_program(app_t *app, int mode, bool blend) {
    return app_variant(app, &state.scene_progs, "#define LAB04_MODE %d\n#define LAB04_BLEND %d\n", mode, blend);
}

static void draw_scene(app_t *app, int mode, const mat4 view_proj, const vec3 eye) {
    const shd_t *s = scene_program(app, mode, state.blend_band > 0.0f);
    if (!s) return;
    const app_camera_t *cam = app_camera(app);
    glEnable(GL_DEPTH_TEST);
    shd_use(s);
    shd_set_mat4(s, "u_view_proj", (const float *)view_proj);
    shd_set_int(s, "u_count", state.count);
    tex_bind(&state.cascades.depth, 0);
    shd_set_int(s, "u_maps", 0);
    for (int i = 0; i < 4; i++) {
        const shadow_map_t *m = &state.cascades.maps[i < state.count ? i : 0];
        char name[32];
        snprintf(name, sizeof name, "u_light_vp[%d]", i);
        shd_set_mat4(s, name, (const float *)m->view_proj);
        snprintf(name, sizeof name, "u_split_far[%d]", i);
        shd_set_float(s, name, i < state.count ? state.split_far[i] : LAB04_FAR);
    }
    shd_set_float(s, "u_map_size", (float)state.cascades.maps[0].size);
    shd_set_float(s, "u_bias", par_f(app_params(app), "bias"));
    shd_set_float(s, "u_near", LAB04_NEAR);
    shd_set_float(s, "u_blend_band", state.blend_band);
    shd_set_vec3(s, "u_view_dir", (vec3){-cam->view[0][2], -cam->view[1][2], -cam->view[2][2]});
    light_t light = {.type = LIGHT_DIRECTIONAL};
    glm_vec3_copy(state.light, light.direction);
    light_set_uniforms(&light, 180.0f, eye, s);
    shd_set_vec3(s, "u_eye", cam->eye); /* the cascades are chosen by the eye's distance */
    scene_draw(&state.scene, s, false);
    glActiveTexture(GL_TEXTURE0);
}

static void overview(app_t *app) {
    int w, h;
    app_size(app, &w, &h);
    cam_t top = {.target = {0, 0, -30.0f}, .pitch = 75.0f, .yaw = 25.0f, .distance = 75.0f, .fov_y = 45.0f};
    mat4 view, proj, vp;
    cam_view(&top, view);
    cam_proj(&top, (float)w / (float)h, proj);
    glm_mat4_mul(proj, view, vp);
    vec3 eye;
    cam_eye(&top, eye);
    dbg_draw_sky(app_dbg(app));
    draw_scene(app, 3, vp, eye);
    dbg_t *dbg = app_dbg(app);
    static const float colors[4][3] = {{1, 0.45f, 0.4f}, {0.45f, 1, 0.45f}, {0.45f, 0.6f, 1}, {1, 0.95f, 0.4f}};
    for (int i = 0; i < state.count; i++) {
        const vec3 *c = state.frusta[i];
        for (int k = 0; k < 8; k++)
            for (int bit = 1; bit < 8; bit <<= 1)
                if (!(k & bit)) dbg_line(dbg, c[k], c[k | bit], (vec3){1, 1, 1});
        mat4 inv;
        glm_mat4_inv(state.cascades.maps[i].view_proj, inv);
        dbg_frustum(dbg, inv, (float *)colors[i]);
    }
    dbg_flush_lines(dbg, vp, false);
    dbg_text(dbg, 12, 12, 1.5f, (vec3){1, 1, 1}, "white: view frustum slices   coloured: each map's light frustum");
}

/* ---- lab ------------------------------------------------------------------ */

static bool init(app_t *app) {
    memset(&state, 0, sizeof state);
    state.scene_progs.vs = "world.vert";
    state.scene_progs.fs = "scene.frag";
    return app_build_scene(app, &state.scene) && scene_program(app, 0, false) && scene_program(app, 0, true) &&
           app_shader(app, &state.depth_prog, "shadow_depth.vert", "shadow_depth.frag", NULL);
}

static void frame(app_t *app) {
    bool maps = light_cameras(app);
    if (maps) depth_passes(app);
    app_bind_target(app);
    const app_camera_t *cam = app_camera(app);
    const char *view = app_view_name(app);
    int w, h;
    app_size(app, &w, &h);
    dbg_t *dbg = app_dbg(app);
    glClearColor(0.16f, 0.18f, 0.26f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (!maps) {
        dbg_text(dbg, 12, 12, 1.5f, (vec3){1, 0.4f, 0.3f}, "the shadow maps could not be created (see the log)");
        return;
    }
    if (app_baseline_begin(app)) { /* what the ratios of --bench refer to */
        draw_scene(app, 6, cam->view_proj, cam->eye);
        app_baseline_end(app);
    }
    app_pass_begin(app, "eye pass");
    if (!strcmp(view, "shadow_maps")) {
        int cols = state.count > 1 ? 2 : 1, side = state.count > 1 ? h / 2 : h;
        for (int i = 0; i < state.count; i++)
            shadow_map_show(
                &state.cascades.maps[i], dbg,
                (dbg_rect_t){(w - cols * side) / 2 + (i % cols) * side, (i / cols) * side, side - 2, side - 2});
    } else if (!strcmp(view, "overview")) {
        overview(app);
    } else {
        int mode = !strcmp(view, "aliasing")         ? 1
                   : !strcmp(view, "aliasing_value") ? 2
                   : !strcmp(view, "cascades")       ? 3
                   : !strcmp(view, "texel_grid")     ? 4
                   : !strcmp(view, "shadow_mask")    ? 5
                   : !strcmp(view, "blend_value")    ? 7
                                                     : 0;
        if (mode != 5 && mode != 2 && mode != 7) dbg_draw_sky(app_dbg(app));
        draw_scene(app, mode, cam->view_proj, cam->eye);
        if (mode == 1)
            dbg_legend(dbg, (dbg_rect_t){w - 260, h - 50, 220, 14}, DBG_CMAP_HEAT, -2.0f, 6.0f,
                       "log2 pixels per texel");
    }
    app_pass_end(app);
}

static int cmp_float(const void *a, const void *b) {
    float x = *(const float *)a, y = *(const float *)b;
    return (x > y) - (x < y);
}

/* --report: the screen size of a texel on lit ground (median and 95th
 * percentile, in pixels; lower is better) per method and camera preset. */
static void report(app_t *app, FILE *out) {
    static const char *methods[] = {"uniform", "cascades", "cascades", "lispsm", "both"};
    int w, h;
    app_size(app, &w, &h);
    float *m = malloc(sizeof(float) * (size_t)w * (size_t)h);
    const lab_world_t *world = app_world(app);
    fprintf(out, "| method |");
    for (int c = 0; c < world->preset_count; c++) fprintf(out, " `%s`: median / p95 |", world->presets[c].name);
    fprintf(out, "\n|---|");
    for (int c = 0; c < world->preset_count; c++) fprintf(out, "---|");
    fprintf(out, "\n");
    for (int k = 0; k < 5; k++) {
        fprintf(out, "| `%s`%s |", methods[k], k == 2 ? " (stabilised)" : "");
        app_set(app, k == 2 ? "stabilize=on" : "stabilize=off");
        for (int c = 0; c < world->preset_count; c++) {
            char set[64];
            snprintf(set, sizeof set, "method=%s", methods[k]);
            app_set(app, set);
            app_set_camera(app, world->presets[c].name);
            img_t mask = {0}, val = {0}, depth = {0};
            app_render(app, app_find_view(app, "shadow_mask"), &mask);
            app_render(app, app_find_view(app, "aliasing_value"), &val);
            app_read_depth(app, &depth);
            int n = 0;
            for (int y = 0; y < h; y++)
                for (int x = 0; x < w; x++) {
                    float d = *img_px(&depth, x, y);
                    if (d >= 1.0f || img_px(&mask, x, y)[0] < 0.5f) continue;
                    vec3 p;
                    rt_unproject(app_camera(app)->inv_view_proj, x, y, d, w, h, p);
                    if (p[1] > 0.01f || p[2] < -60.0f) continue;
                    m[n++] = powf(2.0f, img_px(&val, x, y)[0] * 16.0f - 8.0f);
                }
            qsort(m, (size_t)n, sizeof(float), cmp_float);
            if (n)
                fprintf(out, " %.2f / %.2f |", m[n / 2], m[(int)(0.95 * n)]);
            else
                fprintf(out, " – |");
            img_free(&mask);
            img_free(&val);
            img_free(&depth);
        }
        fprintf(out, "\n");
    }
    free(m);
}

static void cleanup(app_t *app) {
    (void)app;
    scene_destroy(&state.scene);
    app_variants_destroy(&state.scene_progs);
    shd_destroy(&state.depth_prog);
    shadow_array_destroy(&state.cascades);
}

LAB_MAIN(.init = init, .frame = frame, .cleanup = cleanup, .report = report);
