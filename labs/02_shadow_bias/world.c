/* Lab 02 — Shadow bias: the world the lab shows (parameters, views, camera
 * presets, scene, light), apart from how it draws it (lab.c). The graded
 * tests' judges link this file alone. */
#include <string.h>

#include "world.h"

static const par_def_t params[] = {
    {"method", PAR_ENUM, .def = M_RECOMMENDED, .key = 'M',
     .items = {"none", "constant", "slope_scaled", "normal_offset", "polygon_offset", "front_faces", "recommended",
               "receiver_plane"},
     .help = "which fix is applied (recommended = your recommended_bias; receiver_plane = receiver_plane_bias())"},
    {"bias_constant", PAR_FLOAT, .def = 0.002f, .min = 0.0f, .max = 0.03f,
     .help = "constant: depth offset in depth units [0,1] (also added by slope_scaled)"},
    {"bias_slope", PAR_FLOAT, .def = 0.001f, .min = 0.0f, .max = 0.02f,
     .help = "slope_scaled: k in clamp(k tan(theta), 0, max)"},
    {"bias_slope_max", PAR_FLOAT, .def = 0.01f, .min = 0.0f, .max = 0.05f,
     .help = "slope_scaled: the largest slope term"},
    {"normal_offset", PAR_FLOAT, .def = 1.5f, .min = 0.0f, .max = 4.0f,
     .help = "normal_offset: lookup moved along the normal, in shadow-map texels"},
    {"offset_factor", PAR_FLOAT, .def = 2.0f, .min = 0.0f, .max = 8.0f,
     .help = "polygon_offset: glPolygonOffset factor (times the polygon's depth slope)"},
    {"offset_units", PAR_FLOAT, .def = 4.0f, .min = 0.0f, .max = 64.0f,
     .help = "polygon_offset: glPolygonOffset units (smallest depth steps)"},
    {"receiver_constant", PAR_FLOAT, .def = 0.00002f, .min = 0.0f, .max = 0.002f,
     .help = "receiver_plane: the tiny constant added to receiver_plane_bias() (depth quantisation)"},
    {"shadow_map_size", PAR_ENUM, .def = 1, .items = {"512", "1024", "2048", "4096"},
     .help = "shadow-map resolution in texels per side"},
    {"depth_format", PAR_ENUM, .def = 1, .items = {"16", "24", "32F"},
     .help = "depth precision of the shadow map: 16 or 24 bit fixed, 32 bit float"},
    {"light_elevation", PAR_FLOAT, .def = 15.0f, .min = 5.0f, .max = 90.0f,
     .help = "height of the light above the horizon in degrees (low = grazing, acne)"},
    {"light_azimuth", PAR_FLOAT, .def = 235.0f, .min = 0.0f, .max = 360.0f,
     .help = "compass angle of the light in degrees"},
};

static const dbg_view_def_t views[] = {
    {"final", "the lit scene with the chosen method"},
    {"error", "against ray casting: red = wrongly shadowed (acne), cyan = wrongly lit (leaks)"},
    {"triptych", "the same view with no bias, the recommended settings, and far too much"},
    {"depth_texels", "fragment depth - stored depth, in shadow-map texels (red: behind)"},
    {"shadow_map", "depth seen from the light, linearised (near = dark)"},
    {"shadow_mask", "1 = lit, 0 = in shadow: what the grader checks"},
    {"receiver_bias", "receiver_plane_bias() in world texel widths of depth (0 = facing the light)"},
};

static const cam_preset_t presets[] = {
    {"overview", "the whole scene from the light's side", {0.0f, 0.3f, 0.0f}, 205.0f, 30.0f, 8.0f},
    {"grazing", "low over the ground, where the light grazes it", {0.0f, 0.3f, 0.0f}, 250.0f, 10.0f, 6.5f},
    {"contact",
     "the thin casters' contact shadows, from the side away from the light",
     {-1.0f, 0.1f, 1.2f},
     55.0f,
     32.0f,
     3.6f},
};

/* ---- scene --------------------------------------------------------------- */

static bool add(scene_t *scene, const char *name, mesh_cpu_t *m, vec3 pos, float yaw_deg, vec3 color) {
    mat4 t;
    glm_translate_make(t, pos);
    glm_rotate_y(t, glm_rad(yaw_deg), t);
    return scene_add(scene, name, m, t, color, true) != NULL;
}

static bool build_scene(app_t *app, scene_t *scene) {
    (void)app;
    mesh_cpu_t m;
    mesh_plane(&m, &(mesh_plane_desc_t){.size = {9.0f, 9.0f}, .segments = 8});
    bool ok = add(scene, "ground", &m, (vec3){0, 0, 0}, 0, (vec3){0.72f, 0.70f, 0.66f});
    /* A curved receiver: the light grazes it along its terminator. */
    mesh_cylinder(&m, &(mesh_cylinder_desc_t){.radius = 0.6f, .height = 3.0f, .slices = 64});
    mat4 t;
    glm_translate_make(t, (vec3){0.4f, 0.6f, -1.4f});
    glm_rotate_z(t, glm_rad(90.0f), t);
    ok = ok && scene_add(scene, "log", &m, t, (vec3){0.62f, 0.50f, 0.36f}, true);
    mesh_sphere(&m, &(mesh_sphere_desc_t){.radius = 0.55f, .slices = 64, .stacks = 32});
    ok = ok && add(scene, "sphere", &m, (vec3){1.7f, 0.55f, 0.9f}, 0, (vec3){0.85f, 0.75f, 0.30f});
    /* Thin casters resting on the ground: where too much bias lets light in. */
    mesh_box(&m, &(mesh_box_desc_t){.size = {1.3f, 0.05f, 0.9f}});
    ok = ok && add(scene, "tile", &m, (vec3){-1.5f, 0.025f, 1.0f}, 15, (vec3){0.35f, 0.55f, 0.75f});
    mesh_box(&m, &(mesh_box_desc_t){.size = {1.6f, 0.9f, 0.05f}});
    ok = ok && add(scene, "fence", &m, (vec3){-0.2f, 0.45f, 1.6f}, -25, (vec3){0.55f, 0.70f, 0.45f});
    /* A box a hair above the ground. */
    mesh_box(&m, &(mesh_box_desc_t){.size = {0.5f, 0.5f, 0.5f}});
    ok = ok && add(scene, "crate", &m, (vec3){-1.7f, 0.27f, -0.6f}, 30, (vec3){0.80f, 0.35f, 0.25f});
    return ok;
}

/* ---- light ------------------------------------------------------------- */

void lab02_light(const par_set_t *p, light_t *l) {
    memset(l, 0, sizeof *l);
    l->type = LIGHT_DIRECTIONAL;
    light_direction(par_f(p, "light_azimuth"), par_f(p, "light_elevation"), l->direction);
}

LAB_WORLD(.name = "02_shadow_bias", .title = "Lab 02 - Shadow bias",
          .summary = "Shadow acne and peter-panning, and the biases that trade one for the other.", .params = params,
          .param_count = LAB_COUNT(params), .views = views, .view_count = LAB_COUNT(views), .presets = presets,
          .preset_count = LAB_COUNT(presets), .build_scene = build_scene);
