/* Lab 05 — Percentage-closer filtering: the world the lab shows
 * (parameters, views, camera presets, the plates, the light), apart from how
 * it draws it (lab.c). The graded tests' judges link this file alone. */
#include "world.h"

#include <string.h>

#include "shadelab/shadow.h"

static const par_def_t params[] = {
    {"method", PAR_ENUM, .def = M_GRID, .key = 'M', .items = {"hard", "hardware_2x2", "grid", "poisson", "pcss"},
     .help = "the filter: one test, hardware 2x2, N x N grid, rotated Poisson disk, PCSS"},
    {"kernel", PAR_INT, .def = 5, .min = 1, .max = 7, .help = "grid (and PCSS) kernel: N x N samples"},
    {"radius", PAR_FLOAT, .def = 1.5f, .min = 0.25f, .max = 4.0f, .help = "grid: spacing of the samples in texels"},
    {"poisson_count", PAR_INT, .def = 16, .min = 4, .max = 32, .help = "Poisson disk: number of samples"},
    {"poisson_radius", PAR_FLOAT, .def = 3.0f, .min = 0.5f, .max = 12.0f, .help = "Poisson disk: radius in texels"},
    {"light_size", PAR_FLOAT, .def = 4.0f, .min = 0.25f, .max = 12.0f,
     .help = "PCSS: the light's angular diameter in degrees (the sun is about 0.5)"},
    {"shadow_map_size", PAR_ENUM, .def = 1, .items = {"512", "1024", "2048", "4096"},
     .help = "shadow-map resolution in texels per side"},
    {"bias", PAR_FLOAT, .def = 0.004f, .min = 0.0f, .max = 0.05f, .help = "depth bias of every comparison"},
    {"pick", PAR_VEC3, .def3 = {-0.40f, 0.0f, 0.1f}, .min = -4.0f, .max = 4.0f,
     .help = "kernel_footprint: the world point looked at (default: on the middle plate's shadow edge)"},
};

static const dbg_view_def_t views[] = {
    {"final", "the lit scene with the chosen filter"},
    {"lit_fraction", "the filter's result as heat: 0 umbra (black) .. 1 lit (yellow)"},
    {"comparison", "hard | hardware 2x2 | grid | Poisson | PCSS on the same view"},
    {"kernel_footprint", "the shadow map around the picked pixel with the grid's samples: green lit, red blocked"},
    {"lit_value", "the lit fraction as grey: what the grader reads"},
};

static const cam_preset_t presets[] = {
    {"overview", "the plates and their shadows", {0.0f, 0.4f, 0.6f}, 20.0f, 38.0f, 7.5f},
    {"top", "straight down at the shadows (the grader's view)", {0.3f, 0.0f, 0.0f}, 0.0f, 89.0f, 8.5f, 40.0f},
    {"close", "close to a shadow edge", {0.2f, 0.0f, 0.9f}, 30.0f, 45.0f, 2.5f},
};

/* Three plates at different heights: penumbrae of three widths. */
const float lab05_plate_height[LAB05_PLATES] = {0.3f, 0.9f, 1.6f};
const float lab05_plate_x[LAB05_PLATES] = {-2.2f, 0.0f, 2.2f};

/* ---- scene --------------------------------------------------------------- */

static bool build_scene(app_t *app, scene_t *scene) {
    (void)app;
    mesh_cpu_t m;
    mat4 t;
    mesh_plane(&m, &(mesh_plane_desc_t){.size = {8.0f, 6.0f}, .segments = 4});
    glm_mat4_identity(t);
    bool ok = scene_add(scene, "ground", &m, t, (vec3){0.74f, 0.72f, 0.68f}, true);
    static const float colors[3][3] = {{0.80f, 0.35f, 0.25f}, {0.35f, 0.55f, 0.75f}, {0.55f, 0.70f, 0.45f}};
    for (int i = 0; i < LAB05_PLATES; i++) {
        float h = lab05_plate_height[i];
        mesh_box(&m, &(mesh_box_desc_t){.size = {1.2f, 0.02f, 1.2f}});
        glm_translate_make(t, (vec3){lab05_plate_x[i], h + 0.01f, 0.0f});
        ok = ok && scene_add(scene, "plate", &m, t, (vec3){colors[i][0], colors[i][1], colors[i][2]}, true);
        /* A thin post holds each plate up (off to the side of its shadow). */
        mesh_cylinder(&m, &(mesh_cylinder_desc_t){.radius = 0.04f, .height = h});
        glm_translate_make(t, (vec3){lab05_plate_x[i] - 0.5f, h * 0.5f, -0.5f});
        ok = ok && scene_add(scene, "post", &m, t, (vec3){0.3f, 0.3f, 0.3f}, true);
    }
    mesh_sphere(&m, &(mesh_sphere_desc_t){.radius = 0.35f, .slices = 48, .stacks = 24});
    glm_translate_make(t, (vec3){-0.9f, 0.75f, 1.9f});
    return ok && scene_add(scene, "ball", &m, t, (vec3){0.85f, 0.75f, 0.30f}, true);
}

void lab05_light(const par_set_t *p, vec3 direction, float *angular_size_deg) {
    /* High and from the side: the plates' edges along z throw penumbrae along
     * x. 20° off the x axis, so the shadow map's texel grid is not aligned
     * with the plates' edges and the hard shadow shows its stair steps. */
    light_direction(250.0f, 78.0f, direction);
    if (angular_size_deg) *angular_size_deg = par_f(p, "light_size");
}

int lab05_light_camera(const app_t *app, mat4 view, mat4 proj) {
    vec3 dir;
    lab05_light(NULL, dir, NULL);
    mesh_bounds_t bounds = scene_bounds(app_scene(app), false);
    shadow_fit_directional(dir, &bounds, view, proj);
    return 512 << par_i(app_params((app_t *)app), "shadow_map_size");
}

LAB_WORLD(.name = "05_pcf", .title = "Lab 05 - Percentage-closer filtering",
          .summary = "PCF: N x N, hardware 2x2 and Poisson kernels, and PCSS's variable penumbra.", .params = params,
          .param_count = LAB_COUNT(params), .views = views, .view_count = LAB_COUNT(views), .presets = presets,
          .preset_count = LAB_COUNT(presets), .build_scene = build_scene);

void lab05_poisson_disk(vec2 disk[LAB05_POISSON]) {
    memset(disk, 0, sizeof(vec2) * LAB05_POISSON);
    unsigned seed = 12345u;
    int n = 0;
    for (int tries = 0; n < LAB05_POISSON && tries < 100000; tries++) {
        seed = seed * 1664525u + 1013904223u;
        float x = (float)(seed >> 8) / 16777216.0f * 2.0f - 1.0f;
        seed = seed * 1664525u + 1013904223u;
        float y = (float)(seed >> 8) / 16777216.0f * 2.0f - 1.0f;
        if (x * x + y * y > 1.0f) continue;
        bool ok = true;
        for (int k = 0; k < n && ok; k++) ok = glm_vec2_distance(disk[k], (vec2){x, y}) > 0.28f;
        if (ok) glm_vec2_copy((vec2){x, y}, disk[n++]);
    }
    /* 100000 tries always fill it: the seed is fixed (checked by the tests). */
}
