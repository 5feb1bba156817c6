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
 * projection, the z-fail pass and the mixed-mode decision; going further,
 * the light's scissor rectangle.
 *
 * Controls: 1-6 views, M method, L light type, F far plane, A animate,
 * S scissor, mouse orbits, H help. */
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
    app_variants_t scene_progs; /* volume_scene.frag per pass (VOL_SCENE_MODE) */
    shd_t volume_prog;
    vol_light_t light;
    /* `scissor`: the point light reaches light_reach units, and its passes
     * are cut to light_scissor()'s rectangle (x, y, w, h; empty if none). */
    bool scissor;
    int scissor_rect[4];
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

/* ---- the light's reach and its scissor rectangle (going further) --------------------- */

/* In long long: a student's rectangle may hold any ints. */
static long long clamp_ll(long long v, long long lo, long long hi) { return v < lo ? lo : v > hi ? hi : v; }

/* With `scissor` on, the point light fades out at light_reach
 * (volume_scene.frag's u_reach), so nothing outside that ball changes, and the
 * stencil and lit passes can skip every pixel outside the ball's screen
 * rectangle. A directional light reaches everywhere: no rectangle. */
static void update_scissor(app_t *app) {
    const par_set_t *p = app_params(app);
    state.scissor = par_b(p, "scissor") && !state.light.directional;
    if (!state.scissor) return;
    const app_camera_t *cam = app_camera(app);
    int w, h, *r = state.scissor_rect;
    app_size(app, &w, &h);
    bool any = light_scissor(state.light.vector, par_f(p, "light_reach"), cam->view, cam->proj, cam->znear, w, h, r);
    /* Whatever came back, GL gets a rectangle inside the viewport. */
    long long x0 = any ? r[0] : 0, y0 = any ? r[1] : 0, x1 = any ? x0 + r[2] : 0, y1 = any ? y0 + r[3] : 0;
    x0 = clamp_ll(x0, 0, w), x1 = clamp_ll(x1, x0, w), y0 = clamp_ll(y0, 0, h), y1 = clamp_ll(y1, y0, h);
    r[0] = (int)x0, r[1] = (int)y0, r[2] = (int)(x1 - x0), r[3] = (int)(y1 - y0);
}

/* The light's passes cut to its rectangle, within `outer` (the split
 * view's half) when there is one; scissor_end restores what was before. */
static void scissor_begin(const int *outer) {
    const int *r = state.scissor_rect;
    int x0 = r[0], y0 = r[1], x1 = r[0] + r[2], y1 = r[1] + r[3];
    if (outer) {
        x0 = (int)clamp_ll(x0, outer[0], outer[0] + outer[2]), x1 = (int)clamp_ll(x1, x0, outer[0] + outer[2]);
        y0 = (int)clamp_ll(y0, outer[1], outer[1] + outer[3]), y1 = (int)clamp_ll(y1, y0, outer[1] + outer[3]);
    }
    glEnable(GL_SCISSOR_TEST);
    glScissor(x0, y0, x1 - x0, y1 - y0);
}

static void scissor_end(const int *outer) {
    if (outer)
        glScissor(outer[0], outer[1], outer[2], outer[3]);
    else
        glDisable(GL_SCISSOR_TEST);
}

/* The rectangle's outline and numbers over the image. */
static void scissor_outline(app_t *app) {
    if (!state.scissor) return;
    int w, h;
    app_size(app, &w, &h);
    const int *r = state.scissor_rect;
    vec4 c = {1.0f, 0.85f, 0.2f, 1.0f};
    int top = h - (r[1] + r[3]); /* debug rectangles run from the top-left corner */
    char line[96];
    if (r[2] > 0 && r[3] > 0) {
        dbg_fill(app_dbg(app), (dbg_rect_t){r[0], top, r[2], 2}, c);
        dbg_fill(app_dbg(app), (dbg_rect_t){r[0], top + r[3] - 2, r[2], 2}, c);
        dbg_fill(app_dbg(app), (dbg_rect_t){r[0], top, 2, r[3]}, c);
        dbg_fill(app_dbg(app), (dbg_rect_t){r[0] + r[2] - 2, top, 2, r[3]}, c);
        snprintf(line, sizeof line, "light_scissor(): x %d y %d, %d x %d of %d x %d", r[0], r[1], r[2], r[3], w, h);
    } else {
        snprintf(line, sizeof line, "light_scissor(): nothing in reach on screen");
    }
    dbg_text(app_dbg(app), 16, h - 82, 1.5f, (vec3){c[0], c[1], c[2]}, line);
}

/* ---- passes ----------------------------------------------------------------------- */

/* The scene's program for a pass (VOL_SCENE_*), bound, its point light
 * reaching light_reach with `scissor` on, everywhere (u_reach 0) otherwise;
 * NULL when it did not compile. */
static const shd_t *scene_program(app_t *app, int mode) {
    const shd_t *s = app_variant(app, &state.scene_progs, "#define VOL_SCENE_MODE %d\n", mode);
    if (!s) return NULL;
    shd_use(s);
    shd_set_float(s, "u_reach", state.scissor ? par_f(app_params(app), "light_reach") : 0.0f);
    return s;
}

static void draw_scene(app_t *app, int mode) {
    const app_camera_t *cam = app_camera(app);
    vol_draw_scene(&state.scene, scene_program(app, mode), cam->view_proj, &state.light, cam->eye);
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

/* Ambient, stencil (z-pass casters, then z-fail casters), lit; the last
 * two within the light's rectangle when it has a reach. */
static void passes(app_t *app, bool mask, const int *outer) {
    bool single = par_i(app_params(app), "stencil") == 1;
    bool clamp = par_i(app_params(app), "far_plane") == 2;
    if (clamp) glEnable(GL_DEPTH_CLAMP);
    vol_default_state();
    vol_ambient_pass_state();
    draw_scene(app, mask ? VOL_SCENE_MASK_AMBIENT : VOL_SCENE_AMBIENT);
    vol_default_state();
    if (state.scissor) scissor_begin(outer);
    volume_draw_t zpass = {app, false}, zfail = {app, true};
    vol_zpass_stencil(single, draw_volumes, &zpass);
    vol_default_state();
    zfail_stencil(single, draw_volumes, &zfail);
    vol_default_state();
    vol_lit_pass_state();
    draw_scene(app, mask ? VOL_SCENE_MASK_LIT : VOL_SCENE_LIT);
    vol_default_state();
    if (state.scissor) scissor_end(outer);
    if (clamp) glDisable(GL_DEPTH_CLAMP);
}

static void force_method(int method) {
    for (int i = 0; i < VOL_CASTERS; i++) state.zfail[i] = method == METHOD_ZFAIL;
}

/* ---- views ------------------------------------------------------------------------- */

static void draw_flat(void *app, const vec4 rgba) {
    const shd_t *s = scene_program(app, VOL_SCENE_FLAT);
    if (s) shd_set_vec4(s, "u_flat", rgba);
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
        int rect[4] = {half ? w / 2 : 0, 0, half ? w - w / 2 : w / 2, h};
        glScissor(rect[0], rect[1], rect[2], rect[3]);
        glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        force_method(half ? METHOD_ZFAIL : METHOD_ZPASS);
        dbg_draw_sky(app_dbg(app));
        passes(app, false, rect);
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
    state.scene_progs.vs = "world.vert";
    state.scene_progs.fs = "volume_scene.frag";
    if (!app_build_scene(app, &state.scene) ||
        !vol_casters_init(state.casters, &state.scene, app_model_path(app), vol_build_adjacency))
        return false;
    int capacity = 0;
    for (int i = 0; i < VOL_CASTERS; i++) /* sides for every edge, and each cap may claim every triangle */
        capacity += VOL_VERTICES_PER_EDGE * state.casters[i].adj.edge_count + state.casters[i].mesh.index_count * 2;
    state.vertices = calloc((size_t)capacity, sizeof(vec4));
    return state.vertices && vol_buffer_create(&state.buffer, 4) && scene_program(app, VOL_SCENE_AMBIENT) &&
           app_shader(app, &state.volume_prog, "volume.vert", "volume.frag", NULL);
}

static void frame(app_t *app) {
    set_projection(app);
    lab07_light(app, &state.light);
    update_scissor(app);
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
        passes(app, view == VIEW_MASK, NULL);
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
    if (view != VIEW_CAPS && view != VIEW_MASK) scissor_outline(app);
}

static void ui(app_t *app) {
    for (int i = 0; i < VOL_CASTERS; i++)
        ui_text("%-6s %s, %d sides + %d cap vertices", vol_caster_names[i], state.zfail[i] ? "z-fail" : "z-pass",
                state.sides[i], state.near_caps[i] + state.far_caps[i]);
    if (state.scissor) {
        int w, h;
        app_size(app, &w, &h);
        const int *r = state.scissor_rect;
        ui_text("scissor %d x %d at (%d, %d): %.0f%% of the pixels", r[2], r[3], r[0], r[1],
                100.0 * r[2] * r[3] / (w > 0 && h > 0 ? (double)w * h : 1.0));
    }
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
    app_variants_destroy(&state.scene_progs);
    shd_destroy(&state.volume_prog);
    vol_buffer_destroy(&state.buffer);
    free(state.vertices);
}

LAB_MAIN(.init = init, .frame = frame, .cleanup = cleanup, .ui = ui, .report = report);
