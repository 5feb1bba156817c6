/* Lab 03 — Cube shadow maps for point lights
 *
 * What it shows: a point light shines in every direction, so one shadow
 * map's field of view cannot hold it. Six maps arranged as a cube can: one
 * depth pass per face, each a 90° frustum along ±X, ±Y, ±Z. The lighting
 * pass looks the cube up by the light-to-fragment vector and compares
 * distances.
 *
 * Student code: cube_face_view() / cube_face_proj() in student.c, and
 * stored_distance() / cube_shadow_lit() in shaders/cube_shadow.glsl.
 *
 * Controls: 1-5 views, A animate the light, mouse orbits, H help. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lab.h"
#include "shadelab/gl.h"
#include "shadelab/tex.h"

static const par_def_t params[] = {
    {"cube_size", PAR_ENUM, .def = 2, .items = {"256", "512", "1024", "2048"},
     .help = "texels per side of each cube face"},
    {"light_position", PAR_VEC3, .def3 = {0.3f, 2.0f, 0.4f}, .min = -3.8f, .max = 3.8f,
     .help = "the point light in world units (the room spans -4..4 in x and z, 0..4 in y)"},
    {"animate", PAR_BOOL, .def = 0, .key = 'A', .help = "move the light around the room"},
    {"near", PAR_FLOAT, .def = 0.05f, .min = 0.01f, .max = 1.0f, .help = "near distance of the six frusta"},
    {"far", PAR_FLOAT, .def = 20.0f, .min = 5.0f, .max = 50.0f,
     .help = "far distance of the frusta; stored distances are divided by it"},
    {"bias", PAR_FLOAT, .def = 0.05f, .min = 0.0f, .max = 0.5f,
     .help = "distance offset in the comparison (world units)"},
};

static const dbg_view_def_t views[] = {
    {"final", "the room lit by the point light, with shadows"},
    {"cube_faces", "the six faces unfolded as a cross: stored distance / far as heat"},
    {"face_id", "which cube face each fragment's lookup hits (+X red, +Y green, +Z blue; dark: minus)"},
    {"distance", "the stored distance along the light-to-fragment vector (heat, 0..10 units)"},
    {"shadow_mask", "1 = lit, 0 = in shadow: what the grader checks"},
};

/* Inside the room; looking along each axis, and a corner overview. */
static const cam_preset_t presets[] = {
    {"overview", "from high in a corner", {0.0f, 1.2f, 0.0f}, 35.0f, 25.0f, 5.0f, 70.0f},
    {"look_px", "towards the +X wall", {3.5f, 1.5f, 0.0f}, -90.0f, 0.0f, 4.5f, 70.0f},
    {"look_nx", "towards the -X wall", {-3.5f, 1.5f, 0.0f}, 90.0f, 0.0f, 4.5f, 70.0f},
    {"look_py", "up at the ceiling", {0.3f, 3.9f, 0.4f}, 225.0f, -60.0f, 3.0f, 80.0f},
    {"look_ny", "down at the floor", {0.0f, 0.0f, 0.2f}, 0.0f, 80.0f, 3.4f, 80.0f},
    {"look_pz", "towards the +Z wall", {0.0f, 1.5f, 3.5f}, 180.0f, 0.0f, 4.5f, 70.0f},
    {"look_nz", "towards the -Z wall", {0.0f, 1.5f, -3.5f}, 0.0f, 0.0f, 4.5f, 70.0f},
};

static const char *face_names[6] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};

/* Distances shown by the heat maps: 0 .. 10 world units (the room's size). */
#define SHOWN_RANGE 10.0f

static struct {
    scene_t scene;
    shd_t scene_prog, depth_prog, bulb_prog;
    tex_t cube;
    fbo_t fbo;
    int size;
    mesh_gpu_t bulb;
    vec3 light;
} state;

/* ---- scene --------------------------------------------------------------- */

static void add(const char *name, mesh_cpu_t *m, vec3 pos, float yaw, float tilt, vec3 color) {
    mat4 t;
    glm_translate_make(t, pos);
    glm_rotate_y(t, glm_rad(yaw), t);
    glm_rotate_x(t, glm_rad(tilt), t);
    scene_add(&state.scene, name, m, t, color, true);
}

static void build_scene(void) {
    mesh_cpu_t m;
    /* The room: a box seen from inside. */
    mesh_box(&m, &(mesh_box_desc_t){.size = {8.0f, 4.0f, 8.0f}});
    mesh_flip(&m);
    add("room", &m, (vec3){0, 2.0f, 0}, 0, 0, (vec3){0.78f, 0.76f, 0.72f});
    /* Casters on every side of the default light at (0.3, 2, 0.4). */
    mesh_box(&m, &(mesh_box_desc_t){.size = {1.2f, 0.8f, 1.2f}});
    /* Off the light's axis: a face turned by 180° must show in the tests. */
    add("table", &m, (vec3){0.9f, 0.4f, 0.1f}, 20, 0, (vec3){0.55f, 0.38f, 0.25f}); /* below */
    mesh_sphere(&m, &(mesh_sphere_desc_t){.radius = 0.35f, .slices = 64, .stacks = 32});
    add("lamp", &m, (vec3){-0.2f, 3.2f, 1.0f}, 0, 0, (vec3){0.85f, 0.80f, 0.40f}); /* above */
    mesh_cylinder(&m, &(mesh_cylinder_desc_t){.radius = 0.25f, .height = 3.0f});
    add("pillar", &m, (vec3){2.0f, 1.5f, 0.4f}, 0, 0, (vec3){0.55f, 0.70f, 0.45f}); /* +x */
    mesh_torus(&m, &(mesh_torus_desc_t){.ring_radius = 0.5f, .tube_radius = 0.15f});
    add("ring", &m, (vec3){-1.4f, 2.1f, 0.4f}, 0, 90, (vec3){0.65f, 0.45f, 0.75f}); /* -x */
    mesh_box(&m, &(mesh_box_desc_t){.size = {0.8f, 0.8f, 0.3f}});
    add("panel", &m, (vec3){0.3f, 2.2f, 2.0f}, 10, 0, (vec3){0.35f, 0.55f, 0.75f}); /* +z */
    mesh_sphere(&m, &(mesh_sphere_desc_t){.radius = 0.5f, .slices = 64, .stacks = 32});
    add("ball", &m, (vec3){0.0f, 1.6f, -1.5f}, 0, 0, (vec3){0.80f, 0.35f, 0.25f}); /* -z */
}

void lab03_light_position(const app_t *app, vec3 out) {
    const par_set_t *p = app_params((app_t *)app);
    glm_vec3_copy((float *)par_v3(p, "light_position"), out);
    if (par_b(p, "animate")) {
        float t = (float)app_time(app) * 0.6f;
        out[0] += 1.2f * cosf(t);
        out[2] += 1.2f * sinf(t);
        out[1] += 0.5f * sinf(1.7f * t);
    }
}

/* ---- passes ------------------------------------------------------------- */

static bool ensure_cube(int size) {
    if (state.size == size) return true;
    fbo_destroy(&state.fbo);
    tex_destroy(&state.cube);
    state.size = size;
    return tex_create(&state.cube, &(tex_desc_t){.kind = TEX_CUBE_DEPTH, .width = size, .nearest = true}) &&
           fbo_create(&state.fbo, &(fbo_desc_t){.depth = &state.cube, .face = 0});
}

static void set_light_uniforms(const shd_t *s, const par_set_t *p) {
    shd_set_vec3(s, "u_light_pos", state.light);
    shd_set_float(s, "u_far", par_f(p, "far"));
    shd_set_float(s, "u_bias", par_f(p, "bias"));
}

/* Six depth passes, one per face, with the student's matrices. */
static void cube_pass(app_t *app) {
    par_set_t *p = app_params(app);
    lab03_light_position(app, state.light);
    ensure_cube(256 << par_i(p, "cube_size"));
    mat4 proj;
    cube_face_proj(par_f(p, "near"), par_f(p, "far"), proj);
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
    const shd_t *s = &state.scene_prog;
    glEnable(GL_DEPTH_TEST);
    shd_use(s);
    shd_set_int(s, "u_mode", mode);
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
    build_scene();
    app_set_scene(app, &state.scene);
    mesh_cpu_t bulb;
    if (!mesh_sphere(&bulb, NULL) || !mesh_upload(&state.bulb, &bulb)) return false;
    mesh_free(&bulb);
    /* Filter across face edges as one surface. */
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    return app_shader(app, &state.scene_prog, "world.vert", "scene.frag", NULL) &&
           app_shader(app, &state.depth_prog, "world.vert", "cube_depth.frag", NULL) &&
           app_shader(app, &state.bulb_prog, "world.vert", "bulb.frag", NULL) &&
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
    shd_destroy(&state.scene_prog);
    shd_destroy(&state.depth_prog);
    shd_destroy(&state.bulb_prog);
    mesh_gpu_free(&state.bulb);
    fbo_destroy(&state.fbo);
    tex_destroy(&state.cube);
}

LAB_MAIN(.name = "03_cube_shadow_maps", .title = "Lab 03 - Cube shadow maps",
         .summary = "Omnidirectional shadows from a point light: six shadow maps arranged as a cube.", .params = params,
         .param_count = LAB_COUNT(params), .views = views, .view_count = LAB_COUNT(views), .presets = presets,
         .preset_count = LAB_COUNT(presets), .init = init, .frame = frame, .cleanup = cleanup);
