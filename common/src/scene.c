#include "shadelab/scene.h"

#include <math.h>
#include <string.h>

#include "shadelab/log.h"

/* Refuses (false, message logged, the mesh freed) a mesh with a position or
 * normal that is not finite: it would vanish and take the scene's bounds with it. */
static bool finite_mesh(const char *name, mesh_cpu_t *mesh) {
    int bad = 0;
    for (int v = 0; v < mesh->vertex_count; v++)
        for (int k = 0; k < 3; k++)
            bad += !isfinite(mesh->positions[v][k]) || (mesh->normals && !isfinite(mesh->normals[v][k]));
    if (bad) {
        log_error("scene: object '%s' has %d position or normal value%s that %s not finite (infinity or NaN); it "
                  "would vanish and take the scene's bounds with it: repair the mesh",
                  name ? name : "?", bad, bad == 1 ? "" : "s", bad == 1 ? "is" : "are");
        mesh_free(mesh);
        return false;
    }
    return true;
}

scene_object_t *scene_add(scene_t *s, const char *name, mesh_cpu_t *mesh, const mat4 model, const vec3 color,
                          bool caster) {
    if (s->count >= SCENE_MAX_OBJECTS) {
        log_error("scene: more than %d objects", SCENE_MAX_OBJECTS);
        mesh_free(mesh);
        return NULL;
    }
    if (!finite_mesh(name, mesh)) return NULL;
    scene_object_t *o = &s->objects[s->count];
    memset(o, 0, sizeof *o);
    o->name = name;
    o->mesh = *mesh;
    memset(mesh, 0, sizeof *mesh);
    if (!s->cpu_only && !mesh_upload(&o->gpu, &o->mesh)) {
        mesh_free(&o->mesh);
        return NULL;
    }
    glm_mat4_copy((vec4 *)model, o->model);
    glm_vec3_copy((float *)color, o->color);
    o->caster = caster;
    s->count++;
    return o;
}

bool scene_set_mesh(scene_t *scene, scene_object_t *o, mesh_cpu_t *mesh) {
    if (!finite_mesh(o->name, mesh)) return false;
    mesh_gpu_t gpu = {0};
    if (!scene->cpu_only && !mesh_upload(&gpu, mesh)) {
        mesh_free(mesh);
        return false;
    }
    mesh_free(&o->mesh);
    mesh_gpu_free(&o->gpu);
    o->mesh = *mesh, o->gpu = gpu;
    memset(mesh, 0, sizeof *mesh);
    return true;
}

void scene_destroy(scene_t *s) {
    for (int i = 0; i < s->count; i++) {
        mesh_free(&s->objects[i].mesh);
        if (!s->cpu_only) mesh_gpu_free(&s->objects[i].gpu);
    }
    s->count = 0;
}

void scene_draw_object(const scene_object_t *o, const shd_t *shd) {
    mat4 nm;
    glm_mat4_inv((vec4 *)o->model, nm);
    glm_mat4_transpose(nm);
    shd_set_mat4(shd, "u_model", (const float *)o->model);
    shd_set_mat4(shd, "u_normal_matrix", (const float *)nm);
    shd_set_vec3(shd, "u_color", o->color);
    mesh_draw(&o->gpu);
}

void scene_draw(const scene_t *s, const shd_t *shd, bool casters_only) {
    for (int i = 0; i < s->count; i++) {
        const scene_object_t *o = &s->objects[i];
        if (o->hidden || (casters_only && !o->caster)) continue;
        scene_draw_object(o, shd);
    }
}

bool scene_world_mesh(const scene_t *s, bool casters_only, mesh_cpu_t *out) {
    memset(out, 0, sizeof *out);
    for (int i = 0; i < s->count; i++) {
        const scene_object_t *o = &s->objects[i];
        if (o->hidden || (casters_only && !o->caster)) continue;
        mesh_cpu_t copy = {0};
        if (!mesh_alloc(&copy, o->mesh.vertex_count, o->mesh.index_count)) return false;
        memcpy(copy.positions, o->mesh.positions, sizeof(vec3) * (size_t)copy.vertex_count);
        memcpy(copy.normals, o->mesh.normals, sizeof(vec3) * (size_t)copy.vertex_count);
        memcpy(copy.uvs, o->mesh.uvs, sizeof(vec2) * (size_t)copy.vertex_count);
        memcpy(copy.indices, o->mesh.indices, sizeof(uint32_t) * (size_t)copy.index_count);
        mesh_transform(&copy, o->model);
        bool ok = mesh_append(out, &copy);
        mesh_free(&copy);
        if (!ok) return false;
    }
    return true;
}

/* Grows b to hold object o's world-space vertices. */
static void grow_bounds(mesh_bounds_t *b, const scene_object_t *o) {
    for (int v = 0; v < o->mesh.vertex_count; v++) {
        vec3 p;
        glm_mat4_mulv3((vec4 *)o->model, o->mesh.positions[v], 1.0f, p);
        /* scene_add refuses such points; a model matrix could still make
         * one, and one infinite corner would take the scene's shadows. */
        if (!isfinite(p[0]) || !isfinite(p[1]) || !isfinite(p[2])) continue;
        glm_vec3_minv(b->min, p, b->min);
        glm_vec3_maxv(b->max, p, b->max);
    }
}

mesh_bounds_t scene_object_bounds(const scene_object_t *o) {
    mesh_bounds_t b = {{INFINITY, INFINITY, INFINITY}, {-INFINITY, -INFINITY, -INFINITY}};
    grow_bounds(&b, o);
    return b;
}

mesh_bounds_t scene_bounds(const scene_t *s, bool casters_only) {
    mesh_bounds_t b = {{INFINITY, INFINITY, INFINITY}, {-INFINITY, -INFINITY, -INFINITY}};
    for (int i = 0; i < s->count; i++) {
        const scene_object_t *o = &s->objects[i];
        if (!o->hidden && (!casters_only || o->caster)) grow_bounds(&b, o);
    }
    return b;
}
