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
 * H help. Parameters: see `params` below or --list. */
#include <math.h>
#include <string.h>

#include "lab.h"
#include "shadelab/gl.h"
#include "shadelab/shadow.h"

static const par_def_t params[] = {
    {"shadow_map_size", PAR_ENUM, .def = 2, .items = {"512", "1024", "2048", "4096"},
     .help = "shadow-map resolution in texels per side"},
    {"bias", PAR_FLOAT, .def = 0.004f, .min = 0.0f, .max = 0.05f,
     .help = "constant depth offset added to the stored depth in the comparison (depth units, [0,1])"},
    {"light_type", PAR_ENUM, .def = 0, .items = {"directional", "spot"}, .key = 'L',
     .help = "directional (sun, orthographic map) or spot (perspective map)"},
    {"light_azimuth", PAR_FLOAT, .def = 300.0f, .min = 0.0f, .max = 360.0f,
     .help = "directional light: compass angle of the light in degrees"},
    {"light_elevation", PAR_FLOAT, .def = 40.0f, .min = 5.0f, .max = 90.0f,
     .help = "directional light: height above the horizon in degrees"},
    {"spot_position", PAR_VEC3, .def3 = {3.5f, 6.0f, 3.0f}, .min = -10.0f, .max = 10.0f,
     .help = "spot light: position in world units (it aims at the scene's centre)"},
    {"spot_angle", PAR_FLOAT, .def = 70.0f, .min = 10.0f, .max = 150.0f,
     .help = "spot light: full cone angle in degrees (illumination only)"},
    {"casters", PAR_BOOL, .def = 1, .key = 'K', .help = "show the shadow casters (off: only the ground)"},
};

static const dbg_view_def_t views[] = {
    {"final", "the lit scene with shadows"},
    {"shadow_map", "depth seen from the light, linearised (near = dark)"},
    {"light_view", "the scene through the light's camera"},
    {"shadow_mask", "1 = lit, 0 = in shadow: what the grader checks"},
    {"depth_difference", "fragment depth - stored depth in light space (red: behind an occluder)"},
    {"light_frustum", "the eye view with the light's frustum drawn in"},
};

static const cam_preset_t presets[] = {
    {"overview", "the whole scene from above and aside", {0.0f, 0.4f, 0.0f}, 30.0f, 30.0f, 8.5f},
    {"low", "low and across the ground: long shadows on the receivers", {0.3f, 0.4f, 0.0f}, 130.0f, 12.0f, 7.5f},
    {"top", "straight down from above", {0.0f, 0.0f, 0.0f}, 0.0f, 80.0f, 9.5f},
    {"contact", "close to where casters touch the ground", {-0.6f, 0.3f, -0.6f}, 75.0f, 24.0f, 4.5f},
};

static struct {
    scene_t scene;
    shd_t scene_prog, depth_prog;
    shadow_map_t map;
    light_t light;
} state;

/* ---- scene ------------------------------------------------------------- */

static void add(scene_t *scene, const char *name, mesh_cpu_t *mesh, vec3 pos, float yaw_deg, vec3 color, bool caster) {
    mat4 m;
    glm_translate_make(m, pos);
    glm_rotate_y(m, glm_rad(yaw_deg), m);
    scene_add(scene, name, mesh, m, color, caster);
}

/* --model: a glTF model stands on the ground in front of the box, scaled to
 * 1.2 units high. */
static bool add_model(scene_t *scene, const char *path) {
    mesh_cpu_t m;
    if (!mesh_load_gltf(&m, path)) return false;
    mesh_bounds_t b = mesh_bounds(&m);
    float height = b.max[1] - b.min[1], s = height > 1e-6f ? 1.2f / height : 1.0f;
    mat4 t;
    glm_translate_make(t, (vec3){-0.6f, 0.0f, 0.9f});
    glm_scale_uni(t, s);
    glm_translate(t, (vec3){-0.5f * (b.min[0] + b.max[0]), -b.min[1], -0.5f * (b.min[2] + b.max[2])});
    return scene_add(scene, "model", &m, t, (vec3){0.80f, 0.80f, 0.78f}, true) != NULL;
}

bool lab01_build_scene(scene_t *scene, const char *model) {
    mesh_cpu_t m;
    mesh_plane(&m, &(mesh_plane_desc_t){.size = {8.0f, 8.0f}, .segments = 8});
    /* The ground is drawn into the shadow map too: it shadows nothing, but the
     * depth views then show the whole scene as the light sees it. */
    add(scene, "ground", &m, (vec3){0, 0, 0}, 0, (vec3){0.72f, 0.70f, 0.66f}, true);
    mesh_box(&m, &(mesh_box_desc_t){.size = {1.0f, 1.6f, 1.0f}});
    add(scene, "box", &m, (vec3){-1.5f, 0.8f, 0.0f}, 20, (vec3){0.80f, 0.35f, 0.25f}, true);
    mesh_box(&m, &(mesh_box_desc_t){.size = {2.2f, 0.35f, 1.4f}});
    add(scene, "slab", &m, (vec3){1.9f, 0.175f, -0.9f}, -10, (vec3){0.35f, 0.55f, 0.75f}, true);
    mesh_sphere(&m, &(mesh_sphere_desc_t){.radius = 0.55f, .slices = 48, .stacks = 24});
    add(scene, "sphere", &m, (vec3){1.6f, 1.35f, -0.8f}, 0, (vec3){0.85f, 0.75f, 0.30f}, true);
    mesh_cylinder(&m, &(mesh_cylinder_desc_t){.radius = 0.22f, .height = 2.6f, .slices = 40});
    add(scene, "pillar", &m, (vec3){0.1f, 1.3f, 1.6f}, 0, (vec3){0.55f, 0.70f, 0.45f}, true);
    mesh_torus(&m, &(mesh_torus_desc_t){.ring_radius = 0.45f, .tube_radius = 0.16f});
    add(scene, "torus", &m, (vec3){-0.3f, 0.16f, -1.9f}, 0, (vec3){0.65f, 0.45f, 0.75f}, true);
    mesh_torus(&m, &(mesh_torus_desc_t){.ring_radius = 0.35f, .tube_radius = 0.12f});
    mat4 t;
    glm_translate_make(t, (vec3){-1.5f, 2.1f, 0.0f});
    glm_rotate_x(t, glm_rad(70.0f), t);
    scene_add(scene, "ring", &m, t, (vec3){0.90f, 0.90f, 0.92f}, true);
    return !model || add_model(scene, model);
}

/* ---- light ------------------------------------------------------------- */

void lab01_light(const par_set_t *p, light_t *l) {
    memset(l, 0, sizeof *l);
    l->type = (light_type_t)par_i(p, "light_type");
    light_direction(par_f(p, "light_azimuth"), par_f(p, "light_elevation"), l->direction);
    glm_vec3_copy((float *)par_v3(p, "spot_position"), l->position);
    glm_vec3_copy((vec3){0.0f, 0.5f, 0.0f}, l->target);
}

void lab01_light_camera(mat4 view, mat4 proj) {
    glm_mat4_copy(state.map.view, view);
    glm_mat4_copy(state.map.proj, proj);
}

mesh_bounds_t lab01_bounds(const scene_t *scene) { return scene_bounds(scene, false); }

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
    app_set_scene(app, &state.scene);
    return lab01_build_scene(&state.scene, app_model_path(app)) &&
           app_shader(app, &state.scene_prog, "world.vert", "scene.frag", NULL) &&
           app_shader(app, &state.depth_prog, "shadow_depth.vert", "shadow_depth.frag", NULL) &&
           shadow_map_resize(&state.map, 512 << par_i(app_params(app), "shadow_map_size"), 0);
}

static void frame(app_t *app) {
    for (int i = 1; i < state.scene.count; i++) state.scene.objects[i].hidden = !par_b(app_params(app), "casters");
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

LAB_MAIN(.name = "01_shadow_mapping", .title = "Lab 01 - Shadow mapping",
         .summary = "Two-pass shadow mapping for a directional and a spot light.", .params = params,
         .param_count = LAB_COUNT(params), .views = views, .view_count = LAB_COUNT(views), .presets = presets,
         .preset_count = LAB_COUNT(presets), .init = init, .frame = frame, .cleanup = cleanup, .uses_model = true);
