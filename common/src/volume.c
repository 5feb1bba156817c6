/* volume — the parts of the shadow-volume types every lab links. */
#include "shadelab/volume.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "shadelab/gl.h"
#include "shadelab/light.h"
#include "shadelab/log.h"

bool vol_adjacency_alloc(vol_adjacency_t *adj, const mesh_cpu_t *mesh) {
    memset(adj, 0, sizeof *adj);
    if (mesh->index_count <= 0) return true;
    adj->edges = calloc((size_t)mesh->index_count, sizeof *adj->edges);
    if (!adj->edges) {
        log_error("out of memory for the edges of a %d-triangle mesh", mesh->index_count / 3);
        return false;
    }
    adj->capacity = mesh->index_count;
    return true;
}

void vol_adjacency_free(vol_adjacency_t *adj) {
    free(adj->edges);
    memset(adj, 0, sizeof *adj);
}

/* ---- casters ----------------------------------------------------------------- */

bool vol_caster_init(vol_caster_t *c, const char *name, const mesh_cpu_t *drawn, const mat4 model,
                     vol_adjacency_fn build) {
    memset(c, 0, sizeof *c);
    c->name = name;
    if (!mesh_append(&c->mesh, drawn)) return false;
    mesh_transform(&c->mesh, model);
    if (!mesh_weld(&c->mesh, 1e-5f) || !vol_adjacency_alloc(&c->adj, &c->mesh)) return false;
    char why[512] = "";
    if (!build(&c->mesh, &c->adj, why, (int)sizeof why)) {
        log_error("caster '%s': %s. Shadow volumes are built from silhouette edges, and an edge is a silhouette "
                  "edge only between two triangles: the mesh must be closed (watertight, every edge shared by "
                  "exactly two triangles). Close the model's holes, or give another model with --model",
                  name, why[0] ? why : "the adjacency was refused");
        return false;
    }
    if (c->adj.edge_count < 0 || c->adj.edge_count > c->adj.capacity) {
        log_error("caster '%s': the adjacency has %d edges, outside 0..%d (the room in adj->edges)", name,
                  c->adj.edge_count, c->adj.capacity);
        return false;
    }
    c->silhouette = calloc((size_t)(c->adj.edge_count > 0 ? c->adj.edge_count : 1), sizeof *c->silhouette);
    return c->silhouette != NULL;
}

void vol_caster_free(vol_caster_t *c) {
    mesh_free(&c->mesh);
    vol_adjacency_free(&c->adj);
    free(c->silhouette);
    memset(c, 0, sizeof *c);
}

const char *const vol_caster_names[VOL_CASTERS] = {"box", "torus", "knot", "bunny"};

bool vol_add_caster_objects(scene_t *scene, const vol_placement_t place[VOL_CASTERS], mesh_cpu_t *model) {
    static const float colors[VOL_CASTERS][3] = {
        {0.80f, 0.36f, 0.26f}, {0.36f, 0.56f, 0.80f}, {0.55f, 0.72f, 0.42f}, {0.85f, 0.78f, 0.62f}};
    mesh_cpu_t owned = *model;
    memset(model, 0, sizeof *model);
    bool ok = true;
    for (int i = 0; i < VOL_CASTERS; i++) {
        mesh_cpu_t m = {0};
        if (i == 0) ok = ok && mesh_box(&m, &(mesh_box_desc_t){.size = {1.0f, 1.0f, 1.0f}});
        if (i == 1)
            ok = ok &&
                 mesh_torus(&m,
                            &(mesh_torus_desc_t){
                                .ring_radius = 0.62f, .tube_radius = 0.2f, .ring_segments = 48, .tube_segments = 20});
        if (i == 2)
            ok = ok &&
                 mesh_torus_knot(&m, &(mesh_torus_knot_desc_t){
                                         .radius = 0.75f, .tube_radius = 0.14f, .segments = 200, .tube_segments = 14});
        if (i == 3) m = owned;
        if (!ok) {
            mesh_free(&m);
            if (i < 3) mesh_free(&owned);
            return false;
        }
        mat4 t;
        glm_translate_make(t, (float *)place[i].position);
        glm_rotate_y(t, glm_rad(place[i].yaw), t);
        glm_rotate_x(t, glm_rad(place[i].tilt), t);
        ok = scene_add(scene, vol_caster_names[i], &m, t, colors[i], true) != NULL;
    }
    return ok;
}

scene_object_t *vol_caster_object(scene_t *scene, int i) {
    for (int k = 0; scene && i >= 0 && i < VOL_CASTERS && k < scene->count; k++)
        if (scene->objects[k].caster && !strcmp(scene->objects[k].name, vol_caster_names[i])) return &scene->objects[k];
    return NULL;
}

bool vol_casters_init(vol_caster_t casters[VOL_CASTERS], scene_t *scene, const char *model_path,
                      vol_adjacency_fn build) {
    for (int i = 0; i < VOL_CASTERS; i++) {
        scene_object_t *o = vol_caster_object(scene, i);
        if (!o) {
            log_error("the scene has no caster '%s' (build it with vol_add_caster_objects)", vol_caster_names[i]);
            return false;
        }
        const char *name = i == VOL_CASTERS - 1 && model_path ? model_path : vol_caster_names[i];
        if (!vol_caster_init(&casters[i], name, &o->mesh, o->model, build)) return false;
        casters[i].object = o;
    }
    return true;
}

void vol_show_casters(scene_t *scene, const par_set_t *params) {
    for (int i = 0; i < VOL_CASTERS; i++) {
        scene_object_t *o = vol_caster_object(scene, i);
        if (o) o->hidden = !par_b(params, vol_caster_names[i]);
    }
}

/* ---- the vertex buffer -------------------------------------------------------- */

bool vol_buffer_create(vol_buffer_t *b, int components) {
    memset(b, 0, sizeof *b);
    b->components = components;
    glGenVertexArrays(1, &b->vao);
    glGenBuffers(1, &b->vbo);
    glBindVertexArray(b->vao);
    glBindBuffer(GL_ARRAY_BUFFER, b->vbo);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(sizeof(float) * (size_t)components), NULL, GL_STREAM_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, components, GL_FLOAT, GL_FALSE, (GLsizei)(sizeof(float) * (size_t)components), (void *)0);
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    return gl_check("creating the volume buffer");
}

void vol_buffer_upload(vol_buffer_t *b, const float *vertices, int count) {
    glBindBuffer(GL_ARRAY_BUFFER, b->vbo);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(sizeof(float) * (size_t)b->components * (size_t)(count > 0 ? count : 1)),
                 count > 0 ? vertices : NULL, GL_STREAM_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void vol_buffer_draw(const vol_buffer_t *b, int first, int count) {
    if (count <= 0) return;
    glBindVertexArray(b->vao);
    glDrawArrays(GL_TRIANGLES, first, count);
    glBindVertexArray(0);
}

void vol_buffer_destroy(vol_buffer_t *b) {
    if (b->vbo) glDeleteBuffers(1, &b->vbo);
    if (b->vao) glDeleteVertexArrays(1, &b->vao);
    memset(b, 0, sizeof *b);
}

/* ---- state, light, views -------------------------------------------------------- */

int vol_checked_count(int n, int max, const char *what) {
    static bool warned;
    if (n >= 0 && n <= max) return n;
    if (!warned) log_error("%s returned %d, outside 0..%d; using 0", what, n, max);
    warned = true;
    return 0;
}

void vol_default_state(void) {
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_STENCIL_TEST);
    glStencilMask(0xff);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glCullFace(GL_BACK);
}

void vol_draw_scene(const scene_t *scene, const shd_t *s, const mat4 view_proj, const vol_light_t *light,
                    const vec3 eye) {
    if (!s) return;
    shd_use(s);
    shd_set_mat4(s, "u_view_proj", (const float *)view_proj);
    light_t l = {.type = light->directional ? LIGHT_DIRECTIONAL : LIGHT_POINT};
    glm_vec3_copy((float *)light->vector, light->directional ? l.direction : l.position);
    light_set_uniforms(&l, 0.0f, eye, s);
    scene_draw(scene, s, false);
}

void vol_light_from_params(const par_set_t *p, double time, vol_light_t *out) {
    out->directional = par_i(p, "light_type") == 1;
    float t = par_b(p, "animate") ? (float)time * 0.5f : 0.0f;
    if (out->directional) {
        light_direction(par_f(p, "azimuth") + glm_deg(t), par_f(p, "elevation"), out->vector);
    } else {
        glm_vec3_copy((float *)par_v3(p, "light_position"), out->vector);
        out->vector[0] += 1.5f * sinf(t);
        out->vector[2] += 1.5f * (1.0f - cosf(t));
    }
}

/* Classes of the counts view: a stencil test each (GL compares ref & mask
 * with stencil & mask), a colour and a label. Negative counts wrap to
 * 128..255 (bit 7 set); "3+" also passes them, so they are drawn after it. */
static const struct {
    unsigned func;
    int ref, mask;
    float rgba[4];
    const char *label;
} count_classes[] = {
    {GL_EQUAL, 0, 0xff, {0.25f, 0.50f, 0.90f, 0.30f}, "0 (lit)"},
    {GL_EQUAL, 1, 0xff, {0.98f, 0.80f, 0.20f, 0.75f}, "1"},
    {GL_EQUAL, 2, 0xff, {0.96f, 0.45f, 0.12f, 0.75f}, "2"},
    {GL_LESS, 2, 0xff, {0.82f, 0.08f, 0.32f, 0.75f}, "3+"},
    {GL_EQUAL, 0x80, 0x80, {0.70f, 0.25f, 0.95f, 0.90f}, "<0 (wrapped)"},
};

void vol_draw_counts(dbg_t *dbg, dbg_rect_t rect, vol_flat_fn draw_flat, void *user, const char *title) {
    int n = (int)(sizeof count_classes / sizeof count_classes[0]);
    for (int k = 0; k < n; k++) {
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_EQUAL);
        glDepthMask(GL_FALSE);
        glEnable(GL_STENCIL_TEST);
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
        glStencilFunc(count_classes[k].func, count_classes[k].ref, (unsigned)count_classes[k].mask);
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        draw_flat(user, count_classes[k].rgba);
        vol_default_state();
    }
    /* The legend after every class is drawn: an overlay drawn after it
     * would tint it with the surface beneath. */
    for (int k = 0; k < n; k++) {
        dbg_rect_t r = {rect.x + 16 + k * 104, rect.y + rect.h - 34, 16, 16};
        dbg_fill(dbg, r, (vec4){count_classes[k].rgba[0], count_classes[k].rgba[1], count_classes[k].rgba[2], 1.0f});
        dbg_text(dbg, r.x + 22, r.y + 2, 1.5f, (vec3){1, 1, 1}, count_classes[k].label);
    }
    if (title) dbg_text(dbg, rect.x + 16, rect.y + rect.h - 58, 1.5f, (vec3){1, 1, 1}, title);
}
