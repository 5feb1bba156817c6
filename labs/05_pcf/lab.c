/* Lab 05 — Percentage-closer filtering and fake soft shadows
 *
 * What it shows: a shadow map answers "lit or not" per texel, so shadow
 * edges are stair-stepped. PCF looks up several texels around the
 * fragment, does the depth test for each, and averages the results: the
 * percentage of the kernel that is lit. Hardware does 2x2 of it in one
 * lookup; larger kernels cost more and give wider, fake soft edges; a
 * rotated Poisson disk trades banding for noise; PCSS widens the kernel
 * with the distance between blocker and receiver, as a real area light does.
 *
 * Student code: shaders/pcf.glsl and configure_compare_sampler() in student.c.
 *
 * Controls: 1-5 views, M next method, mouse orbits, H help. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lab.h"
#include "shadelab/gl.h"
#include "shadelab/light.h"
#include "shadelab/rt.h"

static const char *method_names[M_COUNT] = {"hard", "hardware 2x2", "grid", "Poisson", "PCSS"};

static struct {
    scene_t scene;
    app_variants_t scene_progs; /* scene.frag per view mode and filter */
    shd_t depth_prog;
    shadow_map_t map;
    unsigned nearest_sampler, compare_sampler;
    vec2 poisson[LAB05_POISSON];
    light_t light;
} state;

const shadow_map_t *lab05_shadow_map(void) { return &state.map; }
unsigned lab05_compare_sampler(void) { return state.compare_sampler; }

/* ---- passes ------------------------------------------------------------- */

static void depth_pass(app_t *app) {
    lab05_light(app_params(app), state.light.direction, NULL);
    mat4 view, proj;
    int size = lab05_light_camera(app, view, proj);
    shadow_map_set_camera(&state.map, view, proj);
    shadow_map_resize(&state.map, size, 0);
    app_pass_begin(app, "shadow depth");
    shadow_map_render(&state.map, &state.scene, &state.depth_prog);
    app_pass_end(app);
}

void lab05_bind_filter(app_t *app, const shd_t *s) {
    par_set_t *p = app_params(app);
    const shadow_map_t *m = &state.map;
    /* One depth texture, two samplers: plain reads and hardware comparison. */
    tex_bind(&m->depth, 0);
    glBindSampler(0, state.nearest_sampler);
    tex_bind(&m->depth, 1);
    glBindSampler(1, state.compare_sampler);
    shd_set_int(s, "u_shadow_map", 0);
    shd_set_int(s, "u_shadow_cmp", 1);
    shd_set_vec2(s, "u_texel", (vec2){1.0f / (float)m->size, 1.0f / (float)m->size});
    shd_set_float(s, "u_bias", par_f(p, "bias"));
    shd_set_int(s, "u_kernel", par_i(p, "kernel"));
    shd_set_float(s, "u_radius", par_f(p, "radius"));
    shd_set_int(s, "u_poisson_count", par_i(p, "poisson_count"));
    glUniform2fv(glGetUniformLocation(s->id, "u_poisson"), LAB05_POISSON, (const float *)state.poisson);
    shd_set_float(s, "u_poisson_radius", par_f(p, "poisson_radius"));
    shd_set_float(s, "u_depth_range", m->zfar - m->znear);
    shd_set_vec2(s, "u_map_world", (vec2){2.0f / fabsf(m->proj[0][0]), 2.0f / fabsf(m->proj[1][1])});
    shd_set_float(s, "u_light_tan", 2.0f * tanf(glm_rad(0.5f * par_f(p, "light_size"))));
    shd_set_float(s, "u_search_texels", 40.0f);
}

static void draw_scene(app_t *app, int mode, int method, const mat4 view_proj) {
    const shd_t *s =
        app_variant(app, &state.scene_progs, "#define LAB05_MODE %d\n#define LAB05_METHOD %d\n", mode, method);
    if (!s) return;
    const shadow_map_t *m = &state.map;
    glEnable(GL_DEPTH_TEST);
    shd_use(s);
    shd_set_mat4(s, "u_view_proj", (const float *)view_proj);
    shd_set_mat4(s, "u_light_view_proj", (const float *)m->view_proj);
    lab05_bind_filter(app, s);
    light_set_uniforms(&state.light, 180.0f, app_camera(app)->eye, s);
    scene_draw(&state.scene, s, false);
    glBindSampler(0, 0);
    glBindSampler(1, 0);
    glActiveTexture(GL_TEXTURE0);
}

static void comparison_view(app_t *app) {
    int w, h;
    app_size(app, &w, &h);
    int pw = w / M_COUNT;
    mat4 proj, view, vp;
    cam_view(app_cam(app), view);
    cam_proj(app_cam(app), (float)pw / (float)h, proj);
    glm_mat4_mul(proj, view, vp);
    for (int i = 0; i < M_COUNT; i++) {
        glViewport(i * pw, 0, pw - 2, h);
        dbg_draw_sky(app_dbg(app));
        draw_scene(app, 0, i, vp);
    }
    glViewport(0, 0, w, h);
    for (int i = 0; i < M_COUNT; i++) dbg_text(app_dbg(app), i * pw + 10, 12, 1.5f, (vec3){1, 1, 1}, method_names[i]);
}

/* The shadow map around the picked pixel, zoomed, with the grid kernel's
 * sample positions and their comparison results. */
static void kernel_view(app_t *app) {
    par_set_t *p = app_params(app);
    int w, h;
    app_size(app, &w, &h);
    const float *pick = par_v3(p, "pick");
    img_t map = {0};
    if (!tex_read(&state.map.depth, 0, &map)) return;
    dbg_t *dbg = app_dbg(app);
    vec4 world = {pick[0], pick[1], pick[2], 1.0f}, s;
    glm_mat4_mulv(state.map.view_proj, world, s);
    for (int k = 0; k < 3; k++) s[k] = s[k] / s[3] * 0.5f + 0.5f;
    int n = par_i(p, "kernel"), size = state.map.size;
    float radius = par_f(p, "radius"), half_n = (float)(n - 1) * 0.5f, bias = par_f(p, "bias");
    /* Zoom to a window of +-span texels around the lookup. */
    float span = fmaxf(half_n * radius + 3.0f, 6.0f);
    int side = h - 70, ox = (w - side) / 2, oy = 32;
    float texel_px = (float)side / (2.0f * span);
    for (int ty = -(int)span; ty <= (int)span; ty++)
        for (int tx = -(int)span; tx <= (int)span; tx++) {
            int ix = (int)floorf(s[0] * (float)size) + tx, iy = (int)floorf(s[1] * (float)size) + ty;
            if (ix < 0 || iy < 0 || ix >= size || iy >= size) continue;
            float stored = *img_px(&map, ix, size - 1 - iy); /* img rows go down, texel rows up */
            if (fabsf(((float)ix + 0.5f - s[0] * (float)size) * texel_px) > (float)side / 2 - texel_px / 2 ||
                fabsf(((float)iy + 0.5f - s[1] * (float)size) * texel_px) > (float)side / 2 - texel_px / 2)
                continue; /* keep the window inside its square */
            /* Grey by depth relative to the picked point: blockers darker. */
            float g = fminf(fmaxf(0.7f + (stored - s[2]) * (state.map.zfar - state.map.znear) * 0.6f, 0.08f), 0.95f);
            float cx = ((float)ix + 0.5f - s[0] * (float)size) * texel_px,
                  cy = ((float)iy + 0.5f - s[1] * (float)size) * texel_px;
            dbg_fill(dbg,
                     (dbg_rect_t){ox + side / 2 + (int)(cx - texel_px / 2), oy + side / 2 - (int)(cy + texel_px / 2),
                                  (int)texel_px + 1, (int)texel_px + 1},
                     (vec4){g, g, g, 1.0f});
        }
    int lit = 0;
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++) {
            float ux = s[0] + ((float)i - half_n) * radius / (float)size,
                  uy = s[1] + ((float)j - half_n) * radius / (float)size;
            int ix = (int)floorf(ux * (float)size), iy = (int)floorf(uy * (float)size);
            bool pass = ix < 0 || iy < 0 || ix >= size || iy >= size || s[2] - bias <= *img_px(&map, ix, size - 1 - iy);
            lit += pass;
            float cx = (ux - s[0]) * (float)size * texel_px, cy = (uy - s[1]) * (float)size * texel_px;
            vec4 c = {pass ? 0.2f : 1.0f, pass ? 0.9f : 0.2f, 0.2f, 1.0f};
            dbg_fill(dbg, (dbg_rect_t){ox + side / 2 + (int)cx - 4, oy + side / 2 - (int)cy - 4, 9, 9}, c);
        }
    img_free(&map);
    char text[160];
    snprintf(text, sizeof text, "%dx%d grid: %d of %d lit = %.3f", n, n, lit, n * n, (float)lit / (float)(n * n));
    dbg_text(dbg, 20, 8, 1.5f, (vec3){1, 1, 1}, text);
    dbg_text(dbg, 20, h - 26, 1.5f, (vec3){1, 1, 1},
             "grey: stored depth (dark = near the light)   green: lit   red: blocked");
}

/* ---- lab ----------------------------------------------------------------- */

static bool init(app_t *app) {
    memset(&state, 0, sizeof state);
    if (!app_build_scene(app, &state.scene)) return false;
    lab05_poisson_disk(state.poisson);
    glGenSamplers(1, &state.nearest_sampler);
    glSamplerParameteri(state.nearest_sampler, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glSamplerParameteri(state.nearest_sampler, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glGenSamplers(1, &state.compare_sampler);
    /* Outside the map is far, i.e. lit, for both samplers. */
    const float white[4] = {1, 1, 1, 1};
    unsigned samplers[2] = {state.nearest_sampler, state.compare_sampler};
    for (int i = 0; i < 2; i++) {
        glSamplerParameteri(samplers[i], GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
        glSamplerParameteri(samplers[i], GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
        glSamplerParameterfv(samplers[i], GL_TEXTURE_BORDER_COLOR, white);
    }
    configure_compare_sampler(state.compare_sampler);
    /* One variant now: every variant compiles all of pcf.glsl, so an error
     * in any filter stops the lab at once. */
    state.scene_progs.vs = "world.vert";
    state.scene_progs.fs = "scene.frag";
    return app_variant(app, &state.scene_progs, "#define LAB05_MODE 0\n#define LAB05_METHOD 0\n") &&
           app_shader(app, &state.depth_prog, "shadow_depth.vert", "shadow_depth.frag", NULL);
}

static void frame(app_t *app) {
    par_set_t *p = app_params(app);
    depth_pass(app);
    app_bind_target(app);
    const char *view = app_view_name(app);
    int w, h;
    app_size(app, &w, &h);
    if (app_baseline_begin(app)) { /* what the ratios of --bench refer to */
        draw_scene(app, 3, M_HARD, app_camera(app)->view_proj);
        app_baseline_end(app);
    }
    app_pass_begin(app, "eye pass");
    glClearColor(0.16f, 0.18f, 0.26f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (!strcmp(view, "comparison")) {
        comparison_view(app);
    } else if (!strcmp(view, "kernel_footprint")) {
        kernel_view(app);
    } else {
        int mode = !strcmp(view, "lit_fraction") ? 1 : !strcmp(view, "lit_value") ? 2 : 0;
        if (mode == 0) dbg_draw_sky(app_dbg(app));
        draw_scene(app, mode, par_i(p, "method"), app_camera(app)->view_proj);
        if (mode == 1)
            dbg_legend(app_dbg(app), (dbg_rect_t){w - 260, h - 50, 220, 14}, DBG_CMAP_HEAT, 0.0f, 1.0f, "lit fraction");
    }
    app_pass_end(app);
}

/* --report: ms per frame per method (software rendering, as graded) beside
 * a close-up of what each gives; for the kernels, what each look-up past
 * the first costs (their frame against the hard test's). */
static void report(app_t *app, FILE *out) {
    par_set_t *p = app_params(app);
    int final = app_find_view(app, "final");
    int w, h;
    app_size(app, &w, &h);
    app_set_camera(app, "close");
    fprintf(
        out,
        "| method | settings | look-ups | ms per frame (%dx%d, llvmpipe) | ms per look-up past the first | close-up "
        "|\n|---|---|---|---|---|---|\n",
        w, h);
    double hard_ms = 0;
    for (int m = 0; m < M_COUNT; m++) {
        float v[3] = {(float)m, 0, 0};
        par_set_value(p, par_find(p, "method"), v);
        double ms = app_time_view(app, final, 15);
        if (m == M_HARD) hard_ms = ms;
        img_t img = {0};
        char path[600], settings[128] = "", lookups[32] = "1", per[32] = "";
        snprintf(path, sizeof path, "%s/method_%s.png", app_out_dir(app), app_world(app)->params[0].items[m]);
        if (app_render(app, final, &img)) img_write(&img, path);
        img_free(&img);
        int n = par_i(p, "kernel");
        if (m == M_GRID || m == M_PCSS)
            snprintf(settings, sizeof settings, "%dx%d%s", n, n, m == M_GRID ? ", spacing 1.5" : ", light 4°");
        if (m == M_POISSON) snprintf(settings, sizeof settings, "%d samples, radius 3", par_i(p, "poisson_count"));
        int taps = m == M_GRID ? n * n : m == M_POISSON ? par_i(p, "poisson_count") : 1;
        if (m == M_PCSS) snprintf(lookups, sizeof lookups, "search + %d", n * n);
        if (taps > 1) {
            snprintf(lookups, sizeof lookups, "%d", taps);
            snprintf(per, sizeof per, "%.2f", (ms - hard_ms) / (taps - 1));
        }
        fprintf(out, "| `%s` | %s | %s | %.1f | %s | ![](images/method_%s.png) |\n", app_world(app)->params[0].items[m],
                settings, lookups, ms, per, app_world(app)->params[0].items[m]);
    }
}

static void cleanup(app_t *app) {
    (void)app;
    scene_destroy(&state.scene);
    app_variants_destroy(&state.scene_progs);
    shd_destroy(&state.depth_prog);
    shadow_map_destroy(&state.map);
    glDeleteSamplers(1, &state.nearest_sampler);
    glDeleteSamplers(1, &state.compare_sampler);
}

LAB_MAIN(.init = init, .frame = frame, .cleanup = cleanup, .report = report);
