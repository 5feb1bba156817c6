/* Lab 06 — Stencil shadow volumes, z-pass: the world the lab shows
 * (parameters, views, camera presets, the casters, the light), apart from
 * how it draws it (lab.c). The graded tests' judges link this file alone. */
#include "world.h"

static const par_def_t params[] = {
    {"light_type", PAR_ENUM, .def = 0, .key = 'L', .items = {"point", "directional"},
     .help = "a point light at light_position, or a directional light from azimuth/elevation"},
    {"light_position", PAR_VEC3, .def3 = {0.6f, 3.4f, 1.4f}, .min = -6.0f, .max = 6.0f,
     .help = "the point light in world units (the casters stand within 3 units of the origin)"},
    {"azimuth", PAR_FLOAT, .def = 35.0f, .min = 0.0f, .max = 360.0f,
     .help = "directional light: compass angle in degrees (0 = from +z, 90 = from +x)"},
    {"elevation", PAR_FLOAT, .def = 50.0f, .min = 10.0f, .max = 90.0f,
     .help = "directional light: degrees above the horizon"},
    {"animate", PAR_BOOL, .def = 0, .key = 'A', .help = "move the light around the scene"},
    {"box", PAR_BOOL, .def = 1, .help = "the box caster"},
    {"torus", PAR_BOOL, .def = 1, .help = "the upright torus caster (light through it: counts of 2)"},
    {"knot", PAR_BOOL, .def = 1, .help = "the torus-knot caster (many silhouette loops)"},
    {"bunny", PAR_BOOL, .def = 1, .help = "the bunny caster (assets/bunny.gltf, or the --model file)"},
    {"stencil", PAR_ENUM, .def = 0, .key = 'S', .items = {"two_pass", "single_pass"},
     .help = "two draws with culling and saturating +1/-1, or one draw with glStencilOpSeparate and wrapping"},
    {"show_volumes", PAR_BOOL, .def = 0, .key = 'V', .help = "final view: draw the volumes over the scene"},
    {"extrusion", PAR_ENUM, .def = 0, .key = 'G', .items = {"cpu", "gpu"},
     .help = "where the volumes' sides come from: extrude_silhouette() on the CPU, or shaders/extrude.geom on the GPU"},
    {"extrude_distance", PAR_FLOAT, .def = 40.0f, .min = 2.0f, .max = 200.0f,
     .help = "how far the volumes reach beyond the silhouette (world units); too short and far receivers light up"},
    {"probe_x", PAR_FLOAT, .def = 0.765f, .min = 0.0f, .max = 1.0f,
     .help = "probe view: the picked pixel, fraction of the width from the left"},
    {"probe_y", PAR_FLOAT, .def = 0.575f, .min = 0.0f, .max = 1.0f,
     .help = "probe view: the picked pixel, fraction of the height from the top"},
};

static const dbg_view_def_t views[] = {
    {"final", "ambient everywhere, plus the light where the stencil count is 0"},
    {"stencil_counts", "the stencil count per pixel: 0, 1, 2, 3+ volumes (and wrapped negatives)"},
    {"silhouette", "the silhouette edges for the light, drawn over the scene"},
    {"volumes", "the volumes' sides, translucent: front faces (+1) orange, back faces (-1) blue"},
    {"probe", "the faces the eye ray through the picked pixel crosses before the surface, with +1/-1"},
    {"shadow_mask",
     "white = lit (ambient 0.25 + light 0.75), grey = in a volume (ambient only): what the grader checks"},
};

/* Every preset keeps the eye outside all volumes: z-pass needs it (lab 07). */
static const cam_preset_t presets[] = {
    {"overview", "the casters and their shadows", {0.0f, 0.3f, -0.4f}, 20.0f, 36.0f, 6.6f, 50.0f},
    {"low", "low over the ground, across the shadows", {0.2f, 0.5f, -0.6f}, -35.0f, 16.0f, 7.5f, 55.0f},
    {"top", "straight down: overlapping shadows", {0.0f, 0.0f, -0.5f}, 0.0f, 80.0f, 8.0f, 55.0f},
    {"torus", "close to the torus: the light goes through it twice", {-0.8f, 0.8f, -1.0f}, 160.0f, 28.0f, 4.5f, 50.0f},
};

/* ---- casters --------------------------------------------------------------- */

static bool load_model(app_t *app, mesh_cpu_t *m) {
    const char *path = app_model_path(app) ? app_model_path(app) : app_asset(app, "bunny.gltf");
    if (!mesh_load_gltf(m, path)) return false;
    /* Any model stands on the ground at the bunny's place and size. */
    mesh_bounds_t b = mesh_bounds(m);
    float height = b.max[1] - b.min[1], s = height > 0.0f ? 1.5f / height : 1.0f;
    mat4 t;
    glm_scale_make(t, (vec3){s, s, s});
    glm_translate(t, (vec3){-0.5f * (b.min[0] + b.max[0]), -b.min[1], -0.5f * (b.min[2] + b.max[2])});
    mesh_transform(m, t);
    return true;
}

/* Any --model stands where the bunny stands. */
static const vol_placement_t placements[VOL_CASTERS] = {
    {{-1.7f, 0.5f, 0.5f}, 25.0f, 0.0f},    /* box */
    {{-0.6f, 0.86f, -1.5f}, 15.0f, 90.0f}, /* torus, upright */
    {{1.7f, 1.25f, -0.2f}, 0.0f, 70.0f},   /* knot */
    {{0.3f, 0.0f, 1.1f}, -30.0f, 0.0f},    /* bunny */
};

static bool build_scene(app_t *app, scene_t *scene) {
    mesh_cpu_t m;
    mat4 t;
    /* The ground receives shadows but casts none: it is not closed. */
    mesh_plane(&m, &(mesh_plane_desc_t){.size = {16.0f, 16.0f}, .segments = 8});
    glm_mat4_identity(t);
    return scene_add(scene, "ground", &m, t, (vec3){0.72f, 0.71f, 0.68f}, false) && load_model(app, &m) &&
           vol_add_caster_objects(scene, placements, &m);
}

static void update_world(app_t *app, scene_t *scene) { vol_show_casters(scene, app_params(app)); }

/* ---- the light and the probe's pixel ---------------------------------------------------------------- */

void lab06_light(const app_t *app, vol_light_t *out) {
    vol_light_from_params(app_params((app_t *)app), app_time(app), out);
}

void lab06_probe_pixel(const app_t *app, int *x, int *y) {
    int w, h;
    app_size(app, &w, &h);
    const par_set_t *p = app_params((app_t *)app);
    *x = (int)(par_f(p, "probe_x") * (float)(w - 1) + 0.5f);
    *y = (int)(par_f(p, "probe_y") * (float)(h - 1) + 0.5f);
}

LAB_WORLD(.name = "06_shadow_volumes", .title = "Lab 06 - Stencil shadow volumes (z-pass)",
          .summary = "Shadows as volumes extruded from silhouette edges, counted per pixel in the stencil buffer.",
          .params = params, .param_count = LAB_COUNT(params), .views = views, .view_count = LAB_COUNT(views),
          .presets = presets, .preset_count = LAB_COUNT(presets), .uses_model = true, .build_scene = build_scene,
          .update_world = update_world);
