/* Lab 06 — Stencil shadow volumes, z-pass
 *
 * What it shows: the region an occluder hides from a light is a volume,
 * bounded by quads extruded from the occluder's silhouette edges away from
 * the light. A point is in shadow when it lies inside a volume. Counting, per
 * pixel, the volume faces the eye ray crosses before the visible surface
 * (+1 entering through a front face, -1 leaving through a back face) gives
 * the number of volumes around the visible point: 0 is lit. The stencil
 * buffer does the counting, and the light's share is added only where it
 * stays 0. Pixel-exact shadows, at the price of fill rate and CPU work.
 *
 * Student code: student.c — edge adjacency, silhouettes, extrusion and the
 * GL state of the three passes.
 *
 * Controls: 1-6 views, L light type, V show volumes, S single/two-pass
 * stencil, A animate the light, mouse orbits, H help. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lab.h"
#include "shadelab/gl.h"
#include "shadelab/rt.h"
#include "shadelab/ui.h"

enum { VIEW_FINAL, VIEW_COUNTS, VIEW_SILHOUETTE, VIEW_VOLUMES, VIEW_PROBE, VIEW_MASK };

/* Triangles of the knot --bench times silhouettes and extrusion on. */
#define BENCH_KNOT_SEGMENTS 2500
#define BENCH_KNOT_TUBE     20

static struct {
    scene_t scene;
    vol_caster_t casters[VOL_CASTERS];
    shd_t scene_prog, volume_prog;
    /* The volumes of this frame, all casters in one vertex buffer. */
    vec3 *volume_vertices;
    int volume_vertex_count;
    vol_buffer_t buffer;
    mesh_gpu_t bulb;
    vol_light_t light;
    double ms_silhouette, ms_extrusion; /* CPU time of this frame's steps */
    vol_caster_t bench_knot;            /* built on the first --bench frame */
    vec3 *bench_vertices;               /* its volume */
    bool bench_knot_tried;
} state;

/* ---- casters --------------------------------------------------------------- */

/* ---- silhouettes and extrusion (CPU, every frame) ------------------------------ */

static double now_ms(void) { return 1e3 * app_clock_seconds(); }

static void find_silhouettes(vol_caster_t *c) {
    c->silhouette_count = vol_checked_count(find_silhouette(&c->mesh, &c->adj, &state.light, c->silhouette),
                                            c->adj.edge_count, "find_silhouette()");
}

static int extrude(vol_caster_t *c, vec3 *out, float distance) {
    int max = VOL_VERTICES_PER_EDGE * c->silhouette_count;
    c->vertex_count =
        vol_checked_count(extrude_silhouette(&c->mesh, c->silhouette, c->silhouette_count, &state.light, distance, out),
                          max, "extrude_silhouette()");
    return c->vertex_count;
}

static bool caster_on(const app_t *app, int i) { return par_b(app_params((app_t *)app), vol_caster_names[i]); }

static void update_volumes(app_t *app) {
    float distance = par_f(app_params(app), "extrude_distance");
    app_pass_begin(app, "silhouette + extrusion (CPU)");
    double t0 = now_ms();
    for (int i = 0; i < VOL_CASTERS; i++) {
        state.casters[i].silhouette_count = 0;
        if (caster_on(app, i)) find_silhouettes(&state.casters[i]);
    }
    double t1 = now_ms();
    int n = 0;
    for (int i = 0; i < VOL_CASTERS; i++) {
        vol_caster_t *c = &state.casters[i];
        c->first_vertex = n;
        c->vertex_count = 0;
        if (caster_on(app, i)) n += extrude(c, state.volume_vertices + n, distance);
    }
    state.volume_vertex_count = n;
    state.ms_silhouette = t1 - t0;
    state.ms_extrusion = now_ms() - t1;
    app_pass_end(app);
    vol_buffer_upload(&state.buffer, (const float *)state.volume_vertices, n);
}

/* The 100k-triangle knot that --bench and --report time (never drawn),
 * made on first use. */
static vol_caster_t *bench_knot(void) {
    if (!state.bench_knot_tried) {
        state.bench_knot_tried = true;
        mesh_cpu_t m;
        mat4 id;
        glm_mat4_identity(id);
        bool ok = mesh_torus_knot(&m, &(mesh_torus_knot_desc_t){.radius = 0.75f,
                                                                .tube_radius = 0.14f,
                                                                .segments = BENCH_KNOT_SEGMENTS,
                                                                .tube_segments = BENCH_KNOT_TUBE}) &&
                  vol_caster_init(&state.bench_knot, "bench knot", &m, id, build_adjacency);
        mesh_free(&m);
        if (ok)
            state.bench_vertices =
                malloc(sizeof(vec3) * (size_t)VOL_VERTICES_PER_EDGE * (size_t)state.bench_knot.adj.edge_count);
    }
    return state.bench_vertices ? &state.bench_knot : NULL;
}

static void bench_big_mesh(app_t *app) {
    vol_caster_t *c = bench_knot();
    if (!c) return;
    app_pass_begin(app, "silhouette + extrusion, 100k-triangle knot (CPU)");
    find_silhouettes(c);
    extrude(c, state.bench_vertices, par_f(app_params(app), "extrude_distance"));
    app_pass_end(app);
}

/* ---- passes ------------------------------------------------------------------- */

static void draw_scene(app_t *app, int mode) {
    const app_camera_t *cam = app_camera(app);
    vol_draw_scene(&state.scene, &state.scene_prog, mode, cam->view_proj, &state.light, cam->eye);
}

typedef struct volume_draw_t {
    app_t *app;
    int first, count; /* vertices */
} volume_draw_t;

/* The callback stencil_pass() calls: the volumes' sides, once. */
static void draw_volumes(void *user) {
    const volume_draw_t *d = user;
    const shd_t *s = &state.volume_prog;
    shd_use(s);
    shd_set_mat4(s, "u_view_proj", (const float *)app_camera(d->app)->view_proj);
    vol_buffer_draw(&state.buffer, d->first, d->count);
}

/* The three z-pass passes with the student's state. The stencil buffer
 * keeps the counts afterwards (the views and the grader read them). */
static void zpass(app_t *app, bool mask) {
    vol_default_state();
    ambient_pass_state();
    draw_scene(app, mask ? VOL_SCENE_MASK_AMBIENT : VOL_SCENE_AMBIENT);
    vol_default_state();
    volume_draw_t d = {app, 0, state.volume_vertex_count};
    stencil_pass(par_i(app_params(app), "stencil") == 1, draw_volumes, &d);
    vol_default_state();
    lit_pass_state();
    draw_scene(app, mask ? VOL_SCENE_MASK_LIT : VOL_SCENE_LIT);
    vol_default_state();
}

static void draw_bulb(app_t *app) {
    if (state.light.directional) return;
    mat4 m;
    glm_translate_make(m, state.light.vector);
    glm_scale_uni(m, 0.09f);
    const shd_t *s = &state.scene_prog;
    shd_use(s);
    shd_set_int(s, "u_mode", VOL_SCENE_EMISSIVE);
    shd_set_mat4(s, "u_view_proj", (const float *)app_camera(app)->view_proj);
    shd_set_mat4(s, "u_model", (float *)m);
    shd_set_mat4(s, "u_normal_matrix", (float *)m);
    shd_set_vec3(s, "u_color", (vec3){1.0f, 0.93f, 0.7f});
    mesh_draw(&state.bulb);
}

/* ---- views ------------------------------------------------------------------- */

static void draw_flat(void *app, const vec4 rgba) {
    shd_use(&state.scene_prog);
    shd_set_vec4(&state.scene_prog, "u_flat", rgba);
    draw_scene(app, VOL_SCENE_FLAT);
}

static void counts_view(app_t *app) {
    int w, h;
    app_size(app, &w, &h);
    vol_draw_counts(app_dbg(app), (dbg_rect_t){0, 0, w, h}, draw_flat, app,
                    "stencil count = volumes around the visible point");
}

static void silhouette_view(app_t *app) {
    dbg_t *dbg = app_dbg(app);
    int edges = 0;
    for (int i = 0; i < VOL_CASTERS; i++) {
        const vol_caster_t *c = &state.casters[i];
        for (int e = 0; e < c->silhouette_count; e++) {
            const uint32_t *v = c->silhouette[e].v;
            dbg_line(dbg, c->mesh.positions[v[0]], c->mesh.positions[v[1]], (vec3){1.0f, 0.9f, 0.1f});
        }
        edges += c->silhouette_count;
    }
    dbg_flush_lines(dbg, app_camera(app)->view_proj, false);
    char line[128];
    snprintf(line, sizeof line, "%d silhouette edges", edges);
    dbg_text(dbg, 16, 16, 2.0f, (vec3){1.0f, 0.9f, 0.1f}, line);
}

static void volumes_view(app_t *app) {
    /* The scene a little darker, so the translucent sides stand out. */
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_EQUAL);
    glDepthMask(GL_FALSE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    shd_use(&state.scene_prog);
    shd_set_vec4(&state.scene_prog, "u_flat", (vec4){0.0f, 0.0f, 0.05f, 0.2f});
    draw_scene(app, VOL_SCENE_FLAT);
    glDepthFunc(GL_LESS);
    const shd_t *s = &state.volume_prog;
    shd_use(s);
    shd_set_vec4(s, "u_front_color", (vec4){1.0f, 0.45f, 0.05f, 0.38f});
    shd_set_vec4(s, "u_back_color", (vec4){0.15f, 0.45f, 1.0f, 0.5f});
    volume_draw_t d = {app, 0, state.volume_vertex_count};
    draw_volumes(&d);
    vol_default_state();
    dbg_t *dbg = app_dbg(app);
    int w, h;
    app_size(app, &w, &h);
    dbg_fill(dbg, (dbg_rect_t){16, h - 34, 16, 16}, (vec4){1.0f, 0.50f, 0.10f, 1.0f});
    dbg_text(dbg, 38, h - 32, 1.5f, (vec3){1, 1, 1}, "front face: +1");
    dbg_fill(dbg, (dbg_rect_t){200, h - 34, 16, 16}, (vec4){0.20f, 0.55f, 1.0f, 1.0f});
    dbg_text(dbg, 222, h - 32, 1.5f, (vec3){1, 1, 1}, "back face: -1");
}

/* ---- the pixel probe ----------------------------------------------------------- */

/* Möller–Trumbore: distance along the ray to triangle (a, b, c), or -1. */
static float ray_triangle(const vec3 o, const vec3 d, const vec3 a, const vec3 b, const vec3 c) {
    vec3 e1, e2, p, s, q;
    glm_vec3_sub((float *)b, (float *)a, e1);
    glm_vec3_sub((float *)c, (float *)a, e2);
    glm_vec3_cross((float *)d, e2, p);
    float det = glm_vec3_dot(e1, p);
    if (fabsf(det) < 1e-12f) return -1.0f;
    glm_vec3_sub((float *)o, (float *)a, s);
    float u = glm_vec3_dot(s, p) / det;
    if (u < 0.0f || u > 1.0f) return -1.0f;
    glm_vec3_cross(s, e1, q);
    float v = glm_vec3_dot((float *)d, q) / det;
    if (v < 0.0f || u + v > 1.0f) return -1.0f;
    return glm_vec3_dot(e2, q) / det;
}

int lab06_probe(const app_t *app, float surface_t, lab06_crossing_t *out, int max) {
    int w, h, px, py;
    app_size(app, &w, &h);
    lab06_probe_pixel(app, &px, &py);
    const app_camera_t *cam = app_camera(app);
    vec3 target, dir;
    rt_unproject(cam->inv_view_proj, px, py, 0.5f, w, h, target);
    glm_vec3_sub(target, (float *)cam->eye, dir);
    glm_vec3_normalize(dir);
    int n = 0;
    for (int i = 0; i < VOL_CASTERS; i++) {
        const vol_caster_t *c = &state.casters[i];
        for (int k = 0; k + 2 < c->vertex_count && n < max; k += 3) {
            const vec3 *v = state.volume_vertices + c->first_vertex + k;
            float t = ray_triangle(cam->eye, dir, v[0], v[1], v[2]);
            if (t <= 0.0f || t >= surface_t) continue;
            vec3 e1, e2, nrm;
            glm_vec3_sub((float *)v[1], (float *)v[0], e1);
            glm_vec3_sub((float *)v[2], (float *)v[0], e2);
            glm_vec3_cross(e1, e2, nrm);
            out[n++] = (lab06_crossing_t){t, glm_vec3_dot(nrm, dir) < 0.0f ? +1 : -1, i, (k / 3) / 2};
        }
    }
    /* In order along the ray. */
    for (int a = 1; a < n; a++)
        for (int b = a; b > 0 && out[b].t < out[b - 1].t; b--) {
            lab06_crossing_t tmp = out[b];
            out[b] = out[b - 1];
            out[b - 1] = tmp;
        }
    return n;
}

static void probe_view(app_t *app) {
    int w, h, px, py;
    app_size(app, &w, &h);
    lab06_probe_pixel(app, &px, &py);
    float depth = 1.0f;
    unsigned char stencil = 0;
    glReadPixels(px, h - 1 - py, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(px, h - 1 - py, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &stencil);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    const app_camera_t *cam = app_camera(app);
    float surface_t = INFINITY;
    if (depth < 1.0f) {
        vec3 p;
        rt_unproject(cam->inv_view_proj, px, py, depth, w, h, p);
        surface_t = glm_vec3_distance(p, (float *)cam->eye);
    }
    lab06_crossing_t hits[24];
    int n = lab06_probe(app, surface_t, hits, LAB_COUNT(hits));
    dbg_t *dbg = app_dbg(app);
    /* The crosshair. */
    dbg_fill(dbg, (dbg_rect_t){px - 12, py, 9, 1}, (vec4){1, 1, 1, 1});
    dbg_fill(dbg, (dbg_rect_t){px + 4, py, 9, 1}, (vec4){1, 1, 1, 1});
    dbg_fill(dbg, (dbg_rect_t){px, py - 12, 1, 9}, (vec4){1, 1, 1, 1});
    dbg_fill(dbg, (dbg_rect_t){px, py + 4, 1, 9}, (vec4){1, 1, 1, 1});
    /* The slide's diagram: the eye ray as a bar from the eye to the surface,
     * a tick per crossing, and the running count under it. */
    int x0 = 24, x1 = w - 24, y = 44;
    float t_end = isfinite(surface_t) ? surface_t : (n ? hits[n - 1].t * 1.15f : 1.0f);
    dbg_fill(dbg, (dbg_rect_t){x0, y, x1 - x0, 3}, (vec4){0.9f, 0.9f, 0.9f, 1});
    dbg_text(dbg, x0, y - 24, 1.5f, (vec3){1, 1, 1}, "eye");
    dbg_text(dbg, x1 - 70, y - 24, 1.5f, (vec3){1, 1, 1}, isfinite(surface_t) ? "surface" : "sky");
    int count = 0;
    char line[160];
    for (int i = 0; i < n; i++) {
        count += hits[i].sign;
        int x = x0 + (int)((float)(x1 - x0) * hits[i].t / t_end);
        vec4 col = {hits[i].sign > 0 ? 1.0f : 0.3f, hits[i].sign > 0 ? 0.55f : 0.6f, hits[i].sign > 0 ? 0.15f : 1.0f,
                    1.0f};
        dbg_fill(dbg, (dbg_rect_t){x - 1, y - 8, 3, 19}, col);
        snprintf(line, sizeof line, "%+d", hits[i].sign);
        dbg_text(dbg, x - 8, y + 16, 1.2f, (vec3){col[0], col[1], col[2]}, line);
    }
    /* The list. */
    int ly = 90;
    snprintf(line, sizeof line, "pixel (%d, %d): %d volume faces before the %s", px, py, n,
             isfinite(surface_t) ? "visible surface" : "sky (no surface: nothing is lit or shadowed)");
    dbg_text(dbg, 24, ly, 1.5f, (vec3){1, 1, 1}, line);
    count = 0;
    for (int i = 0; i < n && i < 14; i++) {
        count += hits[i].sign;
        snprintf(line, sizeof line, "%2d. t = %6.2f  %s of %-5s  quad %4d  %+d  -> %d", i + 1, hits[i].t,
                 hits[i].sign > 0 ? "front" : "back ", vol_caster_names[hits[i].caster], hits[i].quad, hits[i].sign,
                 count);
        dbg_text(dbg, 24, ly + 18 * (i + 1), 1.5f, (vec3){0.9f, 0.9f, 0.9f}, line);
    }
    for (int i = 14; i < n; i++) count += hits[i].sign;
    if (isfinite(surface_t)) {
        snprintf(line, sizeof line, "surface at t = %.2f: count %d -> %s   (stencil buffer: %d)", surface_t, count,
                 count == 0 ? "lit" : "in shadow", stencil < 128 ? (int)stencil : (int)stencil - 256);
        dbg_text(dbg, 24, ly + 18 * ((n < 14 ? n : 14) + 1) + 6, 1.5f,
                 count == 0 ? (vec3){0.5f, 1.0f, 0.5f} : (vec3){1.0f, 0.6f, 0.5f}, line);
    }
}

/* ---- lab ----------------------------------------------------------------------- */

static bool init(app_t *app) {
    memset(&state, 0, sizeof state);
    if (!app_build_scene(app, &state.scene) ||
        !vol_casters_init(state.casters, &state.scene, app_model_path(app), build_adjacency))
        return false;
    /* Room for every edge of every caster on the silhouette at once. */
    int capacity = 0;
    for (int i = 0; i < VOL_CASTERS; i++) capacity += VOL_VERTICES_PER_EDGE * state.casters[i].adj.edge_count;
    state.volume_vertices = calloc((size_t)(capacity > 0 ? capacity : 1), sizeof(vec3));
    if (!state.volume_vertices) return false;
    if (!vol_buffer_create(&state.buffer, 3)) return false;
    mesh_cpu_t bulb;
    if (!mesh_sphere(&bulb, NULL) || !mesh_upload(&state.bulb, &bulb)) return false;
    mesh_free(&bulb);
    return app_shader(app, &state.scene_prog, "world.vert", "volume_scene.frag", NULL) &&
           app_shader(app, &state.volume_prog, "volume.vert", "volume.frag", NULL);
}

static void frame(app_t *app) {
    lab06_light(app, &state.light);
    update_volumes(app);
    if (app_benching(app)) bench_big_mesh(app);
    app_bind_target(app);
    int view = app_view(app);
    if (app_baseline_begin(app)) { /* what the ratios of --bench refer to */
        draw_scene(app, VOL_SCENE_NO_SHADOWS);
        app_baseline_end(app);
    }
    app_pass_begin(app, "z-pass: ambient, stencil, lit");
    if (view != VIEW_MASK) dbg_draw_sky(app_dbg(app));
    zpass(app, view == VIEW_MASK);
    app_pass_end(app);
    if (view != VIEW_MASK) draw_bulb(app);
    if (view == VIEW_COUNTS) counts_view(app);
    if (view == VIEW_SILHOUETTE) silhouette_view(app);
    if (view == VIEW_VOLUMES || (view == VIEW_FINAL && par_b(app_params(app), "show_volumes"))) volumes_view(app);
    if (view == VIEW_PROBE) probe_view(app);
    if (app_show_extras(app) && view == VIEW_FINAL) {
        char line[160];
        snprintf(line, sizeof line, "silhouettes %.2f ms, extrusion %.2f ms (CPU)", state.ms_silhouette,
                 state.ms_extrusion);
        dbg_text(app_dbg(app), 16, 16, 1.5f, (vec3){1, 1, 1}, line);
    }
}

static void ui(app_t *app) {
    (void)app;
    int edges = 0, tris = 0;
    for (int i = 0; i < VOL_CASTERS; i++) {
        edges += state.casters[i].silhouette_count;
        tris += state.casters[i].vertex_count / 3;
    }
    ui_text("silhouettes: %.3f ms, extrusion: %.3f ms (CPU, this frame)", state.ms_silhouette, state.ms_extrusion);
    ui_text("%d silhouette edges, %d volume triangles", edges, tris);
}

/* Median CPU milliseconds of silhouette + extrusion for caster c over `runs`. */
static double time_steps(vol_caster_t *c, vec3 *scratch, float distance, int runs) {
    double ms[64];
    runs = runs < 64 ? runs : 64;
    for (int r = 0; r < runs; r++) {
        double t0 = now_ms();
        find_silhouettes(c);
        extrude(c, scratch, distance);
        ms[r] = now_ms() - t0;
    }
    for (int a = 1; a < runs; a++)
        for (int b = a; b > 0 && ms[b] < ms[b - 1]; b--) {
            double t = ms[b];
            ms[b] = ms[b - 1];
            ms[b - 1] = t;
        }
    return ms[runs / 2];
}

/* --report: the casters' sizes, their silhouettes for the default light and
 * the CPU cost of recomputing them, the 100k-triangle knot, and the frame
 * time of the two stencil variants (software rendering). */
static void report(app_t *app, FILE *out) {
    float distance = par_f(app_params(app), "extrude_distance");
    lab06_light(app, &state.light);
    fprintf(out, "| caster | triangles | edges | silhouette edges | volume triangles | CPU µs per frame |\n");
    fprintf(out, "|---|---:|---:|---:|---:|---:|\n");
    /* The frame's vertex buffer has room for any one caster's volume. */
    for (int i = 0; i < VOL_CASTERS; i++) {
        vol_caster_t *c = &state.casters[i];
        double ms = time_steps(c, state.volume_vertices, distance, 31);
        fprintf(out, "| %s | %d | %d | %d | %d | %.1f |\n", c->name, c->mesh.index_count / 3, c->adj.edge_count,
                c->silhouette_count, c->vertex_count / 3, 1e3 * ms);
    }
    vol_caster_t *c = bench_knot();
    if (c) {
        double ms = time_steps(c, state.bench_vertices, distance, 31);
        fprintf(out, "| torus knot, as `--bench` times it | %d | %d | %d | %d | %.1f |\n", c->mesh.index_count / 3,
                c->adj.edge_count, c->silhouette_count, c->vertex_count / 3, 1e3 * ms);
    }
    int w, h;
    app_size(app, &w, &h);
    fprintf(out, "\n| stencil pass | ms per frame (%dx%d, llvmpipe) |\n|---|---:|\n", w, h);
    for (int k = 0; k < 2; k++) {
        par_set_string(app_params(app), k ? "stencil=single_pass" : "stencil=two_pass");
        fprintf(out, "| %s | %.1f |\n", k ? "single pass, glStencilOpSeparate" : "two passes with culling",
                app_time_view(app, VIEW_FINAL, 9));
    }
    par_set_string(app_params(app), "stencil=two_pass");
}

static void cleanup(app_t *app) {
    (void)app;
    for (int i = 0; i < VOL_CASTERS; i++) vol_caster_free(&state.casters[i]);
    vol_caster_free(&state.bench_knot);
    free(state.bench_vertices);
    scene_destroy(&state.scene);
    shd_destroy(&state.scene_prog);
    shd_destroy(&state.volume_prog);
    mesh_gpu_free(&state.bulb);
    vol_buffer_destroy(&state.buffer);
    free(state.volume_vertices);
}

LAB_MAIN(.init = init, .frame = frame, .cleanup = cleanup, .ui = ui, .report = report);
