/* Lab 07 — Shadow volumes, z-fail: the eye in shadow and the near plane
 *
 * What it shows: z-pass counts the volume faces between the near plane and
 * the visible surface. When the eye sits inside a volume, or the near plane
 * cuts one, faces that should count are missing and whole regions of the
 * image flip between lit and shadowed. Z-fail ("Carmack's reverse") counts
 * the faces behind the surface instead — back faces +1, front faces -1
 * where the depth test fails — which the near plane cannot clip. It needs
 * closed volumes (caps at both ends) and ends that are never clipped either:
 * extrusion to infinity (w = 0) with a projection whose far plane is at
 * infinity. Mixed mode picks, per caster, the cheaper z-pass where it is safe.
 *
 * Student code: student.c — caps, extrusion to infinity, the infinite
 * projection, the z-fail pass and the mixed-mode decision.
 *
 * Controls: 1-6 views, M method, L light type, F far plane, A animate,
 * mouse orbits, H help. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lab.h"
#include "shadelab/gl.h"
#include "shadelab/ui.h"

enum { VIEW_FINAL, VIEW_SPLIT, VIEW_COUNTS_ZPASS, VIEW_COUNTS_ZFAIL, VIEW_CAPS, VIEW_MASK };
enum { METHOD_MIXED, METHOD_ZPASS, METHOD_ZFAIL };

static struct {
    scene_t scene;
    vol_caster_t casters[VOL_CASTERS];
    bool zfail[VOL_CASTERS]; /* this frame's choice per caster */
    /* Per caster, in the frame's buffer: sides, then the near cap, then the far cap. */
    int sides[VOL_CASTERS], near_caps[VOL_CASTERS], far_caps[VOL_CASTERS];
    vec4 *vertices;
    int vertex_count;
    vol_buffer_t buffer;
    shd_t scene_prog, volume_prog;
    vol_light_t light;
} state;

/* ---- the camera ----------------------------------------------------------------- */

/* The projection the parameter asks for, installed as the frame's camera
 * (so the oracles unproject through it too). */
static void set_projection(app_t *app) {
    const par_set_t *p = app_params(app);
    cam_t *cam = app_cam(app); /* its near plane: update_world */
    int w, h;
    app_size(app, &w, &h);
    float aspect = (float)w / (float)(h > 0 ? h : 1);
    mat4 proj;
    int far_plane = par_i(p, "far_plane");
    if (far_plane == 0)
        infinite_perspective(glm_rad(cam->fov_y > 0 ? cam->fov_y : 45.0f), aspect, cam->znear, proj);
    else
        glm_perspective(glm_rad(cam->fov_y > 0 ? cam->fov_y : 45.0f), aspect, cam->znear, LAB07_FINITE_FAR, proj);
    app_set_projection(app, proj, far_plane == 0 ? INFINITY : LAB07_FINITE_FAR);
}

/* ---- volumes (CPU, every frame) ------------------------------------------------------ */

static void update_volumes(app_t *app) {
    const par_set_t *p = app_params(app);
    int method = par_i(p, "method");
    vec3 near[4];
    lab07_near_rectangle(app, near);
    app_pass_begin(app, "silhouettes, sides, caps (CPU)");
    int n = 0;
    for (int i = 0; i < VOL_CASTERS; i++) {
        vol_caster_t *c = &state.casters[i];
        int tris = c->mesh.index_count / 3;
        if (c->object->hidden) {
            c->first_vertex = n;
            c->vertex_count = state.sides[i] = state.near_caps[i] = state.far_caps[i] = 0;
            state.zfail[i] = false;
            continue;
        }
        c->silhouette_count = vol_find_silhouette(&c->mesh, &c->adj, &state.light, c->silhouette);
        c->first_vertex = n;
        state.sides[i] = vol_checked_count(
            extrude_to_infinity(&c->mesh, c->silhouette, c->silhouette_count, &state.light, state.vertices + n),
            VOL_VERTICES_PER_EDGE * c->silhouette_count, "extrude_to_infinity()");
        n += state.sides[i];
        state.near_caps[i] =
            vol_checked_count(near_cap(&c->mesh, &state.light, state.vertices + n), 3 * tris, "near_cap()");
        n += state.near_caps[i];
        state.far_caps[i] =
            vol_checked_count(far_cap(&c->mesh, &state.light, state.vertices + n), 3 * tris, "far_cap()");
        n += state.far_caps[i];
        c->vertex_count = n - c->first_vertex;
        mesh_bounds_t bounds = mesh_bounds(&c->mesh);
        state.zfail[i] = method == METHOD_ZFAIL ||
                         (method == METHOD_MIXED && needs_zfail(&bounds, &state.light, app_camera(app)->eye, near));
    }
    state.vertex_count = n;
    app_pass_end(app);
    vol_buffer_upload(&state.buffer, (const float *)state.vertices, n);
}

/* A caster's volume in the frame's buffer: part 0 sides, 1 near cap, 2 far cap. */
static const vec4 *volume_part(int caster, int part, int *count) {
    const vol_caster_t *c = &state.casters[caster];
    int first = c->first_vertex;
    if (part > 0) first += state.sides[caster];
    if (part > 1) first += state.near_caps[caster];
    *count = part == 0 ? state.sides[caster] : part == 1 ? state.near_caps[caster] : state.far_caps[caster];
    return state.vertices + first;
}

/* ---- passes ----------------------------------------------------------------------- */

static void draw_scene(app_t *app, int mode) {
    const app_camera_t *cam = app_camera(app);
    vol_draw_scene(&state.scene, &state.scene_prog, mode, cam->view_proj, &state.light, cam->eye);
}

/* Which volumes a stencil draw covers: those of casters counted with z-fail
 * (with their caps) or with z-pass (sides only: z-pass needs no caps). */
typedef struct volume_draw_t {
    app_t *app;
    bool zfail;
} volume_draw_t;

static void draw_volumes(void *user) {
    const volume_draw_t *d = user;
    shd_use(&state.volume_prog);
    shd_set_mat4(&state.volume_prog, "u_view_proj", (const float *)app_camera(d->app)->view_proj);
    for (int i = 0; i < VOL_CASTERS; i++) {
        if (state.zfail[i] != d->zfail) continue;
        int first = state.casters[i].first_vertex;
        vol_buffer_draw(&state.buffer, first, state.sides[i]);
        if (!d->zfail) continue;
        /* The near cap lies on the caster's own lit triangles; pushed back a
         * hair it fails the depth test there, as the counting needs. */
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(1.0f, 4.0f);
        vol_buffer_draw(&state.buffer, first + state.sides[i], state.near_caps[i] + state.far_caps[i]);
        glDisable(GL_POLYGON_OFFSET_FILL);
    }
}

/* Ambient, stencil (z-pass casters, then z-fail casters), lit. */
static void passes(app_t *app, bool mask) {
    bool single = par_i(app_params(app), "stencil") == 1;
    bool clamp = par_i(app_params(app), "far_plane") == 2;
    if (clamp) glEnable(GL_DEPTH_CLAMP);
    vol_default_state();
    vol_ambient_pass_state();
    draw_scene(app, mask ? VOL_SCENE_MASK_AMBIENT : VOL_SCENE_AMBIENT);
    vol_default_state();
    volume_draw_t zpass = {app, false}, zfail = {app, true};
    vol_zpass_stencil(single, draw_volumes, &zpass);
    vol_default_state();
    zfail_stencil(single, draw_volumes, &zfail);
    vol_default_state();
    vol_lit_pass_state();
    draw_scene(app, mask ? VOL_SCENE_MASK_LIT : VOL_SCENE_LIT);
    vol_default_state();
    if (clamp) glDisable(GL_DEPTH_CLAMP);
}

static void force_method(int method) {
    for (int i = 0; i < VOL_CASTERS; i++) state.zfail[i] = method == METHOD_ZFAIL;
}

/* ---- views ------------------------------------------------------------------------- */

static void draw_flat(void *app, const vec4 rgba) {
    shd_use(&state.scene_prog);
    shd_set_vec4(&state.scene_prog, "u_flat", rgba);
    draw_scene(app, VOL_SCENE_FLAT);
}

static void method_list(app_t *app) {
    char line[96];
    for (int i = 0; i < VOL_CASTERS; i++) {
        snprintf(line, sizeof line, "%-6s %s", vol_caster_names[i], state.zfail[i] ? "z-fail" : "z-pass");
        dbg_text(app_dbg(app), 16, 16 + 18 * i, 1.5f,
                 state.zfail[i] ? (vec3){1.0f, 0.7f, 0.4f} : (vec3){0.7f, 0.9f, 1.0f}, line);
    }
}

static void split_view(app_t *app) {
    int w, h;
    app_size(app, &w, &h);
    glEnable(GL_SCISSOR_TEST);
    for (int half = 0; half < 2; half++) {
        glScissor(half ? w / 2 : 0, 0, half ? w - w / 2 : w / 2, h);
        glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        force_method(half ? METHOD_ZFAIL : METHOD_ZPASS);
        dbg_draw_sky(app_dbg(app));
        passes(app, false);
    }
    glDisable(GL_SCISSOR_TEST);
    dbg_fill(app_dbg(app), (dbg_rect_t){w / 2 - 1, 0, 2, h}, (vec4){1, 1, 1, 1});
    dbg_text(app_dbg(app), 16, 16, 2.0f, (vec3){1, 1, 1}, "z-pass");
    dbg_text(app_dbg(app), w / 2 + 16, 16, 2.0f, (vec3){1, 1, 1}, "z-fail");
}

static void caps_view(app_t *app) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL); /* the far caps lie at depth 1, at infinity */
    glDepthMask(GL_FALSE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    const shd_t *s = &state.volume_prog;
    static const float colors[3][4] = {
        {1.0f, 0.5f, 0.1f, 0.25f}, {0.2f, 0.95f, 0.35f, 0.55f}, {0.9f, 0.2f, 0.8f, 0.6f}};
    shd_use(s);
    shd_set_mat4(s, "u_view_proj", (const float *)app_camera(app)->view_proj);
    for (int part = 0; part < 3; part++) {
        shd_set_vec4(s, "u_front_color", colors[part]);
        shd_set_vec4(s, "u_back_color", colors[part]);
        if (part == 1) { /* over the caster's own surface */
            glEnable(GL_POLYGON_OFFSET_FILL);
            glPolygonOffset(-1.0f, -4.0f);
        }
        for (int i = 0; i < VOL_CASTERS; i++) {
            int count;
            const vec4 *v = volume_part(i, part, &count);
            vol_buffer_draw(&state.buffer, (int)(v - state.vertices), count);
        }
        glDisable(GL_POLYGON_OFFSET_FILL);
    }
    vol_default_state();
    int w, h;
    app_size(app, &w, &h);
    static const char *labels[3] = {"sides", "near caps", "far caps (at infinity)"};
    for (int part = 0; part < 3; part++) {
        dbg_fill(app_dbg(app), (dbg_rect_t){16 + part * 150, h - 34, 16, 16},
                 (vec4){colors[part][0], colors[part][1], colors[part][2], 1});
        dbg_text(app_dbg(app), 38 + part * 150, h - 32, 1.5f, (vec3){1, 1, 1}, labels[part]);
    }
}

/* ---- lab --------------------------------------------------------------------------- */

static bool init(app_t *app) {
    memset(&state, 0, sizeof state);
    if (!app_build_scene(app, &state.scene) ||
        !vol_casters_init(state.casters, &state.scene, app_model_path(app), vol_build_adjacency))
        return false;
    int capacity = 0;
    for (int i = 0; i < VOL_CASTERS; i++) /* sides for every edge, and each cap may claim every triangle */
        capacity += VOL_VERTICES_PER_EDGE * state.casters[i].adj.edge_count + state.casters[i].mesh.index_count * 2;
    state.vertices = calloc((size_t)capacity, sizeof(vec4));
    return state.vertices && vol_buffer_create(&state.buffer, 4) &&
           app_shader(app, &state.scene_prog, "world.vert", "volume_scene.frag", NULL) &&
           app_shader(app, &state.volume_prog, "volume.vert", "volume.frag", NULL);
}

static void frame(app_t *app) {
    set_projection(app);
    lab07_light(app, &state.light);
    update_volumes(app);
    app_bind_target(app);
    int view = app_view(app);
    if (app_baseline_begin(app)) {
        draw_scene(app, VOL_SCENE_NO_SHADOWS);
        app_baseline_end(app);
    }
    if (view == VIEW_COUNTS_ZPASS) force_method(METHOD_ZPASS);
    if (view == VIEW_COUNTS_ZFAIL) force_method(METHOD_ZFAIL);
    app_pass_begin(app, "ambient, stencil, lit");
    if (view == VIEW_SPLIT) {
        split_view(app);
    } else {
        if (view != VIEW_MASK) dbg_draw_sky(app_dbg(app));
        passes(app, view == VIEW_MASK);
    }
    app_pass_end(app);
    int w, h;
    app_size(app, &w, &h);
    if (view == VIEW_COUNTS_ZPASS || view == VIEW_COUNTS_ZFAIL)
        vol_draw_counts(app_dbg(app), (dbg_rect_t){0, 0, w, h}, draw_flat, app,
                        view == VIEW_COUNTS_ZPASS ? "z-pass: faces in front of the surface, from the near plane"
                                                  : "z-fail: faces behind the surface, out to infinity");
    if (view == VIEW_CAPS) caps_view(app);
    if (view == VIEW_FINAL) method_list(app);
}

static void ui(app_t *app) {
    (void)app;
    for (int i = 0; i < VOL_CASTERS; i++)
        ui_text("%-6s %s, %d sides + %d cap vertices", vol_caster_names[i], state.zfail[i] ? "z-fail" : "z-pass",
                state.sides[i], state.near_caps[i] + state.far_caps[i]);
}

/* --report: per preset, the method mixed mode picks for each caster and the
 * frame time of each method (software rendering); and the split view of the
 * eye-in-shadow preset, the README's picture of z-pass failing. */
static void report(app_t *app, FILE *out) {
    par_set_t *p = app_params(app);
    int w, h;
    app_size(app, &w, &h);
    fprintf(out, "| preset | box | torus | knot | bunny | ms z-pass | ms z-fail | ms mixed (%dx%d, llvmpipe) |\n", w,
            h);
    fprintf(out, "|---|---|---|---|---|---:|---:|---:|\n");
    for (int k = 0; k < app_world(app)->preset_count; k++) {
        app_set_camera(app, app_world(app)->presets[k].name);
        double ms[3];
        for (int m = 2; m >= 0; m--) { /* mixed last: its choices are listed */
            float v[3] = {(float)m, 0, 0};
            par_set_value(p, par_find(p, "method"), v);
            ms[m] = app_time_view(app, VIEW_FINAL, 7);
        }
        fprintf(out, "| `%s` |", app_world(app)->presets[k].name);
        for (int i = 0; i < VOL_CASTERS; i++) fprintf(out, " %s |", state.zfail[i] ? "z-fail" : "z-pass");
        fprintf(out, " %.1f | %.1f | %.1f |\n", ms[METHOD_ZPASS], ms[METHOD_ZFAIL], ms[METHOD_MIXED]);
    }
    app_set_camera(app, "eye_in_shadow");
    img_t img = {0};
    char path[600];
    snprintf(path, sizeof path, "%s/split_eye_in_shadow.png", app_out_dir(app));
    if (app_render(app, VIEW_SPLIT, &img)) img_write(&img, path);
    img_free(&img);
    app_set_camera(app, app_world(app)->presets[0].name);
}

static void cleanup(app_t *app) {
    (void)app;
    for (int i = 0; i < VOL_CASTERS; i++) vol_caster_free(&state.casters[i]);
    scene_destroy(&state.scene);
    shd_destroy(&state.scene_prog);
    shd_destroy(&state.volume_prog);
    vol_buffer_destroy(&state.buffer);
    free(state.vertices);
}

LAB_MAIN(.init = init, .frame = frame, .cleanup = cleanup, .ui = ui, .report = report);
