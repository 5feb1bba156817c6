/* Lab 09 — Reflection mapping: mirrors by cube-map look-up
 *
 * What it shows: a mirror at a point p shows what lies along the reflected
 * view ray r = 2(n.v)n - v. Reflection mapping looks r up in a cube map
 * instead of tracing it: exact when everything reflected is infinitely far
 * (the environment), wrong for what stands nearby. Four sources show how
 * far that goes: the distant environment, a cube captured once at the
 * courtyard's centre, the same box-projected onto the courtyard's walls,
 * and a cube rendered every frame from the mirror's centre. The error view
 * measures each against a ray-traced reference.
 *
 * Student code: student.c (the normal matrix, the cube's face cameras) and
 * shaders/reflect.glsl (normal, view vector, reflection, box projection).
 *
 * Controls: 1-7 views, O next mirror, M mesh density, V per-vertex /
 * per-pixel, L next look-up source, B built-in reflect, S sky, E next
 * environment, C next camera, mouse orbits, H help. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lab.h"
#include "shadelab/gl.h"
#include "shadelab/log.h"
#include "shadelab/rt.h"

#define CUBE_NEAR 0.02f
#define CUBE_FAR  60.0f
#define ENV_FACE  256 /* the environment's own cube */

static struct {
    scene_t scene;
    shd_t objects_prog, mirror_prog;
    env_sky_t sky;
    env_image_t env;
    tex_t env_cube, probe_cube, dynamic_cube;
    tex_t cube_depth; /* the cubes' depth buffer, and their framebuffer */
    fbo_t cube_fbo;
    int env_shown, mirror_object, mirror_density;
    /* What the probe was captured with: it is captured again when one changes. */
    int probe_size, probe_env;
    float probe_room_yaw;
    long frames;        /* for the dynamic cube's update rate */
    tex_t shown;        /* the reference and error views' image */
    img_t env_faces[6]; /* env_cube's faces, for the reference's rays that leave */
} state;

/* ---- cameras and the environment --------------------------------------------------- */

static void camera_of(const app_t *app, lab09_camera_t *c) {
    const app_camera_t *a = app_camera(app);
    glm_mat4_copy((vec4 *)a->view_proj, c->view_proj);
    glm_mat4_copy((vec4 *)a->inv_view_proj, c->inv_view_proj);
    glm_vec3_copy((float *)a->eye, c->eye);
}

/* The --env file or the shipped map `env` names, and its cube; on failure
 * the one shown stays. */
static bool load_env(app_t *app) {
    state.env_shown = par_i(app_params(app), "env"); /* tried once, whether or not it loads */
    if (!env_lab_cube(app, "env", 4096, ENV_FACE, &state.env, &state.env_cube)) return false;
    /* The reference reads the environment from the same cube the sky box
     * shows, so that the two differ only where the mirror is wrong. */
    bool ok = true;
    for (int f = 0; f < 6; f++) {
        img_free(&state.env_faces[f]);
        ok = ok && tex_read(&state.env_cube, f, &state.env_faces[f]);
    }
    return ok;
}

/* A new mirror mesh when the object or its density changed. */
static bool update_mirror(app_t *app) {
    par_set_t *p = app_params(app);
    if (par_i(p, "object") == state.mirror_object && par_i(p, "density") == state.mirror_density) return true;
    state.mirror_object = par_i(p, "object"), state.mirror_density = par_i(p, "density");
    mesh_cpu_t m;
    return lab09_mirror_mesh(app, &m) && scene_set_mesh(&state.scene, &state.scene.objects[LAB09_MIRROR], &m);
}

/* ---- passes ------------------------------------------------------------------------ */

/* How the passes write colour: for the display (the exposure, the filmic
 * tone map, gamma), or as radiance into a cube map, which the mirror then
 * shows for display as it shows the environment's. */
static void set_display(app_t *app, const shd_t *s, bool to_cube) {
    if (to_cube)
        env_display_uniforms(s, 0.0f, ENV_TONEMAP_NONE);
    else
        env_display_uniforms(s, par_f(app_params(app), "exposure"), ENV_TONEMAP_FILMIC);
}

/* The ordinary objects and the courtyard: everything but the mirror. */
static void draw_objects(app_t *app, const scene_t *scene, const float *view_proj, bool to_cube) {
    glEnable(GL_DEPTH_TEST);
    shd_use(&state.objects_prog);
    shd_set_mat4(&state.objects_prog, "u_view_proj", view_proj);
    set_display(app, &state.objects_prog, to_cube);
    scene_t *s = (scene_t *)scene;
    bool hidden = scene == &state.scene && s->objects[LAB09_MIRROR].hidden;
    if (scene == &state.scene) s->objects[LAB09_MIRROR].hidden = true;
    scene_draw(s, &state.objects_prog, false);
    if (scene == &state.scene) s->objects[LAB09_MIRROR].hidden = hidden;
}

/* The environment behind everything drawn (the `sky` parameter decides
 * only for the display: the cubes always hold it). */
static void draw_sky(app_t *app, const float *inv_view_proj, bool to_cube) {
    env_sky_draw(&state.sky, &(env_sky_draw_t){.cube = &state.env_cube,
                                               .inv_view_proj = inv_view_proj,
                                               .exposure = to_cube ? 0.0f : par_f(app_params(app), "exposure"),
                                               .tonemap = to_cube ? ENV_TONEMAP_NONE : ENV_TONEMAP_FILMIC});
}

bool lab09_render_cube(app_t *app, const scene_t *scene, const vec3 centre, int size, bool sky, tex_t *cube) {
    if (cube->id && cube->width != size) tex_destroy(cube);
    if (!cube->id && !tex_create(cube, &(tex_desc_t){.kind = TEX_CUBE, .width = size, .format = GL_RGBA16F}))
        return false;
    /* One depth buffer and framebuffer per face size, kept between updates. */
    bool ok = state.cube_depth.id && state.cube_depth.width == size;
    if (!ok) {
        fbo_destroy(&state.cube_fbo);
        tex_destroy(&state.cube_depth);
        ok = tex_create(&state.cube_depth, &(tex_desc_t){.kind = TEX_DEPTH, .width = size, .height = size}) &&
             fbo_create(&state.cube_fbo, &(fbo_desc_t){.color = cube, .depth = &state.cube_depth});
    }
    for (int f = 0; ok && f < 6; f++) {
        ok = fbo_attach(&state.cube_fbo, &(fbo_desc_t){.color = cube, .depth = &state.cube_depth, .face = f});
        fbo_bind(&state.cube_fbo);
        glClearColor(0.02f, 0.02f, 0.03f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        mat4 view, proj, vp, inv;
        cube_face_camera(f, centre, CUBE_NEAR, CUBE_FAR, view, proj);
        glm_mat4_mul(proj, view, vp);
        glm_mat4_inv(vp, inv);
        draw_objects(app, scene, (const float *)vp, true);
        if (sky) draw_sky(app, (const float *)inv, true);
    }
    glBindTexture(GL_TEXTURE_CUBE_MAP, cube->id);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glGenerateMipmap(GL_TEXTURE_CUBE_MAP);
    glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
    app_bind_target(app);
    return ok;
}

/* The probe at the courtyard's centre: captured again when what it shows
 * changed (size, environment, the walls' turn). The cubes always hold the
 * sky: `sky` only hides the sky box behind the scene. */
static void update_probe(app_t *app) {
    par_set_t *p = app_params(app);
    int size = lab09_cube_size(app);
    if (state.probe_cube.id && state.probe_size == size && state.probe_env == state.env_shown &&
        state.probe_room_yaw == par_f(p, "room_yaw"))
        return;
    app_pass_begin(app, "probe cube (6 faces)");
    lab09_render_cube(app, &state.scene, lab09_probe, size, true, &state.probe_cube);
    app_pass_end(app);
    state.probe_size = size, state.probe_env = state.env_shown, state.probe_room_yaw = par_f(p, "room_yaw");
}

/* The dynamic cube from the mirror's centre, every `update`-th frame (and
 * every frame of --bench, which times it). */
static void update_dynamic(app_t *app) {
    par_set_t *p = app_params(app);
    bool due = state.frames++ % par_i(p, "update") == 0 || app_benching(app);
    if (state.dynamic_cube.id && state.dynamic_cube.width == lab09_cube_size(app) && !due) return;
    app_pass_begin(app, "dynamic cube (6 faces)");
    lab09_render_cube(app, &state.scene, state.scene.objects[LAB09_MIRROR].model[3], lab09_cube_size(app), true,
                      &state.dynamic_cube);
    app_pass_end(app);
}

static const tex_t *source_cube(app_t *app) {
    switch (par_i(app_params(app), "source")) {
    case SOURCE_PROBE:
    case SOURCE_BOX: return &state.probe_cube;
    case SOURCE_DYNAMIC: return &state.dynamic_cube;
    default: return &state.env_cube;
    }
}

void lab09_draw_mirror(app_t *app, const lab09_camera_t *cam, const tex_t *cube, int output, float lod) {
    par_set_t *p = app_params(app);
    const shd_t *s = &state.mirror_prog;
    const scene_object_t *o = &state.scene.objects[LAB09_MIRROR];
    mat3 nm, axes;
    normal_matrix(o->model, nm);
    lab09_room(app, axes);
    int box = par_i(p, "source") == SOURCE_BOX ? (par_f(p, "room_yaw") != 0.0f ? 2 : 1) : 0;
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    shd_use(s);
    tex_bind(cube ? cube : source_cube(app), 0);
    shd_set_int(s, "u_cube", 0);
    shd_set_mat4(s, "u_model", (const float *)o->model);
    shd_set_mat3(s, "u_normal_matrix", (const float *)nm);
    shd_set_mat4(s, "u_view_proj", (const float *)cam->view_proj);
    shd_set_vec3(s, "u_eye", cam->eye);
    shd_set_float(s, "u_lod", lod);
    shd_set_int(s, "u_per_vertex", par_i(p, "shading") == SHADING_PER_VERTEX);
    shd_set_int(s, "u_builtin", par_b(p, "builtin"));
    shd_set_int(s, "u_box", box);
    shd_set_vec3(s, "u_box_min", lab09_box_min);
    shd_set_vec3(s, "u_box_max", lab09_box_max);
    shd_set_mat3(s, "u_box_axes", (const float *)axes);
    shd_set_vec3(s, "u_probe", lab09_probe);
    shd_set_int(s, "u_output", output);
    shd_set_float(s, "u_gain", par_f(p, "gain"));
    set_display(app, s, false);
    mesh_draw(&o->gpu);
    glDisable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
}

/* The frame as the final view shows it, through camera c; `output` picks
 * what the mirror writes. */
static void draw_scene(app_t *app, const lab09_camera_t *c, int output) {
    glClearColor(0.05f, 0.05f, 0.07f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    draw_objects(app, &state.scene, (const float *)c->view_proj, false);
    lab09_draw_mirror(app, c, NULL, output, -1.0f);
    if (par_b(app_params(app), "sky")) draw_sky(app, (const float *)c->inv_view_proj, false);
}

/* ---- off-screen frames ------------------------------------------------------------- */

typedef struct offscreen_t {
    app_t *app;
    const lab09_camera_t *camera;
    bool whole;
    int output;
} offscreen_t;

static void draw_offscreen(void *user) {
    const offscreen_t *o = user;
    if (o->whole)
        draw_scene(o->app, o->camera, o->output);
    else
        lab09_draw_mirror(o->app, o->camera, NULL, o->output, -1.0f);
}

/* The frame (whole: objects, mirror, sky; else the mirror alone on a
 * zero background) at w x h through camera c, read back. */
static bool render_offscreen(app_t *app, const lab09_camera_t *c, int w, int h, bool whole, int output, img_t *out) {
    offscreen_t o = {app, c, whole, output};
    bool ok = fbo_draw_to_image(w, h, draw_offscreen, &o, out);
    app_bind_target(app);
    return ok;
}

/* ---- the ray-traced reference ------------------------------------------------------ */

/* The environment in direction d from env_cube's level 0. */
static void env_at(const vec3 d, vec3 out) { env_faces_lookup(state.env_faces, d, out); }

/* Radiance along the ray o + t d: the mirror reflects (up to 4 times, the
 * true mirror rays, itself included), the other objects are shaded as
 * objects.frag shades them, and rays that leave reach the environment. */
static void trace(rt_scene_t *rt, const vec3 o, const vec3 d, int bounces, vec3 out) {
    rt_hit_t hit;
    if (!rt_trace(rt, o, d, 1e-4f, INFINITY, &hit)) {
        env_at(d, out);
        return;
    }
    if (hit.object != LAB09_MIRROR) {
        lab09_shade(hit.albedo, hit.position, hit.normal, out);
        return;
    }
    if (bounces == 4) {
        glm_vec3_zero(out);
        return;
    }
    vec3 v, r, from;
    glm_vec3_negate_to((float *)d, v);
    glm_vec3_normalize(v);
    float nv = glm_vec3_dot(hit.normal, v);
    if (nv < 0) { /* the same rule as the lab's for normals facing away */
        glm_vec3_muladds(hit.normal, -nv, v);
        glm_vec3_normalize(v);
        nv = 0;
    }
    glm_vec3_scale(hit.normal, 2.0f * nv, r);
    glm_vec3_sub(r, v, r);
    glm_vec3_copy(hit.position, from);
    glm_vec3_muladds(hit.face_normal, glm_vec3_dot(hit.face_normal, r) >= 0 ? 1e-3f : -1e-3f, from);
    trace(rt, from, r, bounces + 1, out);
}

/* The reference frame at w x h as display colours (RGB). */
static bool reference_frame(app_t *app, const lab09_camera_t *c, int w, int h, img_t *out) {
    rt_scene_t *rt = rt_create_scene(&state.scene, false);
    if (!rt || !img_alloc(out, w, h, 3)) {
        rt_destroy(rt);
        return false;
    }
    par_set_t *p = app_params(app);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            vec3 far, d, radiance, *px = (vec3 *)img_px(out, x, y);
            rt_unproject(c->inv_view_proj, x, y, 1.0f, w, h, far);
            glm_vec3_sub(far, (float *)c->eye, d);
            glm_vec3_normalize(d);
            rt_hit_t hit;
            if (!par_b(p, "sky") && !rt_trace(rt, c->eye, d, 1e-4f, INFINITY, &hit)) {
                glm_vec3_copy((vec3){0.05f, 0.05f, 0.07f}, *px); /* the clear colour, already for display */
                continue;
            }
            trace(rt, c->eye, d, 0, radiance);
            env_display(radiance, par_f(p, "exposure"), ENV_TONEMAP_FILMIC, *px);
        }
    rt_destroy(rt);
    return true;
}

/* The reference view, or the error view: the frame against the
 * reference, at half the size (the CPU traces every pixel each frame). */
static void draw_reference(app_t *app, bool error, int w, int h) {
    lab09_camera_t c;
    camera_of(app, &c);
    int rw = w / 2 > 1 ? w / 2 : 1, rh = h / 2 > 1 ? h / 2 : 1;
    img_t ref = {0}, frame = {0};
    bool ok = reference_frame(app, &c, rw, rh, &ref);
    if (ok && error) ok = render_offscreen(app, &c, rw, rh, true, OUTPUT_DISPLAY, &frame);
    if (ok)
        ok = dbg_show_reference(app_dbg(app), &state.shown, &ref, error ? &frame : NULL,
                                0.25f / par_f(app_params(app), "gain"), (dbg_rect_t){0, 0, w, h});
    img_free(&ref);
    img_free(&frame);
}

/* ---- the vectors view -------------------------------------------------------------- */

/* An observer beside the eye: the eye camera's orbit turned 70 degrees
 * about its target and pulled back, so that v, n and r stand out in 3D
 * instead of pointing at the viewer. */
static void observer_of(app_t *app, lab09_camera_t *c) {
    app_camera_t seen;
    app_observer(app, 70.0f, 15.0f, 1.35f, &seen);
    glm_mat4_copy(seen.view_proj, c->view_proj);
    glm_mat4_copy(seen.inv_view_proj, c->inv_view_proj);
    glm_vec3_copy(seen.eye, c->eye);
}

/* The mirror seen by the eye at a coarse grid of pixels (one sample
 * each): its position, and your normal, view vector and reflection there,
 * drawn from the observer with the eye's frustum. */
static void draw_vectors(app_t *app, int w, int h) {
    lab09_camera_t eye, seen;
    camera_of(app, &eye);
    observer_of(app, &seen);
    draw_scene(app, &seen, OUTPUT_DISPLAY);
    int gw = 20, gh = gw * h / w > 1 ? gw * h / w : 1;
    static const int outputs[4] = {OUTPUT_POSITION, OUTPUT_NORMAL, OUTPUT_VIEW, OUTPUT_REFLECTION};
    img_t grid[4] = {{0}};
    bool ok = true;
    for (int k = 0; k < 4 && ok; k++) ok = render_offscreen(app, &eye, gw, gh, false, outputs[k], &grid[k]);
    app_bind_target(app);
    dbg_t *dbg = app_dbg(app);
    static const vec3 colors[3] = {{1.0f, 1.0f, 1.0f}, {1.0f, 0.85f, 0.2f}, {0.3f, 0.95f, 1.0f}};
    static const float lengths[3] = {0.3f, 0.3f, 0.45f};
    for (int i = 0; ok && i < gw * gh; i++) {
        if (grid[0].data[4 * i + 3] < 0.5f) continue; /* not the mirror */
        const float *p = &grid[0].data[4 * i];
        for (int k = 1; k < 4; k++) {
            vec3 tip;
            glm_vec3_copy((float *)p, tip);
            glm_vec3_muladds(&grid[k].data[4 * i], lengths[k - 1], tip);
            dbg_line(dbg, p, tip, colors[k - 1]);
        }
    }
    mat4 eye_frustum; /* the eye's frustum, cut short */
    mat4 near_proj;
    const app_camera_t *a = app_camera(app);
    glm_perspective(glm_rad(app_cam(app)->fov_y > 0 ? app_cam(app)->fov_y : 45.0f), (float)w / (float)h, 0.05f, 0.6f,
                    near_proj);
    glm_mat4_mul(near_proj, (vec4 *)a->view, eye_frustum);
    glm_mat4_inv(eye_frustum, eye_frustum);
    dbg_frustum(dbg, eye_frustum, (vec3){1.0f, 0.85f, 0.2f});
    dbg_flush_lines(dbg, seen.view_proj, false);
    for (int k = 0; k < 4; k++) img_free(&grid[k]);
    dbg_text(dbg, 12, h - 28, 1.5f, colors[0], "n normal");
    dbg_text(dbg, 132, h - 28, 1.5f, colors[1], "v view vector (to the eye, its frustum in yellow)");
    dbg_text(dbg, 12, h - 50, 1.5f, colors[2], "r reflection, seen from beside the eye");
}

/* ---- lab --------------------------------------------------------------------------- */

enum { VIEW_FINAL, VIEW_REFLECTION, VIEW_VECTORS, VIEW_FACE, VIEW_VERTEX_VS_PIXEL, VIEW_REFERENCE, VIEW_ERROR };

static bool init(app_t *app) {
    memset(&state, 0, sizeof state);
    state.mirror_object = state.mirror_density = -1;
    if (!app_build_scene(app, &state.scene)) return false;
    state.mirror_object = par_i(app_params(app), "object"), state.mirror_density = par_i(app_params(app), "density");
    bool ok = app_shader(app, &state.objects_prog, "world.vert", "objects.frag", NULL) &&
              app_shader(app, &state.mirror_prog, "mirror.vert", "mirror.frag", NULL) &&
              app_shader(app, &state.sky.prog, "env_sky.vert", "env_sky.frag", NULL);
    return ok && load_env(app);
}

static void frame(app_t *app) {
    par_set_t *p = app_params(app);
    if (!app_env_path(app) && par_i(p, "env") != state.env_shown && !load_env(app))
        log_error("the environment could not be loaded; the last one stays");
    if (!update_mirror(app)) log_error("the mirror could not be built; the last one stays");
    int source = par_i(p, "source");
    if (source == SOURCE_PROBE || source == SOURCE_BOX) update_probe(app);
    if (source == SOURCE_DYNAMIC) update_dynamic(app);
    app_bind_target(app);
    int w, h;
    app_size(app, &w, &h);
    lab09_camera_t c;
    camera_of(app, &c);
    if (app_baseline_begin(app)) { /* what the ratios of --bench refer to: the courtyard alone */
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        draw_objects(app, &state.scene, (const float *)c.view_proj, false);
        app_baseline_end(app);
    }
    int view = app_view(app);
    static const int outputs[] = {OUTPUT_DISPLAY, OUTPUT_REFLECTION_COLOR, OUTPUT_DISPLAY, OUTPUT_FACE,
                                  OUTPUT_VERTEX_VS_PIXEL};
    if (view == VIEW_REFERENCE || view == VIEW_ERROR || view == VIEW_VECTORS) {
        app_pass_begin(app, view == VIEW_VECTORS ? "vectors" : "ray-traced reference (CPU)");
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        if (view == VIEW_VECTORS)
            draw_vectors(app, w, h);
        else
            draw_reference(app, view == VIEW_ERROR, w, h);
    } else { /* draw_scene's three parts, each timed by --bench */
        app_pass_begin(app, "courtyard");
        glClearColor(0.05f, 0.05f, 0.07f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        draw_objects(app, &state.scene, (const float *)c.view_proj, false);
        app_pass_end(app);
        app_pass_begin(app, "mirror");
        lab09_draw_mirror(app, &c, NULL, outputs[view], -1.0f);
        app_pass_end(app);
        app_pass_begin(app, "sky box and labels");
        if (par_b(p, "sky")) draw_sky(app, (const float *)c.inv_view_proj, false);
    }
    dbg_t *dbg = app_dbg(app);
    if (view == VIEW_REFLECTION)
        dbg_text(dbg, 12, h - 28, 1.5f, (vec3){1, 1, 1}, "r * 0.5 + 0.5: +x red, +y green, +z blue, 0 grey");
    if (view == VIEW_VERTEX_VS_PIXEL)
        dbg_legend(dbg, (dbg_rect_t){w - 280, h - 50, 240, 14}, DBG_CMAP_HEAT, 0.0f, 5.0f / par_f(p, "gain"),
                   "angle, degrees");
    if (view == VIEW_ERROR || view == VIEW_REFERENCE || view == VIEW_FINAL) {
        static const char *const names[] = {"environment", "probe", "box-projected probe", "dynamic cube"};
        char label[96];
        snprintf(label, sizeof label, "%s%s",
                 view == VIEW_REFERENCE ? "ray traced" : "source: ", view == VIEW_REFERENCE ? "" : names[source]);
        dbg_text(dbg, 12, 12, 1.5f, (vec3){1, 1, 1}, label);
    }
    app_pass_end(app);
}

/* --report: the dynamic cube's update (six faces) at each size. */
static void report(app_t *app, FILE *out) {
    fprintf(out, "| face size | six faces ms | per face ms |\n|---|---|---|\n");
    const float *centre = state.scene.objects[LAB09_MIRROR].model[3];
    for (int s = 0; s < 4; s++) {
        int size = 64 << s;
        lab09_render_cube(app, &state.scene, centre, size, true, &state.dynamic_cube); /* warm-up */
        glFinish();
        double t0 = app_clock_seconds();
        for (int k = 0; k < 3; k++) lab09_render_cube(app, &state.scene, centre, size, true, &state.dynamic_cube);
        glFinish();
        double ms = 1000.0 * (app_clock_seconds() - t0) / 3.0;
        fprintf(out, "| %d | %.1f | %.1f |\n", size, ms, ms / 6.0);
    }
}

static void cleanup(app_t *app) {
    (void)app;
    scene_destroy(&state.scene);
    shd_destroy(&state.objects_prog);
    shd_destroy(&state.mirror_prog);
    env_sky_destroy(&state.sky);
    tex_destroy(&state.env_cube);
    tex_destroy(&state.probe_cube);
    tex_destroy(&state.dynamic_cube);
    fbo_destroy(&state.cube_fbo);
    tex_destroy(&state.cube_depth);
    tex_destroy(&state.shown);
    env_free(&state.env);
    for (int f = 0; f < 6; f++) img_free(&state.env_faces[f]);
}

LAB_MAIN(.init = init, .frame = frame, .cleanup = cleanup, .report = report);
