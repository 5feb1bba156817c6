/* Lab 10 — Refraction: the world the lab shows (parameters, views, camera
 * presets, the glass objects, the ground and the test chart), apart from how
 * it draws it (lab.c). The graded tests' judges link this file alone. */
#include "world.h"

#include <math.h>

const float lab10_glass_centre[3] = {0.0f, 0.75f, 0.0f};
const float lab10_slab_size[3] = {1.3f, 1.3f, 0.4f};
/* The triangle's centroid sits at the origin: corner + (leg/3, -leg/3). */
const float lab10_prism_corner[2] = {-LAB10_PRISM_LEG / 3.0f, LAB10_PRISM_LEG / 3.0f};

static const par_def_t params[] = {
    {"object", PAR_ENUM, .def = OBJECT_SPHERE, .key = 'O', .items = {"sphere", "slab", "prism", "model", "water"},
     .help = "the glass: a solid sphere, a thick tilted slab, a 45-degree prism, the model (--model FILE or the "
             "bunny), or the surface of water (a plane at y = 1.2: look at it from below with the under_water camera)"},
    {"material", PAR_ENUM, .def = MATERIAL_CROWN, .key = 'M',
     .items = {"water", "crown_glass", "flint_glass", "diamond", "custom"},
     .help = "index n_d and Abbe number V: water 1.333 / 55.7, crown glass (BK7) 1.5168 / 64.17, flint glass (F2) "
             "1.620 / 36.37, diamond 2.417 / 55.3, custom: the ior and abbe parameters"},
    {"ior", PAR_FLOAT, .def = 1.5f, .min = 1.0f, .max = 2.5f,
     .help = "custom material: the index of refraction n_d (1 = air: the glass vanishes)"},
    {"abbe", PAR_FLOAT, .def = 40.0f, .min = 5.0f, .max = 90.0f,
     .help = "custom material: the Abbe number V (small = strong dispersion)"},
    {"dispersion", PAR_BOOL, .def = 0, .key = 'X',
     .help = "a different index for red, green and blue (from n_d and V: your dispersion_indices())"},
    {"fresnel", PAR_ENUM, .def = 0, .key = 'F', .items = {"exact", "schlick", "off"},
     .help = "how reflection and refraction are mixed: the exact Fresnel equations, Schlick's approximation, or "
             "refraction only (reflection still where it is total)"},
    {"interfaces", PAR_ENUM, .def = INTERFACES_TWO, .key = 'I', .items = {"single", "two"},
     .help = "single: the ray refracted at the front looks up the surroundings; two: it leaves through the back "
             "surface found in the back faces' depth and normals (image space)"},
    {"absorption", PAR_FLOAT, .def = 0.0f, .min = 0.0f, .max = 4.0f,
     .help = "going further: tinted glass, absorption per unit length (red most: a blue-green tint); two "
             "interfaces only"},
    {"yaw", PAR_FLOAT, .def = 0.0f, .min = -180.0f, .max = 180.0f,
     .help = "turns the glass about its vertical axis, degrees"},
    {"chart", PAR_BOOL, .def = 1, .key = 'G',
     .help = "the ground and the test chart behind the glass (off: the environment alone)"},
    {"channel", PAR_ENUM, .def = CHANNEL_ALL, .key = 'N', .items = {"all", "red", "green", "blue"},
     .help = "final view: all channels, or one of them as grey (what dispersion does to each)"},
    {"env", PAR_ENUM, .def = 0, .key = 'E', .items = {"courtyard", "sunrise", "interior", "studio", "night"},
     .help = "the environment (assets/env/; --env FILE replaces it)"},
    {"exposure", PAR_FLOAT, .def = 0.0f, .min = -6.0f, .max = 6.0f, .help = "EV: each step doubles the brightness"},
    {"depth", PAR_INT, .def = 6, .min = 1, .max = 12,
     .help = "reference view: the most interfaces a traced ray crosses or reflects off (internal reflections)"},
    {"gain", PAR_FLOAT, .def = 1.0f, .min = 0.25f, .max = 16.0f,
     .help = "error, deviation and Schlick views: the colour scale x gain"},
};

static const dbg_view_def_t views[] = {
    {"final", "the glass in the environment, in front of the test chart"},
    {"refraction", "the refracted direction at the front surface as colour: t * 0.5 + 0.5 (black: total reflection)"},
    {"vectors", "from a grid of points: the normal (white), the ray inside the glass (cyan) and out of it (magenta, "
                "red after a total reflection); grey: the paths your C code traces"},
    {"tir", "total internal reflection: red where it happens at the first surface, yellow at the back surface"},
    {"fresnel", "the Fresnel reflectance R at the first surface as heat (0..1), with R(angle) plotted from your C"},
    {"schlick_error", "Schlick minus exact reflectance at the first surface (blue: Schlick too low, red: too high)"},
    {"deviation", "the angle between the eye's ray and the ray that leaves the glass, degrees, as heat"},
    {"reference", "the ray-traced glass: both interfaces, internal reflections, Fresnel at every one (CPU)"},
    {"error", "the frame against the ray-traced reference, as heat: where the image-space approximation fails"},
};

static const cam_preset_t presets[] = {
    {"front", "the glass in front of the test chart", {0.0f, 0.8f, 0.0f}, 0.0f, 10.0f, 3.2f, 45.0f},
    {"side", "from the side, the chart at an angle behind the glass", {0.0f, 0.8f, -0.3f}, 35.0f, 18.0f, 3.6f, 45.0f},
    {"close", "close: the glass fills the view", {0.0f, 0.75f, 0.0f}, 10.0f, 8.0f, 1.9f, 45.0f},
    {"prism", "through the prism's front face, a little off its axis", {0.0f, 0.75f, 0.0f}, 8.0f, 4.0f, 2.6f, 40.0f},
    {"under_water",
     "below the water's surface, looking up: Snell's window",
     {0.0f, 1.2f, -0.6f},
     0.0f,
     -55.0f,
     0.9f,
     80.0f},
};

/* ---- the glass ------------------------------------------------------------------ */

/* The prism: two triangles and three rectangles, each face with its own
 * normal (flat), counter-clockwise seen from outside. */
static bool prism_mesh(mesh_cpu_t *m) {
    if (!mesh_alloc(m, 18, 24)) return false;
    const float x0 = lab10_prism_corner[0], z0 = lab10_prism_corner[1], l = LAB10_PRISM_LEG, h = LAB10_PRISM_HALF;
    const float tri[3][2] = {{x0, z0}, {x0 + l, z0}, {x0, z0 - l}};
    int v = 0, k = 0;
    /* The ends: y = +h (seen from above, counter-clockwise) and y = -h. */
    for (int end = 0; end < 2; end++) {
        float y = end ? -h : h;
        for (int c = 0; c < 3; c++) {
            /* corner -> +x leg -> -z leg turns counter-clockwise seen from +y: reversed for the bottom. */
            int i = end ? 2 - c : c;
            glm_vec3_copy((vec3){tri[i][0], y, tri[i][1]}, m->positions[v]);
            glm_vec3_copy((vec3){0, end ? -1.0f : 1.0f, 0}, m->normals[v]);
            m->indices[k++] = (uint32_t)v++;
        }
    }
    /* The sides: edge a -> b of the triangle; outward normal in xz. */
    for (int e = 0; e < 3; e++) {
        const float *a = tri[e], *b = tri[(e + 1) % 3];
        vec3 n = {-(b[1] - a[1]), 0, b[0] - a[0]}; /* edge x up: outward for a counter-clockwise outline */
        glm_vec3_normalize(n);
        int base = v;
        const float corners[4][3] = {{a[0], -h, a[1]}, {b[0], -h, b[1]}, {b[0], h, b[1]}, {a[0], h, a[1]}};
        for (int c = 0; c < 4; c++) {
            glm_vec3_copy((float *)corners[c], m->positions[v]);
            glm_vec3_copy(n, m->normals[v++]);
        }
        static const int quad[6] = {0, 1, 2, 0, 2, 3};
        for (int q = 0; q < 6; q++) m->indices[k++] = (uint32_t)(base + quad[q]);
    }
    return true;
}

bool lab10_glass_mesh(const app_t *app, mesh_cpu_t *m) {
    switch (par_i(app_params((app_t *)app), "object")) {
    case OBJECT_SLAB:
        return mesh_box(m, &(mesh_box_desc_t){.size = {lab10_slab_size[0], lab10_slab_size[1], lab10_slab_size[2]}});
    case OBJECT_PRISM: return prism_mesh(m);
    case OBJECT_WATER: return mesh_plane(m, &(mesh_plane_desc_t){.size = {14.0f, 14.0f}, .segments = 1});
    case OBJECT_MODEL: {
        const char *path = app_model_path(app) ? app_model_path(app) : app_asset(app, "bunny.gltf");
        if (!mesh_load_gltf(m, path)) return false;
        mesh_fit_centred(m, 2.0f * LAB10_SPHERE_RADIUS); /* as large as the sphere */
        return true;
    }
    default: return mesh_sphere(m, &(mesh_sphere_desc_t){.radius = LAB10_SPHERE_RADIUS, .slices = 96, .stacks = 48});
    }
}

void lab10_glass_model(const app_t *app, mat4 model) {
    par_set_t *p = app_params((app_t *)app);
    int object = par_i(p, "object");
    if (object == OBJECT_WATER) {
        glm_translate_make(model, (vec3){0.0f, LAB10_WATER_Y, 0.0f});
        return;
    }
    glm_translate_make(model, (float *)lab10_glass_centre);
    glm_rotate_y(model, glm_rad(par_f(p, "yaw")), model);
    if (object == OBJECT_SLAB) { /* tilted, so that its faces are not the view's */
        glm_rotate_y(model, glm_rad(25.0f), model);
        glm_rotate_x(model, glm_rad(-15.0f), model);
    }
}

void lab10_capture_point(const app_t *app, vec3 out) {
    mat4 model;
    lab10_glass_model(app, model);
    glm_vec3_copy(model[3], out);
}

void lab10_material(const app_t *app, float *ior, float *abbe) {
    static const float table[4][2] = {{1.333f, 55.7f}, {1.5168f, 64.17f}, {1.620f, 36.37f}, {2.417f, 55.3f}};
    par_set_t *p = app_params((app_t *)app);
    int m = par_i(p, "material");
    *ior = m == MATERIAL_CUSTOM ? par_f(p, "ior") : table[m][0];
    *abbe = m == MATERIAL_CUSTOM ? par_f(p, "abbe") : table[m][1];
}


/* ---- the scene ------------------------------------------------------------------ */

static bool build_scene(app_t *app, scene_t *scene) {
    mesh_cpu_t m;
    mat4 model;
    /* A --model is read (and refused when it cannot be used) even while
     * another object is shown, so that a bad file says so at once. */
    if (app_model_path(app) && par_i(app_params(app), "object") != OBJECT_MODEL) {
        if (!mesh_load_gltf(&m, app_model_path(app))) return false;
        mesh_free(&m);
    }
    lab10_glass_model(app, model);
    if (!lab10_glass_mesh(app, &m)) return false;
    bool ok = scene_add(scene, "glass", &m, model, (vec3){1, 1, 1}, false) != NULL;
    mesh_plane(&m, &(mesh_plane_desc_t){.size = {2 * LAB10_GROUND_HALF, 2 * LAB10_GROUND_HALF}, .segments = 4});
    glm_mat4_identity(model);
    ok = ok && scene_add(scene, "ground", &m, model, (vec3){0.62f, 0.60f, 0.56f}, false);
    /* The chart: the plane turned up to face +z. */
    mesh_plane(&m, &(mesh_plane_desc_t){.size = {2 * LAB10_CHART_HALF_W, LAB10_CHART_H}, .segments = 2});
    glm_translate_make(model, (vec3){0.0f, 0.5f * LAB10_CHART_H, LAB10_CHART_Z});
    glm_rotate_x(model, glm_rad(90.0f), model);
    ok = ok && scene_add(scene, "chart", &m, model, (vec3){0.9f, 0.9f, 0.9f}, false);
    return ok;
}

/* `yaw` turns the glass; `chart` shows or hides the ground and the chart. */
static void update_world(app_t *app, scene_t *scene) {
    lab10_glass_model(app, scene->objects[LAB10_GLASS].model);
    bool chart = par_b(app_params(app), "chart");
    scene->objects[LAB10_GROUND].hidden = scene->objects[LAB10_CHART].hidden = !chart;
}

LAB_WORLD(.name = "10_refraction", .title = "Lab 10 - Refraction",
          .summary = "Glass by environment look-ups: Snell's law, the Fresnel equations and Schlick, total internal "
                     "reflection, dispersion, and two interfaces in image space against a ray-traced reference.",
          .params = params, .param_count = LAB_COUNT(params), .views = views, .view_count = LAB_COUNT(views),
          .presets = presets, .preset_count = LAB_COUNT(presets), .uses_model = true, .uses_env = true,
          .build_scene = build_scene, .update_world = update_world);
