/* Lab 11 — Irradiance environment maps: the world the lab shows
 * (parameters, views, camera presets, the objects), apart from how it
 * draws it (lab.c). The graded tests' judges link this file alone. */
#include "world.h"

#include <math.h>

const float lab11_sphere_albedo[LAB11_SPHERES][3] = {
    {0.80f, 0.80f, 0.80f}, /* matte white */
    {0.78f, 0.36f, 0.22f}, /* terracotta */
    {0.20f, 0.52f, 0.58f}, /* teal */
    {0.95f, 0.93f, 0.88f}, /* glossy silver */
    {1.00f, 0.77f, 0.34f}, /* glossy gold */
};

static const par_def_t params[] = {
    {"object", PAR_ENUM, .def = OBJECT_SPHERES, .key = 'O', .items = {"spheres", "bunny", "model"},
     .help = "what is lit: five spheres in a row (three matte, two glossy), the bunny, or the model (--model FILE)"},
    {"method", PAR_ENUM, .def = METHOD_MAP, .key = 'M', .items = {"map", "sh9", "sh"},
     .help = "the diffuse irradiance: the brute-force irradiance map (your irradiance_at), nine SH coefficients "
             "(your project_sh and irradiance_sh9), or `bands` bands through your cosine_band (going further)"},
    {"bands", PAR_INT, .def = 3, .min = 2, .max = 5,
     .help = "method sh: the SH bands kept (2 = 4 coefficients ... 5 = 25; 3 is SH9 again)"},
    {"window", PAR_BOOL, .def = 0, .key = 'W', .help = "method sh: Hann windowing of the bands, against ringing"},
    {"input", PAR_ENUM, .def = 2, .items = {"8", "16", "32", "64"},
     .help = "texels per side of the environment the brute force sums over (downsampled: the cost grows as its "
             "square times the map's)"},
    {"map_size", PAR_ENUM, .def = 2, .items = {"8", "16", "32", "64"},
     .help = "texels per side of the irradiance map (brute force)"},
    {"roughness", PAR_FLOAT, .def = 0.25f, .min = 0.0f, .max = 1.0f,
     .help = "glossy objects: 0 a mirror .. 1 nearly diffuse; the Phong exponent is 2 / r^2 - 2"},
    {"finish", PAR_ENUM, .def = FINISH_MATTE, .key = 'F', .items = {"matte", "glossy"},
     .help = "the bunny and the model: diffuse, or glossy (the spheres have both)"},
    {"spin", PAR_FLOAT, .def = 20.0f, .min = -180.0f, .max = 180.0f,
     .help = "the objects turn about their vertical axes, degrees per second"},
    {"yaw", PAR_FLOAT, .def = 0.0f, .min = -180.0f, .max = 180.0f,
     .help = "the objects' starting turn about their vertical axes, degrees"},
    {"lighting", PAR_ENUM, .def = LIGHTING_ENVIRONMENT, .key = 'L', .items = {"environment", "directional", "both"},
     .help = "the light: the environment, a single directional light from its brightest direction (the slide's "
             "comparison), or both"},
    {"env", PAR_ENUM, .def = 0, .key = 'E', .items = {"courtyard", "sunrise", "interior", "studio", "night"},
     .help = "the environment (assets/env/; --env FILE replaces it)"},
    {"exposure", PAR_FLOAT, .def = 0.0f, .min = -6.0f, .max = 6.0f, .help = "EV: each step doubles the brightness"},
    {"range", PAR_FLOAT, .def = 10.0f, .min = 0.5f, .max = 50.0f,
     .help = "difference views: the colour scale's end, in % of the brute-force irradiance's maximum"},
    {"threads", PAR_INT, .def = 0, .min = 0, .max = 16,
     .help = "threads for the brute force and the glossy prefilter (0 = one per core)"},
};

static const dbg_view_def_t views[] = {
    {"final", "the objects lit by the environment (method: map, sh9 or sh), in front of it"},
    {"maps", "unfolded cubes: the environment, its irradiance map (brute force) and the SH reconstruction (SH9, "
             "or the sh method's bands)"},
    {"difference", "SH minus brute-force irradiance, unfolded, as signed heat in % of the brute force's maximum"},
    {"coefficients",
     "the nine SH coefficients as bars per channel, and the nine basis functions on discs seen from +z"},
    {"light_vs_env", "the same objects under one directional light (left) and under the environment (right)"},
    {"glossy", "the glossy chain: the environment and its five Phong-filtered levels, unfolded"},
    {"normals", "the world normal on the objects as colour: n * 0.5 + 0.5"},
    {"irradiance", "the irradiance on the objects, E / pi (a white matte surface), by the chosen method"},
    {"object_error", "on the objects: SH (SH9, or the sh method's bands) minus the brute-force map, signed heat in % "
                     "of the map's maximum"},
};

static const cam_preset_t presets[] = {
    {"row", "the five spheres", {0.0f, 0.0f, 0.0f}, 0.0f, 8.0f, 6.2f, 40.0f},
    {"close", "close to the white sphere", {-2.2f, 0.0f, 0.0f}, 20.0f, 10.0f, 2.0f, 40.0f},
    {"above",
     "from above and behind the spheres: the side the courtyard's sun lights",
     {0.0f, 0.0f, 0.0f},
     150.0f,
     35.0f,
     6.5f,
     40.0f},
};

float lab11_glossy_exponent(int level) {
    return level < 1 ? INFINITY : powf(4.0f, (float)(LAB11_GLOSSY_LEVELS - 1 - level));
}

int lab11_input_size(const app_t *app) { return 8 << par_i(app_params((app_t *)app), "input"); }
int lab11_map_size(const app_t *app) { return 8 << par_i(app_params((app_t *)app), "map_size"); }

void lab11_object_model(const app_t *app, int k, double seconds, mat4 model) {
    par_set_t *p = app_params((app_t *)app);
    float x = par_i(p, "object") == OBJECT_SPHERES ? LAB11_SPHERE_GAP * ((float)k - 0.5f * (LAB11_SPHERES - 1)) : 0.0f;
    double degrees = fmod((double)par_f(p, "yaw") + (double)par_f(p, "spin") * seconds, 360.0);
    glm_translate_make(model, (vec3){x, 0.0f, 0.0f});
    glm_rotate_y(model, glm_rad((float)degrees), model);
}

bool lab11_object_glossy(const app_t *app, int k) {
    par_set_t *p = app_params((app_t *)app);
    if (par_i(p, "object") == OBJECT_SPHERES) return k >= LAB11_GLOSSY_FIRST;
    return par_i(p, "finish") == FINISH_GLOSSY;
}

static bool build_scene(app_t *app, scene_t *scene) {
    mesh_cpu_t m;
    mat4 model;
    par_set_t *p = app_params(app);
    int object = par_i(p, "object");
    /* A --model is read (and refused when it cannot be used) even while
     * another object is shown, so that a bad file says so at once. */
    if (app_model_path(app) && object != OBJECT_MODEL) {
        if (!mesh_load_gltf(&m, app_model_path(app))) return false;
        mesh_free(&m);
    }
    if (object == OBJECT_SPHERES) {
        bool ok = true;
        for (int k = 0; k < LAB11_SPHERES && ok; k++) {
            ok = mesh_sphere(&m, &(mesh_sphere_desc_t){.radius = LAB11_SPHERE_RADIUS, .slices = 64, .stacks = 32});
            lab11_object_model(app, k, 0.0, model);
            ok = ok && scene_add(scene, "sphere", &m, model, lab11_sphere_albedo[k], false) != NULL;
        }
        return ok;
    }
    const char *path =
        object == OBJECT_MODEL && app_model_path(app) ? app_model_path(app) : app_asset(app, "bunny.gltf");
    if (!mesh_load_gltf(&m, path)) return false;
    mesh_fit_centred(&m, 2.6f);
    lab11_object_model(app, 0, 0.0, model);
    return scene_add(scene, object == OBJECT_MODEL ? "model" : "bunny", &m, model, lab11_sphere_albedo[0], false) !=
           NULL;
}

/* The objects turn with `yaw` and `spin`. */
static void update_world(app_t *app, scene_t *scene) {
    for (int k = 0; k < scene->count; k++) lab11_object_model(app, k, app_time(app), scene->objects[k].model);
}

LAB_WORLD(.name = "11_irradiance_maps", .title = "Lab 11 - Irradiance environment maps",
          .summary = "Diffuse and glossy objects lit by a whole environment: the brute-force irradiance map, nine "
                     "spherical-harmonic coefficients (Ramamoorthi & Hanrahan), and a glossy prefilter in the mips.",
          .params = params, .param_count = LAB_COUNT(params), .views = views, .view_count = LAB_COUNT(views),
          .presets = presets, .preset_count = LAB_COUNT(presets), .uses_model = true, .uses_env = true,
          .build_scene = build_scene, .update_world = update_world);
