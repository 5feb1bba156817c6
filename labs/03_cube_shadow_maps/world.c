/* Lab 03 — Cube shadow maps: the world the lab shows (parameters, views,
 * camera presets, the room, the light), apart from how it draws it (lab.c).
 * The graded tests' judges link this file alone. */
#include <math.h>

#include "world.h"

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
    {"passes", PAR_ENUM, .def = 0, .items = {"six", "layered"}, .key = 'L',
     .help = "the depth pass: six passes, one per face, or one layered pass through shaders/cube_layers.geom"},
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
    {"look_ny", "down at the floor", {0.8f, 0.0f, 0.2f}, 200.0f, 75.0f, 3.2f, 80.0f},
    {"look_pz", "towards the +Z wall", {0.0f, 1.5f, 3.5f}, 180.0f, 0.0f, 4.5f, 70.0f},
    {"look_nz", "towards the -Z wall", {0.0f, 1.5f, -3.5f}, 0.0f, 0.0f, 4.5f, 70.0f},
};

/* ---- scene --------------------------------------------------------------- */

static bool add(scene_t *scene, const char *name, mesh_cpu_t *m, vec3 pos, float yaw, float tilt, vec3 color) {
    mat4 t;
    glm_translate_make(t, pos);
    glm_rotate_y(t, glm_rad(yaw), t);
    glm_rotate_x(t, glm_rad(tilt), t);
    return scene_add(scene, name, m, t, color, true) != NULL;
}

static bool build_scene(app_t *app, scene_t *scene) {
    (void)app;
    mesh_cpu_t m;
    bool ok = true;
    /* The room: a box seen from inside. */
    mesh_box(&m, &(mesh_box_desc_t){.size = {8.0f, 4.0f, 8.0f}});
    mesh_flip(&m);
    ok = ok && add(scene, "room", &m, (vec3){0, 2.0f, 0}, 0, 0, (vec3){0.78f, 0.76f, 0.72f});
    /* Casters on every side of the default light at (0.3, 2, 0.4). */
    mesh_box(&m, &(mesh_box_desc_t){.size = {1.2f, 0.8f, 1.2f}});
    /* Off the light's axis: a face turned by 180° must show in the tests. */
    ok = ok && add(scene, "table", &m, (vec3){0.9f, 0.4f, 0.1f}, 20, 0, (vec3){0.55f, 0.38f, 0.25f}); /* below */
    mesh_sphere(&m, &(mesh_sphere_desc_t){.radius = 0.35f, .slices = 64, .stacks = 32});
    ok = ok && add(scene, "lamp", &m, (vec3){-0.2f, 3.2f, 1.0f}, 0, 0, (vec3){0.85f, 0.80f, 0.40f}); /* above */
    mesh_cylinder(&m, &(mesh_cylinder_desc_t){.radius = 0.25f, .height = 3.0f});
    ok = ok && add(scene, "pillar", &m, (vec3){2.0f, 1.5f, 0.4f}, 0, 0, (vec3){0.55f, 0.70f, 0.45f}); /* +x */
    mesh_torus(&m, &(mesh_torus_desc_t){.ring_radius = 0.5f, .tube_radius = 0.15f});
    ok = ok && add(scene, "ring", &m, (vec3){-1.4f, 2.1f, 0.4f}, 0, 90, (vec3){0.65f, 0.45f, 0.75f}); /* -x */
    mesh_box(&m, &(mesh_box_desc_t){.size = {0.8f, 0.8f, 0.3f}});
    ok = ok && add(scene, "panel", &m, (vec3){0.3f, 2.2f, 2.0f}, 10, 0, (vec3){0.35f, 0.55f, 0.75f}); /* +z */
    mesh_sphere(&m, &(mesh_sphere_desc_t){.radius = 0.5f, .slices = 64, .stacks = 32});
    ok = ok && add(scene, "ball", &m, (vec3){0.0f, 1.6f, -1.5f}, 0, 0, (vec3){0.80f, 0.35f, 0.25f}); /* -z */
    return ok;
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

LAB_WORLD(.name = "03_cube_shadow_maps", .title = "Lab 03 - Cube shadow maps",
          .summary = "Omnidirectional shadows from a point light: six shadow maps arranged as a cube.",
          .params = params, .param_count = LAB_COUNT(params), .views = views, .view_count = LAB_COUNT(views),
          .presets = presets, .preset_count = LAB_COUNT(presets), .build_scene = build_scene);
