#include "shadelab/shadow.h"

#include <math.h>
#include <string.h>

#include "shadelab/gl.h"
#include "shadelab/log.h"

/* A shadow map's depth texture (or array of them): nearest filtering, as
 * the labs compare single texels (PCF is lab 05's); outside the map the
 * border reads as far, i.e. lit. */
static tex_desc_t depth_desc(tex_kind_t kind, int size, int layers, unsigned format) {
    return (tex_desc_t){.kind = kind,
                        .width = size,
                        .height = size,
                        .layers = layers,
                        .format = format,
                        .nearest = true,
                        .border_white = true};
}

bool shadow_map_resize(shadow_map_t *m, int size, unsigned format) {
    if (!format) format = GL_DEPTH_COMPONENT24;
    if (m->size == size && m->format == format && m->depth.id) return true;
    fbo_destroy(&m->fbo);
    tex_destroy(&m->depth);
    m->size = size;
    m->format = format;
    tex_desc_t d = depth_desc(TEX_DEPTH, size, 0, format);
    return tex_create(&m->depth, &d) && fbo_create(&m->fbo, &(fbo_desc_t){.depth = &m->depth});
}

void shadow_map_destroy(shadow_map_t *m) {
    fbo_destroy(&m->fbo);
    tex_destroy(&m->depth);
    m->size = 0;
}

bool shadow_array_resize(shadow_array_t *a, int count, int size, unsigned format) {
    if (!format) format = GL_DEPTH_COMPONENT24;
    if (a->count == count && a->size == size && a->format == format && a->depth.id) return true;
    if (count < 1 || count > SHADOW_ARRAY_MAX) {
        log_error("shadow_array_resize: %d maps asked for; an array holds 1 to %d", count, SHADOW_ARRAY_MAX);
        return false;
    }
    shadow_array_destroy(a);
    tex_desc_t d = depth_desc(TEX_DEPTH_ARRAY, size, count, format);
    if (!tex_create(&a->depth, &d)) return false;
    a->count = count;
    a->size = size;
    a->format = format;
    for (int i = 0; i < count; i++) {
        shadow_map_t *m = &a->maps[i];
        m->depth = a->depth;
        m->size = size;
        m->format = format;
        m->layer = i;
        if (!fbo_create(&m->fbo, &(fbo_desc_t){.depth = &a->depth, .layer = i})) {
            shadow_array_destroy(a);
            return false;
        }
    }
    return true;
}

void shadow_array_destroy(shadow_array_t *a) {
    for (int i = 0; i < SHADOW_ARRAY_MAX; i++) {
        fbo_destroy(&a->maps[i].fbo);
        memset(&a->maps[i].depth, 0, sizeof a->maps[i].depth); /* the array's, freed below */
        a->maps[i].size = 0;
    }
    tex_destroy(&a->depth);
    a->count = a->size = 0;
}

void shadow_map_set_camera(shadow_map_t *m, const mat4 view, const mat4 proj) {
    glm_mat4_copy((vec4 *)view, m->view);
    glm_mat4_copy((vec4 *)proj, m->proj);
    glm_mat4_mul(m->proj, m->view, m->view_proj);
    m->orthographic = proj[3][3] == 1.0f;
    /* Invert the depth rows of glm_ortho / glm_perspective. */
    if (m->orthographic) {
        m->znear = (proj[3][2] + 1.0f) / proj[2][2];
        m->zfar = (proj[3][2] - 1.0f) / proj[2][2];
    } else {
        m->znear = proj[3][2] / (proj[2][2] - 1.0f);
        m->zfar = proj[3][2] / (proj[2][2] + 1.0f);
    }
}

void shadow_map_render(const shadow_map_t *m, const scene_t *scene, const shd_t *depth_prog) {
    fbo_bind(&m->fbo);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    shd_use(depth_prog);
    shd_set_mat4(depth_prog, "u_view_proj", (const float *)m->view_proj);
    scene_draw(scene, depth_prog, true);
}

void shadow_map_bind(const shadow_map_t *m, const shd_t *prog, int unit) {
    tex_bind(&m->depth, unit);
    shd_set_int(prog, "u_shadow_map", unit);
    shd_set_mat4(prog, "u_light_view_proj", (const float *)m->view_proj);
}

void shadow_map_show(const shadow_map_t *m, dbg_t *dbg, dbg_rect_t rect) {
    dbg_draw_texture(dbg, &m->depth,
                     &(dbg_tex_view_t){.mode = DBG_TEX_DEPTH,
                                       .znear = m->znear,
                                       .zfar = m->zfar,
                                       .orthographic = m->orthographic,
                                       .face = m->layer,
                                       .rect = rect});
}

void shadow_fit_directional(const vec3 direction, const mesh_bounds_t *b, mat4 view, mat4 proj) {
    vec3 centre, extent, eye, up = {0.0f, 1.0f, 0.0f};
    glm_vec3_center((float *)b->min, (float *)b->max, centre);
    glm_vec3_sub((float *)b->max, (float *)b->min, extent);
    float radius = 0.5f * glm_vec3_norm(extent);
    if (fabsf(direction[1]) > 0.99f) glm_vec3_copy((vec3){0.0f, 0.0f, -1.0f}, up);
    glm_vec3_scale((float *)direction, 2.0f * radius, eye);
    glm_vec3_add(eye, centre, eye);
    glm_lookat(eye, centre, up, view);
    vec3 lo = {INFINITY, INFINITY, INFINITY}, hi = {-INFINITY, -INFINITY, -INFINITY};
    for (int i = 0; i < 8; i++) {
        vec3 p = {i & 1 ? b->max[0] : b->min[0], i & 2 ? b->max[1] : b->min[1], i & 4 ? b->max[2] : b->min[2]};
        glm_mat4_mulv3(view, p, 1.0f, p);
        glm_vec3_minv(lo, p, lo);
        glm_vec3_maxv(hi, p, hi);
    }
    glm_ortho(lo[0], hi[0], lo[1], hi[1], -hi[2], -lo[2], proj);
}
