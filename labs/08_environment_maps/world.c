/* Lab 08 — Environment maps: the world the lab shows (parameters, views,
 * camera presets, the objects), apart from how it draws it (lab.c). The
 * graded tests' judges link this file alone. */
#include "world.h"

#include <stdio.h>

#include "shadelab/gl.h"

static const par_def_t params[] = {
    {"env", PAR_ENUM, .def = 0, .key = 'E', .items = {"courtyard", "sunrise", "interior", "studio", "night"},
     .help = "the environment (assets/env/; --env FILE replaces it)"},
    {"convert", PAR_ENUM, .def = CONVERT_CPU, .key = 'G', .items = {"cpu", "gpu"},
     .help = "who fills the cube map: latlong_to_cube() in C, or your env_map.glsl on the GPU"},
    {"face_size", PAR_ENUM, .def = 2, .items = {"64", "128", "256", "512"}, .help = "texels per side of each face"},
    {"exposure", PAR_FLOAT, .def = 0.0f, .min = -6.0f, .max = 6.0f, .help = "EV: each step doubles the brightness"},
    {"tonemap", PAR_ENUM, .def = ENV_TONEMAP_FILMIC, .key = 'T', .items = {"clamp", "reinhard", "filmic"},
     .help = "how radiance above 1 is brought to the display"},
    {"seamless", PAR_BOOL, .def = 1, .key = 'S',
     .help = "GL_TEXTURE_CUBE_MAP_SEAMLESS: filter across face edges (off: seams at coarse mip levels)"},
    {"lod", PAR_FLOAT, .def = 0.0f, .min = 0.0f, .max = 8.0f,
     .help = "mip level of the cube shown (0 = full resolution; try 4 with seamless off)"},
    {"objects", PAR_BOOL, .def = 1, .key = 'O', .help = "the matte objects in the final view"},
    {"gain", PAR_FLOAT, .def = 1.0f, .min = 0.25f, .max = 64.0f, .help = "difference view: error shown as heat x gain"},
};

static const dbg_view_def_t views[] = {
    {"final", "the environment as a sky box around matte objects"},
    {"cube_cross", "your cube map unfolded (-X -Z +X +Z, +Y above, -Y below), faces labelled"},
    {"face_id", "the face your env_cube_face() picks for each view direction, edges where components tie"},
    {"direction", "the view direction as colour: (x, y, z) * 0.5 + 0.5"},
    {"latlong", "the lat-long map, with the camera's view outlined by your dir_to_latlong()"},
    {"mirror_ball", "the map as a mirror ball (your env_ball_to_dir()), rings every 30 degrees from +z"},
    {"difference", "your cube against your lat-long look-up along the view, as heat x gain"},
    {"layouts", "the same map as lat-long, mirror ball and unfolded cube, side by side"},
};

static const cam_preset_t presets[] = {
    {"ahead", "looking along -z, at the centre of the panorama", {0.0f, 0.0f, 0.0f}, 0.0f, 8.0f, 4.0f, 75.0f},
    {"corner", "up at the corner where +X, +Y and +Z meet", {0.0f, 0.0f, 0.0f}, 225.0f, -35.0f, 4.0f, 90.0f},
    {"up", "looking almost straight up", {0.0f, 0.0f, 0.0f}, 20.0f, -80.0f, 4.0f, 90.0f},
    {"behind",
     "looking along +z: the panorama's left and right edges meet",
     {0.0f, 0.0f, 0.0f},
     180.0f,
     10.0f,
     4.0f,
     75.0f},
};

static bool build_scene(app_t *app, scene_t *scene) {
    (void)app;
    mesh_cpu_t m;
    mat4 t;
    mesh_sphere(&m, &(mesh_sphere_desc_t){.radius = 0.55f, .slices = 48, .stacks = 24});
    glm_translate_make(t, (vec3){-0.8f, 0.0f, 0.0f});
    bool ok = scene_add(scene, "sphere", &m, t, (vec3){0.75f, 0.75f, 0.75f}, false);
    mesh_torus(
        &m, &(mesh_torus_desc_t){.ring_radius = 0.45f, .tube_radius = 0.16f, .ring_segments = 64, .tube_segments = 24});
    glm_translate_make(t, (vec3){0.85f, 0.1f, 0.0f});
    glm_rotate(t, glm_rad(60.0f), (vec3){1.0f, 0.0f, 0.0f});
    ok = ok && scene_add(scene, "torus", &m, t, (vec3){0.8f, 0.55f, 0.35f}, false);
    mesh_box(&m, &(mesh_box_desc_t){.size = {0.5f, 0.5f, 0.5f}});
    glm_translate_make(t, (vec3){0.0f, -0.75f, 0.6f});
    glm_rotate(t, glm_rad(30.0f), (vec3){0.0f, 1.0f, 0.0f});
    return ok && scene_add(scene, "box", &m, t, (vec3){0.35f, 0.5f, 0.7f}, false);
}

int lab08_face_size(const app_t *app) { return 64 << par_i(app_params((app_t *)app), "face_size"); }

bool lab08_load_env(const app_t *app, env_image_t *env) {
    /* As large as GL takes (the map becomes a 2D texture), at most 8192. */
    GLint max = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max);
    return env_load_for_lab(app, "env", max > 0 && max < 8192 ? max : 8192, env);
}

LAB_WORLD(.name = "08_environment_maps", .title = "Lab 08 - Environment maps",
          .summary = "Lat-long, mirror-ball and cube maps: the mappings, cube-map face selection, the conversion.",
          .params = params, .param_count = LAB_COUNT(params), .views = views, .view_count = LAB_COUNT(views),
          .presets = presets, .preset_count = LAB_COUNT(presets), .uses_env = true, .build_scene = build_scene);
