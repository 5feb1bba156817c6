/* Lab 03 — Cube shadow maps for point lights
 *
 * What it shows: a point light shines in every direction, so one shadow
 * map's field of view cannot hold it. Six maps arranged as a cube can: one
 * depth pass per face, each a 90° frustum along ±X, ±Y, ±Z. The lighting
 * pass looks the cube up by the light-to-fragment vector and compares
 * distances.
 *
 * Student code: cube_face_view() / cube_face_proj() in student.c, and
 * stored_distance() / cube_shadow_lit() in shaders/cube_shadow.glsl; going
 * further, shaders/cube_layers.geom renders the six faces in one pass
 * (passes = layered).
 *
 * Controls: 1-5 views, A animate the light, L six passes / one layered pass,
 * mouse orbits, H help. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lab.h"
#include "shadelab/gl.h"
#include "shadelab/log.h"
#include "shadelab/tex.h"

static const char *face_names[6] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};

/* Distances shown by the heat maps: 0 .. 10 world units (the room's size). */
#define SHOWN_RANGE 10.0f

static struct {
    scene_t scene;
    app_variants_t scene_progs; /* scene.frag per view (LAB03_MODE) */
    shd_t depth_prog, bulb_prog;
    shd_t layered_prog; /* cube_layers.vert + the student's cube_layers.geom + cube_depth.frag */
    tex_t cube;
    fbo_t fbo;         /* one face at a time (six passes) */
    fbo_t layered_fbo; /* the whole cube, a layer per face (one pass) */
    int size;
    mesh_gpu_t bulb;
    vec3 light;
} state;

const tex_t *lab03_cube_map(void) { return &state.cube; }

/* ---- passes ------------------------------------------------------------- */

static bool ensure_cube(int size) {
    if (state.size == size) return true;
    fbo_destroy(&state.fbo);
    fbo_destroy(&state.layered_fbo);
    tex_destroy(&state.cube);
    state.size = size;
    if (!tex_create(&state.cube, &(tex_desc_t){.kind = TEX_CUBE_DEPTH, .width = size, .nearest = true}) ||
        !fbo_create(&state.fbo, &(fbo_desc_t){.depth = &state.cube, .face = 0}) ||
        !fbo_create(&state.layered_fbo, &(fbo_desc_t){.depth = &state.cube, .face = 0}))
        return false;
    /* The whole cube as a layered attachment: gl_Layer picks the face. */
    glBindFramebuffer(GL_FRAMEBUFFER, state.layered_fbo.id);
    glFramebufferTexture(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, state.cube.id, 0);
    GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        log_error("the layered cube framebuffer is incomplete (status 0x%04x)", status);
        return false;
    }
    return true;
}

static void set_light_uniforms(const shd_t *s, const par_set_t *p) {
    shd_set_vec3(s, "u_light_pos", state.light);
    shd_set_float(s, "u_far", par_f(p, "far"));
    shd_set_float(s, "u_bias", par_f(p, "bias"));
}

/* One pass for the whole cube: the student's geometry shader sends each
 * triangle to every face (gl_Layer) with that face's matrix, built here from
 * the student's cube_face_view() / cube_face_proj() as the six passes do. */
static void layered_pass(app_t *app, const mat4 proj) {
    mat4 vp[6];
    for (int f = 0; f < 6; f++) {
        mat4 view;
        cube_face_view(f, state.light, view);
        glm_mat4_mul((vec4 *)proj, view, vp[f]);
    }
    app_pass_begin(app, "cube depth (1 layered pass)");
    shd_use(&state.layered_prog);
    set_light_uniforms(&state.layered_prog, app_params(app));
    glUniformMatrix4fv(glGetUniformLocation(state.layered_prog.id, "u_face_view_proj"), 6, GL_FALSE, &vp[0][0][0]);
    glEnable(GL_DEPTH_TEST);
    fbo_bind(&state.layered_fbo);
    glClear(GL_DEPTH_BUFFER_BIT); /* every layer */
    scene_draw(&state.scene, &state.layered_prog, true);
    app_pass_end(app);
}

/* Six depth passes, one per face, with the student's matrices (or one
 * layered pass, passes = layered). */
static void cube_pass(app_t *app) {
    par_set_t *p = app_params(app);
    lab03_light_position(app, state.light);
    ensure_cube(256 << par_i(p, "cube_size"));
    mat4 proj;
    cube_face_proj(par_f(p, "near"), par_f(p, "far"), proj);
    if (par_i(p, "passes") == 1) {
        layered_pass(app, proj);
        return;
    }
    app_pass_begin(app, "cube depth (6 faces)");
    shd_use(&state.depth_prog);
    set_light_uniforms(&state.depth_prog, p);
    glEnable(GL_DEPTH_TEST);
    for (int f = 0; f < 6; f++) {
        mat4 view, vp;
        cube_face_view(f, state.light, view);
        glm_mat4_mul(proj, view, vp);
        fbo_attach(&state.fbo, &(fbo_desc_t){.depth = &state.cube, .face = f});
        fbo_bind(&state.fbo);
        glClear(GL_DEPTH_BUFFER_BIT);
        shd_set_mat4(&state.depth_prog, "u_view_proj", (float *)vp);
        scene_draw(&state.scene, &state.depth_prog, true);
    }
    app_pass_end(app);
}

static void draw_scene(app_t *app, int mode) {
    const app_camera_t *cam = app_camera(app);
    const shd_t *s = app_variant(app, &state.scene_progs, "#define LAB03_MODE %d\n", mode);
    if (!s) return;
    glEnable(GL_DEPTH_TEST);
    shd_use(s);
    shd_set_mat4(s, "u_view_proj", (const float *)cam->view_proj);
    shd_set_vec3(s, "u_eye", cam->eye);
    set_light_uniforms(s, app_params(app));
    tex_bind(&state.cube, 0);
    shd_set_int(s, "u_cube_map", 0);
    shd_set_float(s, "u_shown_range", SHOWN_RANGE);
    scene_draw(&state.scene, s, false);
    if (mode == 0) { /* the bulb itself */
        mat4 m;
        glm_translate_make(m, state.light);
        glm_scale_uni(m, 0.08f);
        shd_use(&state.bulb_prog);
        shd_set_mat4(&state.bulb_prog, "u_view_proj", (const float *)cam->view_proj);
        shd_set_mat4(&state.bulb_prog, "u_model", (float *)m);
        shd_set_mat4(&state.bulb_prog, "u_normal_matrix", (float *)m);
        mesh_draw(&state.bulb);
    }
}

/* The faces unfolded:      +Y
 *                      -X  +Z  +X  -Z
 *                          -Y          */
static void cube_faces_view(app_t *app) {
    float far = par_f(app_params(app), "far");
    int w, h;
    app_size(app, &w, &h);
    int cell = w / 4 < h / 3 ? w / 4 : h / 3, ox = (w - 4 * cell) / 2, oy = (h - 3 * cell) / 2;
    static const int layout[6][2] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}}; /* column, row per face */
    dbg_t *dbg = app_dbg(app);
    for (int f = 0; f < 6; f++) {
        dbg_rect_t r = {ox + layout[f][0] * cell + 1, oy + layout[f][1] * cell + 1, cell - 2, cell - 2};
        dbg_draw_texture(dbg, &state.cube,
                         &(dbg_tex_view_t){.mode = DBG_TEX_HEAT, .face = f, .rect = r, .max = SHOWN_RANGE / far});
        dbg_text(dbg, r.x + 8, r.y + 8, 2.0f, (vec3){1, 1, 1}, face_names[f]);
    }
    if (par_i(app_params(app), "passes") == 1)
        dbg_text(dbg, 20, h - 40, 2.0f, (vec3){1, 1, 1}, "one layered pass (cube_layers.geom)");
    dbg_legend(dbg, (dbg_rect_t){w - 260, h - 50, 220, 14}, DBG_CMAP_HEAT, 0.0f, SHOWN_RANGE, "distance to the light");
}

static void face_legend(app_t *app) {
    int w, h;
    app_size(app, &w, &h);
    static const float colors[6][3] = {{0.90f, 0.25f, 0.20f}, {0.45f, 0.12f, 0.10f}, {0.30f, 0.80f, 0.30f},
                                       {0.12f, 0.38f, 0.14f}, {0.25f, 0.45f, 0.95f}, {0.12f, 0.20f, 0.45f}};
    for (int f = 0; f < 6; f++) {
        dbg_rect_t r = {20 + f * 70, h - 34, 16, 16};
        dbg_fill(app_dbg(app), r, (vec4){colors[f][0], colors[f][1], colors[f][2], 1.0f});
        dbg_text(app_dbg(app), r.x + 22, r.y + 2, 1.5f, (vec3){1, 1, 1}, face_names[f]);
    }
}

/* ---- lab ----------------------------------------------------------------- */

static bool init(app_t *app) {
    memset(&state, 0, sizeof state);
    if (!app_build_scene(app, &state.scene)) return false;
    mesh_cpu_t bulb;
    if (!mesh_sphere(&bulb, NULL) || !mesh_upload(&state.bulb, &bulb)) return false;
    mesh_free(&bulb);
    /* Filter across face edges as one surface. */
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    state.scene_progs.vs = "world.vert";
    state.scene_progs.fs = "scene.frag";
    return app_variant(app, &state.scene_progs, "#define LAB03_MODE 0\n") &&
           app_shader(app, &state.depth_prog, "world.vert", "cube_depth.frag", NULL) &&
           app_shader(app, &state.bulb_prog, "world.vert", "bulb.frag", NULL) &&
           app_shader_gs(app, &state.layered_prog, "cube_layers.vert", "cube_layers.geom", "cube_depth.frag", NULL) &&
           ensure_cube(256 << par_i(app_params(app), "cube_size"));
}

static void frame(app_t *app) {
    cube_pass(app);
    app_bind_target(app);
    const char *view = app_view_name(app);
    if (app_baseline_begin(app)) { /* what the ratios of --bench refer to */
        draw_scene(app, 4);
        app_baseline_end(app);
    }
    app_pass_begin(app, "eye pass");
    glClearColor(0.16f, 0.18f, 0.26f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (!strcmp(view, "cube_faces")) {
        cube_faces_view(app);
    } else {
        int mode = !strcmp(view, "shadow_mask") ? 1 : !strcmp(view, "face_id") ? 2 : !strcmp(view, "distance") ? 3 : 0;
        draw_scene(app, mode);
        if (mode == 2) face_legend(app);
        if (mode == 3) {
            int w, h;
            app_size(app, &w, &h);
            dbg_legend(app_dbg(app), (dbg_rect_t){w - 260, h - 50, 220, 14}, DBG_CMAP_HEAT, 0.0f, SHOWN_RANGE,
                       "stored distance");
        }
    }
    app_pass_end(app);
}

static void cleanup(app_t *app) {
    (void)app;
    scene_destroy(&state.scene);
    app_variants_destroy(&state.scene_progs);
    shd_destroy(&state.depth_prog);
    shd_destroy(&state.bulb_prog);
    shd_destroy(&state.layered_prog);
    mesh_gpu_free(&state.bulb);
    fbo_destroy(&state.fbo);
    fbo_destroy(&state.layered_fbo);
    tex_destroy(&state.cube);
}

LAB_MAIN(.init = init, .frame = frame, .cleanup = cleanup);
