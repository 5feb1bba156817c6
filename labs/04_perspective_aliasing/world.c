/* Lab 04 — Perspective aliasing: the world the lab shows (parameters,
 * views, camera presets, the avenue, the light), apart from how it draws it
 * (lab.c). The graded tests' judges link this file alone. */
#include "world.h"

static const par_def_t params[] = {
    {"method", PAR_ENUM, .def = M_CASCADES, .key = 'M', .items = {"uniform", "cascades", "lispsm", "both"},
     .help = "one uniform map, split cascades, a LiSPSM warp, or LiSPSM per cascade"},
    {"cascades", PAR_INT, .def = 4, .min = 1, .max = 4, .help = "number of slices (total texels stay the same)"},
    {"lambda", PAR_FLOAT, .def = 0.75f, .min = 0.0f, .max = 1.0f,
     .help = "split scheme: 0 uniform slices, 1 logarithmic"},
    {"lispsm_n", PAR_FLOAT, .def = 0.0f, .min = 0.0f, .max = 200.0f,
     .help = "LiSPSM near distance n (0 = the optimal n from the paper)"},
    {"resolution", PAR_ENUM, .def = 1, .items = {"1024", "2048", "4096"},
     .help = "texels per side of ONE map holding all the texels (cascades share them)"},
    {"stabilize", PAR_BOOL, .def = 0,
     .help = "cascades: fixed size, texel-snapped: no shimmering, but fewer useful texels"},
    {"blend", PAR_BOOL, .def = 0, .key = 'B',
     .help = "cascades: fade into the next cascade over a band before each split (shaders/cascade_blend.glsl)"},
    {"blend_band", PAR_FLOAT, .def = 0.2f, .min = 0.0f, .max = 1.0f,
     .help = "blend band: the fraction of each slice, before its far split, over which the next cascade fades in"},
    {"light_case", PAR_ENUM, .def = L_CUSTOM, .items = {"custom", "behind", "facing", "parallel"},
     .help = "custom = azimuth/elevation; or the hard cases: light behind / facing / along the view"},
    {"light_azimuth", PAR_FLOAT, .def = 120.0f, .min = 0.0f, .max = 360.0f, .help = "custom light: compass angle"},
    {"light_elevation", PAR_FLOAT, .def = 35.0f, .min = 5.0f, .max = 90.0f, .help = "custom light: elevation"},
    {"bias", PAR_FLOAT, .def = 0.0015f, .min = 0.0f, .max = 0.02f, .help = "depth bias"},
};

static const dbg_view_def_t views[] = {
    {"final", "the lit scene"},
    {"aliasing", "screen size of one shadow-map texel, in pixels (log scale): bright = blocky"},
    {"cascades", "which map each pixel uses (red, green, blue, yellow)"},
    {"shadow_maps", "the maps as the light sees them (the warped space for LiSPSM)"},
    {"texel_grid", "the shadow maps' texel grid drawn on the scene"},
    {"overview", "from above: the view frustum, its splits, and each light frustum"},
    {"shadow_mask", "1 = lit, 0 = shadow: what the grader checks"},
    {"aliasing_value", "the aliasing measure as grey, log2(pixels) + 8 over 16: what the grader reads"},
    {"blend_value", "the cascade read i and the next one's weight w, as grey (i + w + 1) / 5: what the grader reads"},
};

/* The camera stands at the start of a long avenue, looking along it. */
static const cam_preset_t presets[] = {
    {"avenue", "along the avenue, eye at standing height", {0.0f, 1.2f, -20.0f}, 0.0f, 1.5f, 24.0f, 55.0f},
    {"low", "lower, looking slightly down the avenue", {0.3f, 0.0f, -15.0f}, 8.0f, 4.0f, 16.0f, 60.0f},
};

/* ---- scene --------------------------------------------------------------- */

static void merge(mesh_cpu_t *into, mesh_cpu_t *m, vec3 at) {
    mat4 t;
    glm_translate_make(t, at);
    mesh_transform(m, t);
    mesh_append(into, m);
    mesh_free(m);
}

static bool build_scene(app_t *app, scene_t *scene) {
    /* The eye's view range, which the splits divide. */
    app_cam(app)->znear = LAB04_NEAR;
    app_cam(app)->zfar = LAB04_FAR;
    mesh_cpu_t m, pillars = {0}, posts = {0}, trees = {0};
    mat4 id = GLM_MAT4_IDENTITY_INIT, t;
    mesh_plane(&m, &(mesh_plane_desc_t){.size = {14.0f, 110.0f}, .segments = 22});
    glm_translate_make(t, (vec3){0, 0, -50.0f});
    bool ok = scene_add(scene, "ground", &m, t, (vec3){0.72f, 0.70f, 0.66f}, true);
    for (int i = 0; i < 20; i++) {
        float z = 2.0f - 5.0f * (float)i;
        for (int side = -1; side <= 1; side += 2) {
            mesh_cylinder(&m, &(mesh_cylinder_desc_t){.radius = 0.25f, .height = 3.0f, .slices = 16});
            merge(&pillars, &m, (vec3){3.2f * (float)side, 1.5f, z});
        }
        mesh_cylinder(&m, &(mesh_cylinder_desc_t){.radius = 0.12f, .height = 1.8f, .slices = 10});
        merge(&trees, &m, (vec3){1.4f, 0.9f, z - 2.5f});
        mesh_sphere(&m, &(mesh_sphere_desc_t){.radius = 0.6f, .slices = 16, .stacks = 8});
        merge(&trees, &m, (vec3){1.4f, 2.1f, z - 2.5f});
    }
    for (int i = 0; i < 50; i++) { /* a fence of thin posts: the finest shadows */
        mesh_box(&m, &(mesh_box_desc_t){.size = {0.08f, 0.9f, 0.08f}});
        merge(&posts, &m, (vec3){-1.6f, 0.45f, 1.0f - 2.0f * (float)i});
    }
    mesh_box(&m, &(mesh_box_desc_t){.size = {0.06f, 0.06f, 98.0f}});
    merge(&posts, &m, (vec3){-1.6f, 0.85f, -48.0f});
    ok = ok && scene_add(scene, "pillars", &pillars, id, (vec3){0.80f, 0.78f, 0.72f}, true);
    ok = ok && scene_add(scene, "fence", &posts, id, (vec3){0.55f, 0.38f, 0.25f}, true);
    ok = ok && scene_add(scene, "trees", &trees, id, (vec3){0.45f, 0.62f, 0.38f}, true);
    return ok;
}

void lab04_light(const par_set_t *p, vec3 dir) {
    switch (par_i(p, "light_case")) {
    /* The default camera looks along -z, and light_direction() gives the
     * direction towards the light (azimuth 0 = +z). */
    case L_BEHIND: light_direction(5.0f, 25.0f, dir); break;    /* behind the camera, shining the way it looks */
    case L_FACING: light_direction(175.0f, 30.0f, dir); break;  /* ahead, shining towards the camera */
    case L_PARALLEL: light_direction(180.0f, 8.0f, dir); break; /* almost along the view direction */
    default: light_direction(par_f(p, "light_azimuth"), par_f(p, "light_elevation"), dir); break;
    }
}

LAB_WORLD(.name = "04_perspective_aliasing", .title = "Lab 04 - Perspective aliasing",
          .summary = "Cascaded shadow maps and light-space perspective shadow maps (LiSPSM).", .params = params,
          .param_count = LAB_COUNT(params), .views = views, .view_count = LAB_COUNT(views), .presets = presets,
          .preset_count = LAB_COUNT(presets), .build_scene = build_scene);
