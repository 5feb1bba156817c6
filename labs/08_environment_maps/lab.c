/* Lab 08 — Environment maps: lat-long, mirror-ball and cube maps
 *
 * What it shows: light from far away depends on direction only, so a
 * picture of everything around one point — a 360° panorama (lat-long), a
 * photograph of a mirror ball, or six square faces (a cube map) — is
 * enough to light and surround a scene. Each layout is a mapping between
 * directions and image positions; the cube map's is the one GPUs do in
 * hardware: the largest component of the direction picks the face, and
 * dividing by it gives the position within the face.
 *
 * Student code: student.c (the mappings, face selection, lat-long to
 * cube) and shaders/env_map.glsl (the same in GLSL).
 *
 * Controls: 1-8 views, E next environment, G cpu/gpu conversion, T next
 * tone map, S seamless filtering, O objects, mouse orbits, H help. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lab.h"
#include "shadelab/gl.h"
#include "shadelab/log.h"

static struct {
    scene_t scene;
    shd_t objects_prog, views_prog, convert_prog, to_latlong_prog;
    env_sky_t sky;
    env_image_t env; /* as lat-long */
    tex_t latlong;   /* env on the GPU, u wrapping */
    tex_t cube;      /* built from it by the student's code */
    int env_shown, size_built, convert_built;
    unsigned prog_built; /* the conversion program the cube was built with */
} state;

const tex_t *lab08_cube(void) { return &state.cube; }

/* ---- the environment and its cube ------------------------------------------- */

static bool upload_latlong(void) {
    tex_destroy(&state.latlong);
    return env_texture(&state.latlong, &state.env);
}

/* A mirror-ball, angular or cross --env map as a lat-long one, through
 * the student's GLSL mappings (to_latlong.frag): as tall as the ball, or
 * twice a cross's face size, within what GL takes. */
static bool to_latlong(env_image_t *env) {
    tex_t source = {0}, target = {0};
    fbo_t fbo = {0};
    const img_t *in = &env->img;
    bool cross = env->layout == ENV_CROSS_H || env->layout == ENV_CROSS_V;
    GLint max = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max);
    int h = cross ? 2 * (in->width / (env->layout == ENV_CROSS_V ? 3 : 4)) : in->height;
    if (max > 0 && 2 * h > max) h = max / 2;
    bool ok = env_texture(&source, env) &&
              tex_create(&target, &(tex_desc_t){.width = 2 * h, .height = h, .format = GL_RGBA32F}) &&
              fbo_create(&fbo, &(fbo_desc_t){.color = &target});
    img_t out = {0};
    if (ok) {
        fbo_bind(&fbo);
        glDisable(GL_DEPTH_TEST);
        shd_use(&state.to_latlong_prog);
        tex_bind(&source, 0);
        shd_set_int(&state.to_latlong_prog, "u_source", 0);
        shd_set_int(&state.to_latlong_prog, "u_layout", (int)env->layout);
        mesh_draw_fullscreen();
        ok = tex_read(&target, 0, &out);
    }
    env_image_t ll = {0};
    ok = ok && env_from_image(&ll, &out, ENV_LATLONG, "the map as lat-long", 0);
    if (ok) {
        env_free(env);
        *env = ll;
    }
    img_free(&out);
    fbo_destroy(&fbo);
    tex_destroy(&target);
    tex_destroy(&source);
    return ok;
}

/* Loads the environment the parameters and --env name; on failure the one
 * shown stays. */
static bool load_env(app_t *app) {
    state.env_shown = par_i(app_params(app), "env"); /* tried once, whether or not it loads */
    env_image_t next;
    if (!lab08_load_env(app, &next)) return false;
    if (next.layout != ENV_LATLONG && !to_latlong(&next)) {
        env_free(&next);
        return false;
    }
    env_free(&state.env);
    state.env = next;
    state.size_built = 0; /* the cube follows */
    return upload_latlong();
}

/* The cube map of the chosen size from the lat-long map: by the student's
 * latlong_to_cube() (faces grey until it fills them), or on the GPU by
 * env_convert.frag with the student's env_map.glsl. */
static bool build_cube(app_t *app) {
    int size = lab08_face_size(app), convert = par_i(app_params(app), "convert");
    tex_destroy(&state.cube);
    bool ok;
    if (convert == CONVERT_CPU) {
        img_t faces[6] = {{0}};
        ok = true;
        for (int f = 0; f < 6 && ok; f++) {
            ok = img_alloc(&faces[f], size, size, 3);
            for (int i = 0; ok && i < size * size * 3; i++) faces[f].data[i] = 0.18f;
        }
        if (ok) latlong_to_cube(&state.env.img, size, faces);
        ok = ok && env_cube_upload(&state.cube, faces);
        for (int f = 0; f < 6; f++) img_free(&faces[f]);
    } else {
        ok = env_convert_cube(&state.latlong, ENV_LATLONG, &state.convert_prog, size, &state.cube);
    }
    state.size_built = size, state.convert_built = convert, state.prog_built = state.convert_prog.id;
    return ok;
}

/* ---- views ---------------------------------------------------------------------- */

static void set_display(app_t *app, const shd_t *s) {
    par_set_t *p = app_params(app);
    env_display_uniforms(s, par_f(p, "exposure"), (env_tonemap_t)par_i(p, "tonemap"));
}

/* The matte objects, depth-tested (also --bench's baseline). */
static void draw_objects(app_t *app) {
    glEnable(GL_DEPTH_TEST);
    shd_use(&state.objects_prog);
    shd_set_mat4(&state.objects_prog, "u_view_proj", (const float *)app_camera(app)->view_proj);
    set_display(app, &state.objects_prog);
    scene_draw(&state.scene, &state.objects_prog, false);
}

static void draw_final(app_t *app) {
    par_set_t *p = app_params(app);
    const app_camera_t *cam = app_camera(app);
    if (par_b(p, "objects")) draw_objects(app);
    env_sky_draw(&state.sky, &(env_sky_draw_t){.cube = &state.cube,
                                               .inv_view_proj = (const float *)cam->inv_view_proj,
                                               .exposure = par_f(p, "exposure"),
                                               .tonemap = (env_tonemap_t)par_i(p, "tonemap"),
                                               .lod = par_f(p, "lod"),
                                               .seams = !par_b(p, "seamless")});
}

/* The camera's view outlined on the lat-long map: directions along the
 * screen's border, mapped by the student's dir_to_latlong(). */
static void frustum_outline(app_t *app, int w, int h) {
    const app_camera_t *cam = app_camera(app);
    dbg_t *dbg = app_dbg(app);
    /* The map's letterbox in pixels, as views.frag places it. */
    float bw = (float)w / (float)h > 2.0f ? 2.0f * (float)h : (float)w, bh = bw / 2.0f;
    float x0 = 0.5f * ((float)w - bw), y0 = 0.5f * ((float)h - bh);
    mat4 ortho;
    glm_ortho(0.0f, (float)w, (float)h, 0.0f, -1.0f, 1.0f, ortho); /* pixels, y down */
    vec2 prev = {0};
    for (int i = 0; i <= 256; i++) {
        /* Around the border of NDC: four sides of 64 steps. */
        float t = (float)(i % 64) / 64.0f, x, y;
        int side = (i / 64) % 4;
        x = side == 0 ? -1 + 2 * t : side == 1 ? 1 : side == 2 ? 1 - 2 * t : -1;
        y = side == 0 ? -1 : side == 1 ? -1 + 2 * t : side == 2 ? 1 : 1 - 2 * t;
        vec4 a = {x, y, -1, 1}, b = {x, y, 0, 1};
        glm_mat4_mulv((vec4 *)cam->inv_view_proj, a, a);
        glm_mat4_mulv((vec4 *)cam->inv_view_proj, b, b);
        vec3 d = {b[0] / b[3] - a[0] / a[3], b[1] / b[3] - a[1] / a[3], b[2] / b[3] - a[2] / a[3]};
        glm_vec3_normalize(d);
        vec2 uv;
        dir_to_latlong(d, uv);
        vec2 px = {x0 + uv[0] * bw, y0 + uv[1] * bh};
        if (i > 0 && fabsf(px[0] - prev[0]) < 0.5f * bw) /* not across the u = 0 / 1 seam */
            dbg_line(dbg, (vec3){prev[0], prev[1], 0}, (vec3){px[0], px[1], 0}, (vec3){1.0f, 0.9f, 0.2f});
        glm_vec2_copy(px, prev);
    }
    dbg_flush_lines(dbg, ortho, false);
}

static void cross_labels(app_t *app, int w, int h) {
    static const char *const names[6] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};
    static const int cells[6][2] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {3, 1}, {1, 1}};
    float bw = (float)w / (float)h > 4.0f / 3.0f ? (float)h * 4.0f / 3.0f : (float)w, cell = bw / 4.0f;
    float x0 = 0.5f * ((float)w - bw), y0 = 0.5f * ((float)h - 3.0f * cell);
    for (int f = 0; f < 6; f++)
        dbg_text(app_dbg(app), (int)(x0 + (float)cells[f][0] * cell) + 6, (int)(y0 + (float)cells[f][1] * cell) + 6,
                 1.5f, (vec3){1, 1, 1}, names[f]);
}

/* The face names at the centres of the faces in view (face_id). */
static void face_labels(app_t *app, int w, int h) {
    static const char *const names[6] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};
    const app_camera_t *cam = app_camera(app);
    for (int f = 0; f < 6; f++) {
        vec4 p = {0, 0, 0, 0}; /* the axis as a point at infinity, seen from the eye */
        p[f / 2] = f % 2 ? -1.0f : 1.0f;
        glm_mat4_mulv((vec4 *)cam->view_proj, p, p);
        if (p[3] <= 0) continue;
        float x = (p[0] / p[3] * 0.5f + 0.5f) * (float)w, y = (0.5f - p[1] / p[3] * 0.5f) * (float)h;
        if (x < 10 || y < 10 || x > (float)w - 30 || y > (float)h - 20) continue;
        dbg_text(app_dbg(app), (int)x - 10, (int)y - 8, 2.0f, (vec3){1, 1, 1}, names[f]);
    }
}

static void draw_view(app_t *app, int mode, int w, int h) {
    par_set_t *p = app_params(app);
    const shd_t *s = &state.views_prog;
    glDisable(GL_DEPTH_TEST);
    shd_use(s);
    tex_bind(&state.cube, 0);
    tex_bind(&state.latlong, 1);
    shd_set_int(s, "u_cube", 0);
    shd_set_int(s, "u_latlong", 1);
    shd_set_int(s, "u_mode", mode);
    shd_set_mat4(s, "u_inv_view_proj", (const float *)app_camera(app)->inv_view_proj);
    shd_set_float(s, "u_lod", par_f(p, "lod"));
    shd_set_float(s, "u_gain", par_f(p, "gain"));
    shd_set_vec2(s, "u_size", (float[2]){(float)w, (float)h});
    set_display(app, s);
    if (par_b(p, "seamless")) glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    mesh_draw_fullscreen();
    glDisable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    glActiveTexture(GL_TEXTURE0);
}

/* The same map in the three layouts: the panorama above, the mirror ball
 * and the unfolded cube below, each through the student's code. */
static void draw_layouts(app_t *app, int w, int h) {
    int top = h / 2, bottom = h - top;
    const struct {
        int mode, x, y, w, h;
        const char *label;
    } panels[3] = {{4, 0, bottom, w, top, "lat-long"},
                   {5, 0, 0, w / 2, bottom, "mirror ball"},
                   {1, w / 2, 0, w - w / 2, bottom, "cube map, unfolded"}};
    for (int i = 0; i < 3; i++) {
        glViewport(panels[i].x, panels[i].y, panels[i].w, panels[i].h);
        draw_view(app, panels[i].mode, panels[i].w, panels[i].h);
    }
    glViewport(0, 0, w, h);
    for (int i = 0; i < 3; i++)
        dbg_text(app_dbg(app), panels[i].x + 8, h - panels[i].y - panels[i].h + 8, 1.5f, (vec3){1, 1, 1},
                 panels[i].label);
}

/* The view's number: final, then the views of views.frag, then layouts. */
static int mode_of(const char *view) {
    static const char *const modes[] = {"final",   "cube_cross",  "face_id",    "direction",
                                        "latlong", "mirror_ball", "difference", "layouts"};
    for (int i = 0; i < 8; i++)
        if (!strcmp(view, modes[i])) return i;
    return 0;
}

/* ---- lab ------------------------------------------------------------------------- */

static bool init(app_t *app) {
    memset(&state, 0, sizeof state);
    if (!app_build_scene(app, &state.scene)) return false;
    bool ok = app_shader(app, &state.objects_prog, "world.vert", "objects.frag", NULL) &&
              app_shader(app, &state.views_prog, "fullscreen.vert", "views.frag", NULL) &&
              app_shader(app, &state.convert_prog, "fullscreen.vert", "env_convert.frag", NULL) &&
              app_shader(app, &state.to_latlong_prog, "fullscreen.vert", "to_latlong.frag", NULL) &&
              app_shader(app, &state.sky.prog, "env_sky.vert", "env_sky.frag", NULL);
    return ok && load_env(app) && build_cube(app);
}

static void frame(app_t *app) {
    par_set_t *p = app_params(app);
    if (!app_env_path(app) && par_i(p, "env") != state.env_shown && !load_env(app))
        log_error("the environment could not be loaded; the last one stays");
    /* A hot-reloaded env_map.glsl (a new program) rebuilds the GPU cube. */
    bool reloaded = state.convert_built == CONVERT_GPU && state.convert_prog.id != state.prog_built;
    /* --bench times the conversion every frame (at the chosen convert and
     * face_size, e.g. --set face_size=512 --set convert=gpu). */
    bool due = lab08_face_size(app) != state.size_built || par_i(p, "convert") != state.convert_built || reloaded;
    if (due || app_benching(app)) {
        if (due)
            app_pass_begin(app, "lat-long to cube");
        else /* only to time it: not part of the frame a student sees */
            app_extra_pass_begin(app, "lat-long to cube");
        build_cube(app);
        app_pass_end(app);
    }
    app_bind_target(app);
    int w, h;
    app_size(app, &w, &h);
    const char *view = app_view_name(app);
    if (app_baseline_begin(app)) { /* what the ratios of --bench refer to: the objects alone */
        draw_objects(app);
        app_baseline_end(app);
    }
    app_pass_begin(app, mode_of(view) == 0 ? "sky box and objects" : "debug view");
    glClearColor(0.12f, 0.13f, 0.16f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    int mode = mode_of(view);
    if (mode == 0)
        draw_final(app);
    else if (mode == 7)
        draw_layouts(app, w, h);
    else
        draw_view(app, mode, w, h);
    if (mode == 1) cross_labels(app, w, h);
    if (mode == 2) face_labels(app, w, h);
    if (mode == 4) frustum_outline(app, w, h);
    if (mode == 6)
        dbg_legend(app_dbg(app), (dbg_rect_t){w - 260, h - 50, 220, 14}, DBG_CMAP_HEAT, 0.0f, 1.0f / par_f(p, "gain"),
                   "relative difference");
    app_pass_end(app);
}

/* --report: the conversion's cost, CPU against GPU, at each face size
 * (the second of two builds). */
static void report(app_t *app, FILE *out) {
    par_set_t *p = app_params(app);
    fprintf(out, "| face size | latlong_to_cube() (C) ms | env_map.glsl on the GPU ms |\n|---|---|---|\n");
    for (int s = 0; s < 4; s++) {
        double ms[2];
        for (int c = 0; c < 2; c++) {
            par_set_string(p, c ? "convert=gpu" : "convert=cpu");
            char set[32];
            snprintf(set, sizeof set, "face_size=%d", 64 << s);
            par_set_string(p, set);
            build_cube(app); /* once untimed: the first use of a program costs its compilation */
            glFinish();
            double t0 = app_clock_seconds();
            build_cube(app);
            glFinish();
            ms[c] = 1000.0 * (app_clock_seconds() - t0);
        }
        fprintf(out, "| %d | %.1f | %.1f |\n", 64 << s, ms[0], ms[1]);
    }
}

static void cleanup(app_t *app) {
    (void)app;
    scene_destroy(&state.scene);
    shd_destroy(&state.objects_prog);
    shd_destroy(&state.views_prog);
    shd_destroy(&state.convert_prog);
    shd_destroy(&state.to_latlong_prog);
    env_sky_destroy(&state.sky);
    tex_destroy(&state.latlong);
    tex_destroy(&state.cube);
    env_free(&state.env);
}

LAB_MAIN(.init = init, .frame = frame, .cleanup = cleanup, .report = report);
