/* Lab 06 — the solution, written out in full: edge adjacency, silhouettes,
 * extrusion and the GL state of the three z-pass passes. This file is also
 * the kit's own copy of these steps, which the labs after this one link:
 * the build compiles it a second time, with the functions renamed to vol_
 * (volume.h), into the library shadelab_volume (common/CMakeLists.txt). */
#include "student.h"

#include <stdio.h>
#include <stdlib.h>

#include "shadelab/gl.h"

/* ---- (1) adjacency ---------------------------------------------------------- */

/* One use of an edge by a triangle: the undirected key (lo, hi), the vertex
 * the triangle runs through it from, and the triangle. */
typedef struct half_edge_t {
    uint32_t lo, hi;
    uint32_t from;
    uint32_t tri;
} half_edge_t;

static int compare_half_edges(const void *x, const void *y) {
    const half_edge_t *p = x, *q = y;
    if (p->lo != q->lo) return p->lo < q->lo ? -1 : 1;
    if (p->hi != q->hi) return p->hi < q->hi ? -1 : 1;
    return p->tri < q->tri ? -1 : p->tri > q->tri;
}

bool build_adjacency(const mesh_cpu_t *mesh, vol_adjacency_t *adj, char *why, int why_size) {
    int tris = mesh->index_count / 3, n = 3 * tris;
    adj->edge_count = 0;
    half_edge_t *h = malloc(sizeof *h * (size_t)(n > 0 ? n : 1));
    if (!h) {
        snprintf(why, (size_t)why_size, "out of memory for %d half-edges", n);
        return false;
    }
    for (int t = 0; t < tris; t++)
        for (int k = 0; k < 3; k++) {
            uint32_t a = mesh->indices[3 * t + k], b = mesh->indices[3 * t + (k + 1) % 3];
            h[3 * t + k] = (half_edge_t){a < b ? a : b, a < b ? b : a, a, (uint32_t)t};
        }
    /* Sorting by the key puts all uses of an edge next to each other. */
    qsort(h, (size_t)n, sizeof *h, compare_half_edges);
    int open = 0, crowded = 0, same_way = 0;
    for (int i = 0; i < n;) {
        int j = i + 1;
        while (j < n && h[j].lo == h[i].lo && h[j].hi == h[i].hi) j++;
        if (j - i == 1) {
            open++;
        } else if (j - i > 2) {
            crowded++;
        } else if (h[i].from == h[i + 1].from) {
            same_way++;
        } else if (adj->edge_count < adj->capacity) {
            uint32_t to = h[i].from == h[i].lo ? h[i].hi : h[i].lo;
            adj->edges[adj->edge_count++] = (vol_edge_t){{h[i].from, to}, {h[i].tri, h[i + 1].tri}};
        }
        i = j;
    }
    free(h);
    if (open || crowded || same_way) {
        snprintf(why, (size_t)why_size,
                 "the mesh is not closed: %d edges belong to one triangle only, %d to more than two, %d are run "
                 "through the same way by both their triangles",
                 open, crowded, same_way);
        adj->edge_count = 0;
        return false;
    }
    return true;
}

/* ---- (2) silhouette ------------------------------------------------------------ */

bool faces_light(const mesh_cpu_t *mesh, int triangle, const vol_light_t *light) {
    const uint32_t *i = mesh->indices + 3 * triangle;
    const float *a = mesh->positions[i[0]], *b = mesh->positions[i[1]], *c = mesh->positions[i[2]];
    vec3 e1, e2, n, to_light;
    glm_vec3_sub((float *)b, (float *)a, e1);
    glm_vec3_sub((float *)c, (float *)a, e2);
    glm_vec3_cross(e1, e2, n);
    if (light->directional)
        glm_vec3_copy((float *)light->vector, to_light);
    else
        glm_vec3_sub((float *)light->vector, (float *)a, to_light);
    return glm_vec3_dot(n, to_light) > 0.0f;
}

int find_silhouette(const mesh_cpu_t *mesh, const vol_adjacency_t *adj, const vol_light_t *light, vol_segment_t *out) {
    int count = 0;
    for (int e = 0; e < adj->edge_count; e++) {
        const vol_edge_t *edge = &adj->edges[e];
        bool f0 = faces_light(mesh, (int)edge->tri[0], light);
        bool f1 = faces_light(mesh, (int)edge->tri[1], light);
        if (f0 == f1) continue;
        /* tri[0] runs through the edge v[0] -> v[1], tri[1] the other way. */
        if (f0)
            out[count++] = (vol_segment_t){{edge->v[0], edge->v[1]}};
        else
            out[count++] = (vol_segment_t){{edge->v[1], edge->v[0]}};
    }
    return count;
}

/* ---- (3) extrusion --------------------------------------------------------------- */

int extrude_silhouette(const mesh_cpu_t *mesh, const vol_segment_t *edges, int count, const vol_light_t *light,
                       float distance, vec3 *out) {
    for (int e = 0; e < count; e++) {
        const float *a = mesh->positions[edges[e].v[0]], *b = mesh->positions[edges[e].v[1]];
        /* moved[0] = a', moved[1] = b': each end moved `distance` away from the light. */
        const float *ends[2] = {a, b};
        vec3 moved[2];
        for (int k = 0; k < 2; k++) {
            vec3 away;
            if (light->directional) {
                glm_vec3_negate_to((float *)light->vector, away);
            } else {
                glm_vec3_sub((float *)ends[k], (float *)light->vector, away);
                glm_vec3_normalize(away);
            }
            glm_vec3_copy((float *)ends[k], moved[k]);
            glm_vec3_muladds(away, distance, moved[k]);
        }
        /* The light-facing triangle runs a -> b; the side continues its
         * surface, so it runs through the edge b -> a: (b, a, a'), (b, a', b'). */
        vec3 *q = out + VOL_VERTICES_PER_EDGE * e;
        glm_vec3_copy((float *)b, q[0]);
        glm_vec3_copy((float *)a, q[1]);
        glm_vec3_copy(moved[0], q[2]);
        glm_vec3_copy((float *)b, q[3]);
        glm_vec3_copy(moved[0], q[4]);
        glm_vec3_copy(moved[1], q[5]);
    }
    return VOL_VERTICES_PER_EDGE * count;
}

/* ---- (4) the passes ---------------------------------------------------------------- */

void ambient_pass_state(void) {
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

void stencil_pass(bool single_pass, vol_draw_fn draw_volumes, void *user) {
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilMask(0xff);
    if (single_pass) {
        glDisable(GL_CULL_FACE);
        glStencilOpSeparate(GL_FRONT, GL_KEEP, GL_KEEP, GL_INCR_WRAP);
        glStencilOpSeparate(GL_BACK, GL_KEEP, GL_KEEP, GL_DECR_WRAP);
        draw_volumes(user);
    } else {
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK); /* front faces: +1 */
        glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
        draw_volumes(user);
        glCullFace(GL_FRONT); /* back faces: -1 */
        glStencilOp(GL_KEEP, GL_KEEP, GL_DECR);
        draw_volumes(user);
        glCullFace(GL_BACK);
        glDisable(GL_CULL_FACE);
    }
}

void lit_pass_state(void) {
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_FALSE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_EQUAL);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
}
