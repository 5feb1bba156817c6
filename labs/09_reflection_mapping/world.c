/* Lab 09 — Reflection mapping: the world the lab shows (parameters, views,
 * camera presets, the courtyard and its mirror), apart from how it draws it
 * (lab.c). The graded tests' judges link this file alone. */
#include "world.h"

#include <math.h>
#include <stdio.h>

const float lab09_mirror_centre[3] = {0.8f, 0.8f, -0.3f};
const float lab09_probe[3] = {0.0f, 1.0f, 0.0f};
const float lab09_box_min[3] = {-4.0f, 0.0f, -4.0f}, lab09_box_max[3] = {4.0f, 40.0f, 4.0f};

static const par_def_t params[] = {
    {"object", PAR_ENUM, .def = OBJECT_SPHERE, .key = 'O', .items = {"sphere", "torus", "model", "ellipsoid"},
     .help = "the mirror: a sphere, a torus, the model (--model FILE or the bunny), a sphere scaled 1.6 x 0.6 x 1"},
    {"density", PAR_ENUM, .def = DENSITY_MEDIUM, .key = 'M', .items = {"coarse", "medium", "fine"},
     .help = "the mirror's tessellation: 12 x 6, 32 x 16 or 96 x 48 for the spheres (the model keeps its own)"},
    {"shading", PAR_ENUM, .def = SHADING_PER_PIXEL, .key = 'V', .items = {"per_pixel", "per_vertex"},
     .help = "where the reflection vector is computed: per pixel, or per vertex and interpolated"},
    {"source", PAR_ENUM, .def = SOURCE_DYNAMIC, .key = 'L', .items = {"environment", "probe", "box", "dynamic"},
     .help = "what the mirror reflects: the distant environment, a cube captured at the courtyard's centre, the "
             "same box-projected, or a cube rendered from the mirror's centre"},
    {"cube_size", PAR_ENUM, .def = 1, .items = {"64", "128", "256", "512"},
     .help = "texels per side of the probe's and the dynamic cube's faces"},
    {"update", PAR_INT, .def = 1, .min = 1, .max = 30,
     .help = "the dynamic cube is rendered every N-th frame (1 = every frame)"},
    {"spin", PAR_FLOAT, .def = 15.0f, .min = -180.0f, .max = 180.0f,
     .help = "the mirror turns about its vertical axis, degrees per second"},
    {"orbit", PAR_FLOAT, .def = 40.0f, .min = -180.0f, .max = 180.0f,
     .help = "the moon circles above the mirror, degrees per second (the dynamic cube follows it; the probe does not)"},
    {"builtin", PAR_BOOL, .def = 0, .key = 'B',
     .help = "use your mirror_direction_builtin() (GLSL's reflect) instead of mirror_direction()"},
    {"sky", PAR_BOOL, .def = 1, .key = 'S', .help = "the sky box behind the scene (off: a dark background)"},
    {"env", PAR_ENUM, .def = 0, .key = 'E', .items = {"courtyard", "sunrise", "interior", "studio", "night"},
     .help = "the environment (assets/env/; --env FILE replaces it)"},
    {"exposure", PAR_FLOAT, .def = 0.0f, .min = -6.0f, .max = 6.0f, .help = "EV: each step doubles the brightness"},
    {"room_yaw", PAR_FLOAT, .def = 0.0f, .min = -45.0f, .max = 45.0f,
     .help = "going further: turns the courtyard's walls about y; the box source then needs box_project_oriented()"},
    {"gain", PAR_FLOAT, .def = 1.0f, .min = 0.25f, .max = 16.0f,
     .help = "error and vertex_vs_pixel views: the heat scale x gain"},
};

static const dbg_view_def_t views[] = {
    {"final", "the mirror in the courtyard, reflecting the chosen source"},
    {"reflection", "the reflection vector r as colour: r * 0.5 + 0.5 (grey = 0, +x red, +y green, +z blue)"},
    {"vectors", "from a grid of points on the mirror: normal n (white), view vector v (yellow), reflection r (cyan)"},
    {"face_id", "the cube face each mirror pixel reads (+X red, -X dark red, +Y green, -Y dark green, +Z blue, -Z "
                "dark blue)"},
    {"vertex_vs_pixel", "the angle between the per-vertex (interpolated) and the per-pixel reflection, as heat"},
    {"reference", "the ray-traced truth: the true mirror ray against the scene, then the environment (CPU)"},
    {"error", "the frame against the ray-traced reference, as heat: where the chosen source is wrong"},
};

static const cam_preset_t presets[] = {
    {"mirror", "the mirror, the crate and the pillar beside it", {0.8f, 0.75f, -0.3f}, 15.0f, 12.0f, 2.8f, 50.0f},
    {"courtyard", "over the west wall, the whole courtyard", {0.3f, 0.6f, 0.0f}, -55.0f, 32.0f, 6.0f, 55.0f},
    {"close",
     "close to the mirror: the nearby objects fill its reflection",
     {0.8f, 0.8f, -0.3f},
     60.0f,
     4.0f,
     1.7f,
     45.0f},
    {"grazing", "low over the floor: reflections at grazing angles", {0.8f, 0.5f, -0.3f}, -20.0f, -2.0f, 2.4f, 50.0f},
};

/* ---- the mirror ---------------------------------------------------------------- */

bool lab09_mirror_mesh(const app_t *app, mesh_cpu_t *m) {
    par_set_t *p = app_params((app_t *)app);
    int density = par_i(p, "density");
    static const int slices[3] = {12, 32, 96};
    switch (par_i(p, "object")) {
    case OBJECT_TORUS: {
        static const int ring[3] = {16, 48, 128}, tube[3] = {8, 24, 48};
        return mesh_torus(m, &(mesh_torus_desc_t){.ring_radius = 0.4f,
                                                  .tube_radius = 0.17f,
                                                  .ring_segments = ring[density],
                                                  .tube_segments = tube[density]});
    }
    case OBJECT_MODEL: {
        const char *path = app_model_path(app) ? app_model_path(app) : app_asset(app, "bunny.gltf");
        if (!mesh_load_gltf(m, path)) return false;
        mesh_fit_centred(m, 2.0f * LAB09_MIRROR_RADIUS); /* as large as the sphere */
        return true;
    }
    default: /* the sphere, and the ellipsoid's sphere before its scale */
        return mesh_sphere(m, &(mesh_sphere_desc_t){.radius = LAB09_MIRROR_RADIUS,
                                                    .slices = slices[density],
                                                    .stacks = slices[density] / 2});
    }
}

void lab09_mirror_model(const app_t *app, double seconds, mat4 model) {
    par_set_t *p = app_params((app_t *)app);
    float angle = glm_rad((float)fmod((double)par_f(p, "spin") * seconds, 360.0));
    glm_translate_make(model, (float *)lab09_mirror_centre);
    glm_rotate_y(model, angle, model);
    if (par_i(p, "object") == OBJECT_ELLIPSOID) {
        /* Turned so that its axes are not the world's, then squashed. */
        glm_rotate_y(model, glm_rad(30.0f), model);
        glm_rotate_z(model, glm_rad(20.0f), model);
        glm_scale(model, (vec3){1.6f, 0.6f, 1.0f});
    }
    if (par_i(p, "object") == OBJECT_TORUS) glm_rotate_x(model, glm_rad(65.0f), model);
}

/* ---- the courtyard ------------------------------------------------------------- */

void lab09_shade(const vec3 albedo, const vec3 p, const vec3 n, vec3 out) {
    /* 0.5-unit cells, offset a quarter cell so that the floor (y = 0) and
     * the walls (x, z = +-4) never sit on a cell boundary. */
    int cell = (int)floorf(2.0f * p[0] + 0.25f) + (int)floorf(2.0f * p[1] + 0.25f) + (int)floorf(2.0f * p[2] + 0.25f);
    float checker = (cell & 1) ? 0.78f : 1.0f;
    vec3 l = {0.4f, 0.8f, 0.45f};
    glm_vec3_normalize(l);
    float lambert = fmaxf(glm_vec3_dot((float *)n, l), 0.0f), fill = 0.5f + 0.5f * n[1];
    glm_vec3_scale((float *)albedo, checker * (0.85f * lambert + 0.3f * fill), out);
}

static const struct {
    const char *name;
    float at[3], size[3], color[3];
} walls[4] = {
    {"north wall", {0.0f, 0.9f, -4.1f}, {8.4f, 1.8f, 0.2f}, {0.78f, 0.30f, 0.24f}},
    {"south wall", {0.0f, 0.9f, 4.1f}, {8.4f, 1.8f, 0.2f}, {0.82f, 0.70f, 0.30f}},
    {"west wall", {-4.1f, 0.9f, 0.0f}, {0.2f, 1.8f, 8.0f}, {0.30f, 0.62f, 0.32f}},
    {"east wall", {4.1f, 0.9f, 0.0f}, {0.2f, 1.8f, 8.0f}, {0.30f, 0.42f, 0.78f}},
};

static bool add(scene_t *scene, const char *name, mesh_cpu_t *m, const vec3 at, const vec3 color) {
    mat4 t;
    glm_translate_make(t, (float *)at);
    return scene_add(scene, name, m, t, color, false) != NULL;
}

static bool build_scene(app_t *app, scene_t *scene) {
    mesh_cpu_t m;
    mat4 model;
    /* A --model is read (and refused when it cannot be used) even while
     * another mirror is shown, so that a bad file says so at once. */
    if (app_model_path(app) && par_i(app_params(app), "object") != OBJECT_MODEL) {
        if (!mesh_load_gltf(&m, app_model_path(app))) return false;
        mesh_free(&m);
    }
    lab09_mirror_model(app, 0.0, model);
    if (!lab09_mirror_mesh(app, &m)) return false;
    bool ok = scene_add(scene, "mirror", &m, model, (vec3){1, 1, 1}, false);
    mesh_plane(&m, &(mesh_plane_desc_t){.size = {8.0f, 8.0f}, .segments = 8});
    ok = ok && add(scene, "floor", &m, (vec3){0, 0, 0}, (vec3){0.50f, 0.48f, 0.45f});
    for (int i = 0; i < 4; i++) {
        mesh_box(&m, &(mesh_box_desc_t){.size = {walls[i].size[0], walls[i].size[1], walls[i].size[2]}});
        ok = ok && add(scene, walls[i].name, &m, walls[i].at, walls[i].color);
    }
    /* The ordinary objects, close enough to the mirror that a distant
     * environment cannot stand for them. */
    mesh_box(&m, &(mesh_box_desc_t){.size = {0.5f, 0.5f, 0.5f}});
    ok = ok && add(scene, "crate", &m, (vec3){1.95f, 0.25f, -0.2f}, (vec3){0.85f, 0.45f, 0.15f});
    mesh_cylinder(&m, &(mesh_cylinder_desc_t){.radius = 0.18f, .height = 1.4f, .slices = 32});
    ok = ok && add(scene, "pillar", &m, (vec3){0.0f, 0.7f, 0.55f}, (vec3){0.20f, 0.62f, 0.62f});
    mesh_sphere(&m, &(mesh_sphere_desc_t){.radius = 0.3f, .slices = 32, .stacks = 16});
    ok = ok && add(scene, "ball", &m, (vec3){1.35f, 0.3f, 0.8f}, (vec3){0.58f, 0.32f, 0.78f});
    mesh_sphere(&m, &(mesh_sphere_desc_t){.radius = 0.16f, .slices = 24, .stacks = 12});
    ok = ok && add(scene, "moon", &m, (vec3){0, 0, 0}, (vec3){0.92f, 0.90f, 0.80f});
    return ok;
}

/* The moon at time `seconds`: on a circle of radius 0.8 around the mirror,
 * 0.85 above its centre (clear of the pillar and the crate). */
static void moon_model(const app_t *app, double seconds, mat4 model) {
    float a = glm_rad((float)fmod((double)par_f(app_params((app_t *)app), "orbit") * seconds, 360.0));
    glm_translate_make(model, (vec3){lab09_mirror_centre[0] + 0.8f * cosf(a), lab09_mirror_centre[1] + 0.85f,
                                     lab09_mirror_centre[2] + 0.8f * sinf(a)});
}

void lab09_room(const app_t *app, mat3 axes) {
    glm_mat3_identity(axes);
    mat4 r;
    glm_rotate_make(r, glm_rad(par_f(app_params((app_t *)app), "room_yaw")), (vec3){0, 1, 0});
    glm_mat4_pick3(r, axes);
}

/* The mirror turns with `spin`; room_yaw turns the floor and the walls
 * about the courtyard's centre. */
static void update_world(app_t *app, scene_t *scene) {
    lab09_mirror_model(app, app_time(app), scene->objects[LAB09_MIRROR].model);
    mat4 turn;
    glm_rotate_make(turn, glm_rad(par_f(app_params(app), "room_yaw")), (vec3){0, 1, 0});
    glm_mat4_copy(turn, scene->objects[1].model);
    for (int i = 0; i < 4; i++) glm_translate_to(turn, (float *)walls[i].at, scene->objects[2 + i].model);
    moon_model(app, app_time(app), scene->objects[LAB09_MOON].model);
}

int lab09_cube_size(const app_t *app) { return 64 << par_i(app_params((app_t *)app), "cube_size"); }


LAB_WORLD(.name = "09_reflection_mapping", .title = "Lab 09 - Reflection mapping",
          .summary =
              "Mirrors by cube-map look-up: reflection vectors, dynamic cube maps, box projection, and where the "
              "distant-light approximation fails.",
          .params = params, .param_count = LAB_COUNT(params), .views = views, .view_count = LAB_COUNT(views),
          .presets = presets, .preset_count = LAB_COUNT(presets), .uses_model = true, .uses_env = true,
          .build_scene = build_scene, .update_world = update_world);
