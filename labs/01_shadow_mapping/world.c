/* Lab 01 — Shadow mapping: the world the lab shows (parameters, views,
 * camera presets, scene, light), apart from how it draws it (lab.c). The
 * graded tests' judges link this file alone. */
#include <string.h>

#include "world.h"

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
     .help = "spot light: full cone angle in degrees (its illumination, and its map with spot_fit=cone)"},
    {"casters", PAR_BOOL, .def = 1, .key = 'K', .help = "show the shadow casters (off: only the ground)"},
    {"spot_fit", PAR_ENUM, .def = 0, .items = {"scene", "cone"}, .key = 'F',
     .help = "spot light: fit the shadow map's field of view to the scene (light_matrices) or to the cone "
             "(spot_cone_matrices)"},
};

static const dbg_view_def_t views[] = {
    {"final", "the lit scene with shadows"},
    {"shadow_map", "depth seen from the light, linearised (near = dark)"},
    {"light_view", "the scene through the light's camera"},
    {"shadow_mask", "1 = lit, 0 = in shadow: what the grader checks"},
    {"depth_difference", "fragment depth - stored depth in light space (red: behind an occluder)"},
    {"light_frustum", "the eye view with the light's frustum drawn in"},
    {"spot_cone", "the shadow map with the spot's cone edge (yellow): texels outside it light nothing"},
};

static const cam_preset_t presets[] = {
    {"overview", "the whole scene from above and aside", {0.0f, 0.4f, 0.0f}, 30.0f, 30.0f, 8.5f},
    {"low", "low and across the ground: long shadows on the receivers", {0.3f, 0.4f, 0.0f}, 130.0f, 12.0f, 7.5f},
    {"top", "straight down from above", {0.0f, 0.0f, 0.0f}, 0.0f, 80.0f, 9.5f},
    {"contact", "close to where casters touch the ground", {-0.6f, 0.3f, -0.6f}, 75.0f, 24.0f, 4.5f},
};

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

static bool build_scene(app_t *app, scene_t *scene) {
    const char *model = app_model_path(app);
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

mesh_bounds_t lab01_bounds(const scene_t *scene) { return scene_bounds(scene, false); }

/* The casters parameter hides everything but the ground. */
static void update_world(app_t *app, scene_t *scene) {
    for (int i = 1; i < scene->count; i++) scene->objects[i].hidden = !par_b(app_params(app), "casters");
}

LAB_WORLD(.name = "01_shadow_mapping", .title = "Lab 01 - Shadow mapping",
          .summary = "Two-pass shadow mapping for a directional and a spot light.", .params = params,
          .param_count = LAB_COUNT(params), .views = views, .view_count = LAB_COUNT(views), .presets = presets,
          .preset_count = LAB_COUNT(presets), .uses_model = true, .build_scene = build_scene,
          .update_world = update_world);
