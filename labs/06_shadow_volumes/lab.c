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
 * GL state of the three passes; going further, shaders/extrude.geom — the
 * silhouette quads emitted by a geometry shader (extrusion = gpu).
 *
 * Controls: 1-6 views, L light type, V show volumes, S single/two-pass
 * stencil, G CPU/GPU extrusion, A animate the light, mouse orbits, H help. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "lab.h"
#include "shadelab/gl.h"
#include "shadelab/log.h"
#include "shadelab/rt.h"
#include "shadelab/ui.h"

enum { VIEW_FINAL, VIEW_COUNTS, VIEW_SILHOUETTE, VIEW_VOLUMES, VIEW_PROBE, VIEW_MASK };

/* Triangles of the knot --bench times silhouettes and extrusion on. */
#define BENCH_KNOT_SEGMENTS 2500
#define BENCH_KNOT_TUBE     20

/* A caster as GL_TRIANGLES_ADJACENCY for shaders/extrude.geom: per triangle
 * a, n_ab, b, n_bc, c, n_ca, where n_xy is the third vertex of the
 * neighbour across the edge x-y. */
typedef struct adjacent_mesh_t {
    unsigned vao, vbo, ibo;
    int index_count; /* 0: the adjacency does not cover every edge (nothing to draw) */
} adjacent_mesh_t;

/* Room per triangle for what extrude.geom emits: three quads of two triangles. */
#define GPU_VERTICES_PER_TRIANGLE 18

static struct {
    scene_t scene;
    vol_caster_t casters[VOL_CASTERS];
    app_variants_t scene_progs; /* volume_scene.frag per pass (VOL_SCENE_MODE) */
    shd_t volume_prog;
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
    /* Extrusion on the GPU: the program with the student's extrude.geom (0
     * while it does not build; why in extrude_error), each caster with its
     * neighbours, and the emitted quads read back for the probe and
     * silhouette views (gpu_vertices; gpu_capacity of them). */
    unsigned extrude_prog, capture_buffer;
    bool extrude_captures; /* whether it writes gl_Position at all */
    char extrude_error[4096], extrude_path[SHD_PATH_MAX];
    time_t extrude_mtime;
    adjacent_mesh_t adjacent[VOL_CASTERS];
    vec4 *gpu_captured;
    vec3 *gpu_vertices;
    int gpu_capacity;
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

static bool gpu_extrusion(const app_t *app) { return par_i(app_params((app_t *)app), "extrusion") == 1; }

static void update_volumes(app_t *app) {
    if (gpu_extrusion(app)) {
        /* The geometry shader extrudes while the stencil pass draws: no CPU work. */
        for (int i = 0; i < VOL_CASTERS; i++)
            state.casters[i].silhouette_count = state.casters[i].first_vertex = state.casters[i].vertex_count = 0;
        state.volume_vertex_count = 0;
        state.ms_silhouette = state.ms_extrusion = 0.0;
        return;
    }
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

/* ---- extrusion on the GPU (extrusion = gpu) ------------------------------------ */

/* The adjacency as six indices per triangle (adjacent_mesh_t); false when
 * it does not give every edge of every triangle its neighbour. */
static bool adjacency_indices(const mesh_cpu_t *m, const vol_adjacency_t *adj, uint32_t *out) {
    int tris = m->index_count / 3;
    if (tris == 0 || adj->edge_count != 3 * tris / 2) return false;
    for (int i = 0; i < 6 * tris; i++) out[i] = i % 2 ? UINT32_MAX : m->indices[3 * (i / 6) + (i % 6) / 2];
    for (int e = 0; e < adj->edge_count; e++) {
        const vol_edge_t *edge = &adj->edges[e];
        for (int s = 0; s < 2; s++) {
            uint32_t t = edge->tri[s], o = edge->tri[1 - s];
            if (t >= (uint32_t)tris || o >= (uint32_t)tris) return false;
            const uint32_t *i = m->indices + 3 * t, *j = m->indices + 3 * o;
            for (int k = 0; k < 3; k++) {
                uint32_t a = i[k], b = i[(k + 1) % 3];
                if ((a != edge->v[0] || b != edge->v[1]) && (a != edge->v[1] || b != edge->v[0])) continue;
                for (int q = 0; q < 3; q++)
                    if (j[q] != a && j[q] != b) out[6 * t + 2 * k + 1] = j[q];
            }
        }
    }
    for (int i = 1; i < 6 * tris; i += 2)
        if (out[i] == UINT32_MAX) return false;
    return true;
}

static void adjacent_mesh_free(adjacent_mesh_t *g) {
    if (g->ibo) glDeleteBuffers(1, &g->ibo);
    if (g->vbo) glDeleteBuffers(1, &g->vbo);
    if (g->vao) glDeleteVertexArrays(1, &g->vao);
    memset(g, 0, sizeof *g);
}

/* Uploads m with the neighbours adj gives; an adjacency that does not
 * cover every edge leaves nothing to draw (index_count 0). */
static bool adjacent_mesh_init(adjacent_mesh_t *g, const mesh_cpu_t *m, const vol_adjacency_t *adj) {
    memset(g, 0, sizeof *g);
    size_t n = 6 * (size_t)(m->index_count / 3);
    uint32_t *indices = malloc(sizeof *indices * (n > 0 ? n : 1));
    if (!indices) return false;
    if (adjacency_indices(m, adj, indices)) {
        glGenVertexArrays(1, &g->vao);
        glGenBuffers(1, &g->vbo);
        glGenBuffers(1, &g->ibo);
        glBindVertexArray(g->vao);
        glBindBuffer(GL_ARRAY_BUFFER, g->vbo);
        glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(sizeof(vec3) * (size_t)m->vertex_count), m->positions,
                     GL_STATIC_DRAW);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, (GLsizei)sizeof(vec3), (void *)0);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g->ibo);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, (GLsizeiptr)(sizeof *indices * n), indices, GL_STATIC_DRAW);
        glBindVertexArray(0);
        glBindBuffer(GL_ARRAY_BUFFER, 0);
        g->index_count = (int)n;
    }
    free(indices);
    return gl_check("uploading a caster with its neighbours");
}

/* One stage of the extrusion program (shd_'s compilation, its messages
 * mapped to the files, into state.extrude_error); 0 on failure. */
static unsigned extrude_stage(GLenum type, const char *name, const char *const dirs[SHD_MAX_DIRS]) {
    shd_desc_t desc = {0};
    memcpy(desc.dirs, dirs, sizeof desc.dirs);
    static shd_t scratch; /* its error text is large: not on the stack */
    memset(&scratch, 0, sizeof scratch);
    unsigned s = shd_compile_stage(&scratch, type, name, &desc);
    if (!s) snprintf(state.extrude_error, sizeof state.extrude_error, "%s", scratch.error);
    return s;
}

/* The program extrude.vert + the student's extrude.geom + volume.frag,
 * built here because shd_ makes vertex + fragment programs only. It also
 * captures gl_Position (transform feedback), so the views and the grader
 * can read back what the geometry shader emits. A failure keeps the
 * previous program and leaves the reason in state.extrude_error. */
static bool build_extrude_program(app_t *app) {
    const char *dirs[SHD_MAX_DIRS];
    app_shader_dirs(app, dirs);
    struct stat st;
    state.extrude_error[0] = '\0';
    if (shd_find("extrude.geom", dirs, state.extrude_path, sizeof state.extrude_path))
        state.extrude_mtime = stat(state.extrude_path, &st) == 0 ? st.st_mtime : 0;
    static const GLenum types[3] = {GL_VERTEX_SHADER, GL_GEOMETRY_SHADER, GL_FRAGMENT_SHADER};
    static const char *const names[3] = {"extrude.vert", "extrude.geom", "volume.frag"};
    GLuint stages[3] = {0}, p = 0;
    bool ok = true, captures = false;
    for (int i = 0; i < 3 && ok; i++) ok = (stages[i] = extrude_stage(types[i], names[i], dirs)) != 0;
    if (ok) {
        p = glCreateProgram();
        for (int i = 0; i < 3; i++) glAttachShader(p, stages[i]);
        glBindAttribLocation(p, 0, "a_position");
        const char *captured[1] = {"gl_Position"};
        glTransformFeedbackVaryings(p, 1, captured, GL_INTERLEAVED_ATTRIBS);
        glLinkProgram(p);
        GLint linked = 0, in = 0, out = 0;
        glGetProgramiv(p, GL_LINK_STATUS, &linked);
        captures = linked;
        if (!linked) {
            /* A geometry shader that never writes gl_Position (the stub)
             * emits nothing to capture, but it may still draw. */
            glTransformFeedbackVaryings(p, 0, NULL, GL_INTERLEAVED_ATTRIBS);
            glLinkProgram(p);
            glGetProgramiv(p, GL_LINK_STATUS, &linked);
        }
        if (!linked) {
            char log[2048] = "";
            glGetProgramInfoLog(p, sizeof log, NULL, log);
            snprintf(state.extrude_error, sizeof state.extrude_error, "%s: link failed: %s", state.extrude_path, log);
            ok = false;
        } else {
            glGetProgramiv(p, GL_GEOMETRY_INPUT_TYPE, &in);
            glGetProgramiv(p, GL_GEOMETRY_OUTPUT_TYPE, &out);
            if (in != GL_TRIANGLES_ADJACENCY || out != GL_TRIANGLE_STRIP) {
                snprintf(state.extrude_error, sizeof state.extrude_error,
                         "%s: the geometry shader must take triangles_adjacency and emit a triangle_strip (its "
                         "layout qualifiers)",
                         state.extrude_path);
                ok = false;
            }
        }
    }
    for (int i = 0; i < 3; i++)
        if (stages[i]) glDeleteShader(stages[i]);
    if (!ok) {
        if (p) glDeleteProgram(p);
        return false;
    }
    if (state.extrude_prog) glDeleteProgram(state.extrude_prog);
    state.extrude_prog = p;
    state.extrude_captures = captures;
    return true;
}

/* Rebuilds the program when extrude.geom was saved (window mode). */
static void reload_extrude_program(app_t *app) {
    struct stat st;
    if (!state.extrude_path[0] || stat(state.extrude_path, &st) != 0 || st.st_mtime == state.extrude_mtime) return;
    if (!build_extrude_program(app)) log_error("%s", state.extrude_error);
}

static void use_extrude_program(const mat4 view_proj, const vol_light_t *l, float distance) {
    GLuint p = state.extrude_prog;
    vec4 light = {l->vector[0], l->vector[1], l->vector[2], l->directional ? 0.0f : 1.0f};
    glUseProgram(p);
    glUniformMatrix4fv(glGetUniformLocation(p, "u_view_proj"), 1, GL_FALSE, (const float *)view_proj);
    glUniform4fv(glGetUniformLocation(p, "u_light"), 1, light);
    glUniform1f(glGetUniformLocation(p, "u_distance"), distance);
}

static void draw_adjacent(const adjacent_mesh_t *g) {
    if (!g->index_count) return;
    glBindVertexArray(g->vao);
    glDrawElements(GL_TRIANGLES_ADJACENCY, g->index_count, GL_UNSIGNED_INT, NULL);
    glBindVertexArray(0);
}

/* The visible casters' volumes, extruded by the geometry shader as they are drawn. */
static void draw_gpu_volumes(app_t *app) {
    if (!state.extrude_prog) return;
    use_extrude_program(app_camera(app)->view_proj, &state.light, par_f(app_params(app), "extrude_distance"));
    for (int i = 0; i < VOL_CASTERS; i++)
        if (caster_on(app, i)) draw_adjacent(&state.adjacent[i]);
}

/* What extrude.geom emits for g under light l, in world space (the
 * identity for u_view_proj), captured with transform feedback and the
 * rasterizer off, into out (room for max vertices). Returns the number of
 * vertices, or -1 with the reason in why. */
static int capture_adjacent(const adjacent_mesh_t *g, const vol_light_t *l, float distance, vec4 *out, int max,
                            char *why, size_t why_size) {
    if (!state.extrude_prog) {
        snprintf(why, why_size, "%s", state.extrude_error);
        return -1;
    }
    if (!g->index_count || max <= 0 || !state.extrude_captures) return 0;
    for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; i++) continue; /* not ours to report */
    if (!state.capture_buffer) glGenBuffers(1, &state.capture_buffer);
    glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, state.capture_buffer);
    glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, (GLsizeiptr)(sizeof(vec4) * (size_t)max), NULL, GL_STREAM_READ);
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, state.capture_buffer);
    mat4 identity;
    glm_mat4_identity(identity);
    use_extrude_program(identity, l, distance);
    GLuint query[2];
    glGenQueries(2, query);
    glEnable(GL_RASTERIZER_DISCARD);
    glBeginQuery(GL_PRIMITIVES_GENERATED, query[0]);
    glBeginQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN, query[1]);
    glBeginTransformFeedback(GL_TRIANGLES);
    draw_adjacent(g);
    glEndTransformFeedback();
    glEndQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN);
    glEndQuery(GL_PRIMITIVES_GENERATED);
    glDisable(GL_RASTERIZER_DISCARD);
    GLuint generated = 0, written = 0;
    glGetQueryObjectuiv(query[0], GL_QUERY_RESULT, &generated);
    glGetQueryObjectuiv(query[1], GL_QUERY_RESULT, &written);
    glDeleteQueries(2, query);
    int n = -1;
    GLenum error = glGetError();
    if (error != GL_NO_ERROR)
        snprintf(why, why_size, "capturing what %s emits failed (GL error 0x%x)", state.extrude_path, error);
    else if (generated > written)
        snprintf(why, why_size,
                 "%s emitted %u triangles for %d input triangles; there is room for %d (two per silhouette edge, "
                 "so at most six per triangle)",
                 state.extrude_path, generated, g->index_count / 6, max / 3);
    else
        n = 3 * (int)written;
    if (n > 0) glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0, (GLsizeiptr)(sizeof(vec4) * (size_t)n), out);
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
    glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, 0);
    return n;
}

int lab06_gpu_extrude(const mesh_cpu_t *mesh, const vol_adjacency_t *adj, const vol_light_t *light, float distance,
                      vec4 *out, int max, char *why, int why_size) {
    adjacent_mesh_t g;
    if (!adjacent_mesh_init(&g, mesh, adj)) {
        snprintf(why, (size_t)why_size, "uploading the mesh failed: %s", log_last_error());
        return -1;
    }
    int n = -1;
    if (!g.index_count)
        snprintf(why, (size_t)why_size, "the adjacency does not give every edge both of its triangles");
    else
        n = capture_adjacent(&g, light, distance, out, max, why, (size_t)why_size);
    adjacent_mesh_free(&g);
    return n;
}

/* This frame's GPU quads read back, as the CPU's lie in volume_vertices
 * (each caster's first_vertex and vertex_count set): for the probe and
 * silhouette views only; the frame itself never waits for them. */
static const vec3 *read_back_gpu_volumes(const app_t *app) {
    float distance = par_f(app_params((app_t *)app), "extrude_distance");
    int n = 0;
    for (int i = 0; i < VOL_CASTERS; i++) {
        vol_caster_t *c = &state.casters[i];
        char why[sizeof state.extrude_error + SHD_PATH_MAX];
        c->first_vertex = n;
        c->vertex_count = 0;
        /* Without a program the reason is on the screen already. */
        if (!caster_on(app, i) || !state.extrude_prog) continue;
        int got = capture_adjacent(&state.adjacent[i], &state.light, distance, state.gpu_captured + n,
                                   state.gpu_capacity - n, why, sizeof why);
        if (got < 0) {
            log_error("%s", why);
            continue;
        }
        for (int k = 0; k < got; k++) {
            const float *v = state.gpu_captured[n + k];
            glm_vec3_scale((float *)v, v[3] != 0.0f ? 1.0f / v[3] : 1.0f, state.gpu_vertices[n + k]);
        }
        c->vertex_count = got;
        n += got;
    }
    return state.gpu_vertices;
}

/* ---- passes ------------------------------------------------------------------- */

/* volume_scene.frag for a pass (VOL_SCENE_*), bound; NULL when it did not compile. */
static const shd_t *scene_program(app_t *app, int mode) {
    const shd_t *s = app_variant(app, &state.scene_progs, "#define VOL_SCENE_MODE %d\n", mode);
    if (s) shd_use(s);
    return s;
}

static void draw_scene(app_t *app, int mode) {
    const app_camera_t *cam = app_camera(app);
    vol_draw_scene(&state.scene, scene_program(app, mode), cam->view_proj, &state.light, cam->eye);
}

typedef struct volume_draw_t {
    app_t *app;
    int first, count; /* vertices */
} volume_draw_t;

/* The callback stencil_pass() calls: the volumes' sides, once. */
static void draw_volumes(void *user) {
    const volume_draw_t *d = user;
    if (gpu_extrusion(d->app)) {
        draw_gpu_volumes(d->app);
        return;
    }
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
    const shd_t *s = scene_program(app, VOL_SCENE_EMISSIVE);
    if (!s) return;
    shd_set_mat4(s, "u_view_proj", (const float *)app_camera(app)->view_proj);
    shd_set_mat4(s, "u_model", (float *)m);
    shd_set_mat4(s, "u_normal_matrix", (float *)m);
    shd_set_vec3(s, "u_color", (vec3){1.0f, 0.93f, 0.7f});
    mesh_draw(&state.bulb);
}

/* ---- views ------------------------------------------------------------------- */

static void draw_flat(void *app, const vec4 rgba) {
    const shd_t *s = scene_program(app, VOL_SCENE_FLAT);
    if (s) shd_set_vec4(s, "u_flat", rgba);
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
    int edges = 0, gpu_quads = 0;
    if (gpu_extrusion(app)) {
        /* The CPU's silhouette, drawn, against the number of quads the
         * geometry shader emitted (read back): the two must agree. */
        read_back_gpu_volumes(app);
        for (int i = 0; i < VOL_CASTERS; i++) {
            gpu_quads += state.casters[i].vertex_count / VOL_VERTICES_PER_EDGE;
            if (caster_on(app, i)) find_silhouettes(&state.casters[i]);
        }
    }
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
    if (gpu_extrusion(app)) {
        snprintf(line, sizeof line, "%d quads from extrude.geom", gpu_quads);
        dbg_text(dbg, 16, 44, 2.0f, gpu_quads == edges ? (vec3){0.5f, 1.0f, 0.5f} : (vec3){1.0f, 0.4f, 0.3f}, line);
    }
}

static void volumes_view(app_t *app) {
    /* The scene a little darker, so the translucent sides stand out. */
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_EQUAL);
    glDepthMask(GL_FALSE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    draw_flat(app, (vec4){0.0f, 0.0f, 0.05f, 0.2f});
    glDepthFunc(GL_LESS);
    const unsigned programs[2] = {state.volume_prog.id, state.extrude_prog};
    for (int i = 0; i < 2; i++) {
        if (!programs[i]) continue;
        glUseProgram(programs[i]);
        glUniform4fv(glGetUniformLocation(programs[i], "u_front_color"), 1, (vec4){1.0f, 0.45f, 0.05f, 0.38f});
        glUniform4fv(glGetUniformLocation(programs[i], "u_back_color"), 1, (vec4){0.15f, 0.45f, 1.0f, 0.5f});
    }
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
    const vec3 *vertices = gpu_extrusion(app) ? read_back_gpu_volumes(app) : state.volume_vertices;
    int n = 0;
    for (int i = 0; i < VOL_CASTERS; i++) {
        const vol_caster_t *c = &state.casters[i];
        for (int k = 0; k + 2 < c->vertex_count && n < max; k += 3) {
            const vec3 *v = vertices + c->first_vertex + k;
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
    state.scene_progs.vs = "world.vert";
    state.scene_progs.fs = "volume_scene.frag";
    if (!scene_program(app, VOL_SCENE_AMBIENT) ||
        !app_shader(app, &state.volume_prog, "volume.vert", "volume.frag", NULL))
        return false;
    /* The GPU's extrusion: the casters with their neighbours, room to read
     * back what the geometry shader emits, and its program. */
    int triangles = 0;
    for (int i = 0; i < VOL_CASTERS; i++) {
        if (!adjacent_mesh_init(&state.adjacent[i], &state.casters[i].mesh, &state.casters[i].adj)) return false;
        triangles += state.casters[i].mesh.index_count / 3;
    }
    state.gpu_capacity = GPU_VERTICES_PER_TRIANGLE * triangles;
    state.gpu_captured = calloc((size_t)(state.gpu_capacity > 0 ? state.gpu_capacity : 1), sizeof(vec4));
    state.gpu_vertices = calloc((size_t)(state.gpu_capacity > 0 ? state.gpu_capacity : 1), sizeof(vec3));
    if (!state.gpu_captured || !state.gpu_vertices) return false;
    if (!build_extrude_program(app)) {
        /* Only extrusion=gpu needs it: the rest of the lab runs without. */
        if (gpu_extrusion(app)) {
            log_error("extrusion=gpu: %s", state.extrude_error);
            return false;
        }
        log_warn("extrusion=gpu stays without volumes until shaders/extrude.geom builds:\n%s", state.extrude_error);
    }
    return true;
}

static void frame(app_t *app) {
    reload_extrude_program(app);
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
        if (gpu_extrusion(app))
            snprintf(line, sizeof line, "silhouettes and extrusion on the GPU (shaders/extrude.geom)");
        else
            snprintf(line, sizeof line, "silhouettes %.2f ms, extrusion %.2f ms (CPU)", state.ms_silhouette,
                     state.ms_extrusion);
        dbg_text(app_dbg(app), 16, 16, 1.5f, (vec3){1, 1, 1}, line);
    }
    if (gpu_extrusion(app) && state.extrude_error[0]) {
        /* The first line of the reason, where the volumes are missing. */
        char line[160];
        snprintf(line, sizeof line, "%.*s", (int)strcspn(state.extrude_error, "\n"), state.extrude_error);
        dbg_text(app_dbg(app), 16, 40, 1.5f, (vec3){1.0f, 0.4f, 0.3f}, line);
    }
}

static void ui(app_t *app) {
    int edges = 0, tris = 0;
    for (int i = 0; i < VOL_CASTERS; i++) {
        edges += state.casters[i].silhouette_count;
        tris += state.casters[i].vertex_count / 3;
    }
    if (gpu_extrusion(app)) {
        ui_text("silhouettes and extrusion: shaders/extrude.geom (GPU, nothing read back)");
        if (state.extrude_error[0]) ui_text("%s", state.extrude_error);
        return;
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
    app_variants_destroy(&state.scene_progs);
    shd_destroy(&state.volume_prog);
    mesh_gpu_free(&state.bulb);
    vol_buffer_destroy(&state.buffer);
    free(state.volume_vertices);
    for (int i = 0; i < VOL_CASTERS; i++) adjacent_mesh_free(&state.adjacent[i]);
    if (state.extrude_prog) glDeleteProgram(state.extrude_prog);
    if (state.capture_buffer) glDeleteBuffers(1, &state.capture_buffer);
    free(state.gpu_captured);
    free(state.gpu_vertices);
}

LAB_MAIN(.init = init, .frame = frame, .cleanup = cleanup, .ui = ui, .report = report);
