/* Lab 07 — Shadow volumes, z-fail: the world the lab shows (parameters,
 * views, camera presets, the casters and receivers, the light), apart from
 * how it draws it (lab.c). The graded tests' judges link this file alone. */
#include <math.h>

#include "world.h"

static const par_def_t params[] = {
    {"method", PAR_ENUM, .def = 0, .key = 'M', .items = {"mixed", "zpass", "zfail"},
     .help = "z-pass or z-fail for every volume, or per caster where z-pass is safe (mixed)"},
    {"far_plane", PAR_ENUM, .def = 0, .key = 'F', .items = {"infinite", "finite", "depth_clamp"},
     .help = "the eye's projection: far plane at infinity, at 100 units, or at 100 with GL_DEPTH_CLAMP"},
    {"light_type", PAR_ENUM, .def = 0, .key = 'L', .items = {"point", "directional"},
     .help = "a point light at light_position, or a directional light from azimuth/elevation"},
    {"light_position", PAR_VEC3, .def3 = {0.4f, 1.45f, 5.5f}, .min = -8.0f, .max = 8.0f,
     .help = "the point light, world units: low in front, so shadows reach the far wall"},
    {"azimuth", PAR_FLOAT, .def = 20.0f, .min = 0.0f, .max = 360.0f,
     .help = "directional light: compass angle in degrees (0 = from +z, 90 = from +x)"},
    {"elevation", PAR_FLOAT, .def = 35.0f, .min = 2.0f, .max = 90.0f,
     .help = "directional light: degrees above the horizon"},
    {"animate", PAR_BOOL, .def = 0, .key = 'A', .help = "move the light around the scene"},
    {"stencil", PAR_ENUM, .def = 0, .items = {"two_pass", "single_pass"},
     .help = "two draws with culling, or one with separate front/back operations that wrap"},
    {"box", PAR_BOOL, .def = 1, .help = "the box caster"},
    {"torus", PAR_BOOL, .def = 1, .help = "the torus caster"},
    {"knot", PAR_BOOL, .def = 1, .help = "the torus-knot caster"},
    {"bunny", PAR_BOOL, .def = 1, .help = "the bunny caster"},
    {"near", PAR_FLOAT, .def = 0.1f, .min = 0.01f, .max = 2.0f, .help = "the eye's near plane distance"},
    {"scissor", PAR_BOOL, .def = 0, .key = 'S',
     .help = "point light: it reaches only light_reach units, and its stencil and lit passes are cut to the screen "
             "rectangle of that ball (light_scissor(), outlined)"},
    {"light_reach", PAR_FLOAT, .def = 5.0f, .min = 0.5f, .max = 40.0f,
     .help = "with scissor: the point light's reach, world units (its light falls to 0 there)"},
};

static const dbg_view_def_t views[] = {
    {"final", "the scene with the chosen method (mixed: per caster, listed top left)"},
    {"split", "the same frame, z-pass on the left, z-fail on the right"},
    {"counts_zpass", "stencil counts when every volume uses z-pass"},
    {"counts_zfail", "stencil counts when every volume uses z-fail"},
    {"caps", "the volumes' near caps (green), sides (orange) and far caps at infinity (magenta)"},
    {"shadow_mask", "white = lit, grey = in a volume, with the chosen method: what the grader checks"},
};

/* Camera presets for the slide's cases (with the default light). */
static const cam_preset_t presets[] = {
    {"overview", "the casters, their long shadows and the far wall", {0.5f, 0.6f, -3.0f}, 20.0f, 22.0f, 11.0f, 55.0f},
    {"eye_in_shadow",
     "the eye inside a shadow volume, looking back past the casters towards the light",
     {-0.6f, 0.7f, -3.0f},
     170.0f,
     2.0f,
     3.2f,
     70.0f},
    {"near_plane",
     "the eye just outside the box's volume, looking into it: the near plane lies inside",
     {-2.6f, 0.45f, -3.5f},
     50.0f,
     3.0f,
     0.9f,
     70.0f},
    {"far_receiver",
     "the far wall 60 units away, with the knot's shadow on it",
     {16.0f, 2.0f, -60.0f},
     18.0f,
     4.0f,
     62.0f,
     30.0f},
};

/* ---- scene ----------------------------------------------------------------------- */

static const vol_placement_t placements[VOL_CASTERS] = {
    {{-1.6f, 0.5f, 0.4f}, 25.0f, 0.0f},    /* box */
    {{-0.3f, 0.82f, -1.6f}, 10.0f, 90.0f}, /* torus, upright */
    {{1.6f, 1.3f, -0.4f}, 0.0f, 70.0f},    /* knot */
    {{0.4f, 0.0f, 1.2f}, -30.0f, 0.0f},    /* bunny */
};

static bool build_scene(app_t *app, scene_t *scene) {
    mesh_cpu_t m;
    mat4 t;
    /* Receivers: a long ground and a wall far behind the casters. */
    mesh_plane(&m, &(mesh_plane_desc_t){.size = {40.0f, 90.0f}, .segments = 8});
    glm_translate_make(t, (vec3){0.0f, 0.0f, -30.0f});
    bool ok = scene_add(scene, "ground", &m, t, (vec3){0.72f, 0.71f, 0.68f}, false) != NULL;
    mesh_plane(&m, &(mesh_plane_desc_t){.size = {120.0f, 40.0f}, .segments = 4});
    glm_translate_make(t, (vec3){0.0f, 20.0f, -62.0f});
    glm_rotate_x(t, glm_rad(90.0f), t);
    ok = ok && scene_add(scene, "far wall", &m, t, (vec3){0.62f, 0.66f, 0.72f}, false);
    if (!ok || !mesh_load_gltf(&m, app_asset(app, "bunny.gltf"))) return false;
    glm_scale_make(t, (vec3){1.2f, 1.2f, 1.2f});
    mesh_transform(&m, t);
    return vol_add_caster_objects(scene, placements, &m);
}

/* The casters shown, and the eye's near plane: both parameters. */
static void update_world(app_t *app, scene_t *scene) {
    vol_show_casters(scene, app_params(app));
    app_cam(app)->znear = par_f(app_params(app), "near");
}

mesh_bounds_t lab07_caster_bounds(const app_t *app, int i) {
    const scene_object_t *o = vol_caster_object(app_scene(app), i);
    return o ? scene_object_bounds(o) : (mesh_bounds_t){{0, 0, 0}, {0, 0, 0}};
}

void lab07_light(const app_t *app, vol_light_t *out) {
    vol_light_from_params(app_params((app_t *)app), app_time(app), out);
}

/* The near-plane rectangle of the camera, in world space. */
void lab07_near_rectangle(const app_t *app, vec3 out[4]) {
    static const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    const app_camera_t *cam = app_camera(app);
    for (int i = 0; i < 4; i++) {
        vec4 p = {corners[i][0], corners[i][1], -1.0f, 1.0f}, w;
        glm_mat4_mulv((vec4 *)cam->inv_view_proj, p, w);
        glm_vec3_scale(w, 1.0f / w[3], out[i]);
    }
}

LAB_WORLD(.name = "07_shadow_volumes_zfail", .title = "Lab 07 - Shadow volumes, z-fail",
          .summary =
              "Robust stencil shadows: capped volumes to infinity counted behind the surface (Carmack's reverse).",
          .params = params, .param_count = LAB_COUNT(params), .views = views, .view_count = LAB_COUNT(views),
          .presets = presets, .preset_count = LAB_COUNT(presets), .build_scene = build_scene,
          .update_world = update_world);
