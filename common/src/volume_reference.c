/* volume_reference — the kit's implementation of the shadow-volume steps
 * (library shadelab_volume). Lab 06 asks students to write these; the labs
 * after it link this library instead. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "shadelab/gl.h"
#include "shadelab/log.h"
#include "shadelab/volume.h"

/* ---- adjacency ------------------------------------------------------------ */

/* Every triangle contributes three half-edges. Sorting them by their
 * undirected key (lower vertex, higher vertex) puts the uses of each edge
 * next to each other, so one pass over the sorted list finds the pairs and
 * every edge that is not shared by exactly two triangles: O(n log n). */
typedef struct half_edge_t {
    uint32_t lo, hi; /* undirected key */
    uint32_t from;   /* the direction this triangle runs through it: from -> the other */
    uint32_t tri;
} half_edge_t;

static int by_key(const void *a, const void *b) {
    const half_edge_t *p = a, *q = b;
    if (p->lo != q->lo) return p->lo < q->lo ? -1 : 1;
    if (p->hi != q->hi) return p->hi < q->hi ? -1 : 1;
    return p->tri < q->tri ? -1 : p->tri > q->tri;
}

bool vol_build_adjacency(const mesh_cpu_t *mesh, vol_adjacency_t *adj, char *why, int why_size) {
    int tris = mesh->index_count / 3, n = 3 * tris;
    adj->edge_count = 0;
    half_edge_t *h = malloc(sizeof *h * (size_t)(n > 0 ? n : 1));
    if (!h) {
        snprintf(why, (size_t)why_size, "out of memory for %d half-edges", n);
        return false;
    }
    int degenerate = 0;
    for (int t = 0; t < tris; t++)
        for (int k = 0; k < 3; k++) {
            uint32_t a = mesh->indices[3 * t + k], b = mesh->indices[3 * t + (k + 1) % 3];
            degenerate += a == b;
            h[3 * t + k] = (half_edge_t){a < b ? a : b, a < b ? b : a, a, (uint32_t)t};
        }
    qsort(h, (size_t)n, sizeof *h, by_key);
    int open = 0, crowded = 0, same_way = 0;
    for (int i = 0; i < n;) {
        int j = i + 1;
        while (j < n && h[j].lo == h[i].lo && h[j].hi == h[i].hi) j++;
        if (j - i == 1) {
            open++;
        } else if (j - i > 2) {
            crowded++;
        } else if (h[i].from == h[i + 1].from) {
            same_way++; /* both triangles run the same way: inconsistent winding */
        } else if (adj->edge_count < adj->capacity) {
            uint32_t other = h[i].from == h[i].lo ? h[i].hi : h[i].lo;
            adj->edges[adj->edge_count++] = (vol_edge_t){{h[i].from, other}, {h[i].tri, h[i + 1].tri}};
        }
        i = j;
    }
    free(h);
    if (open || crowded || same_way || degenerate) {
        snprintf(why, (size_t)why_size,
                 "the mesh is not closed: %d edges belong to one triangle only, %d to more than two, %d are run "
                 "through the same way by both their triangles, %d triangles are degenerate",
                 open, crowded, same_way, degenerate);
        adj->edge_count = 0;
        return false;
    }
    return true;
}

/* ---- silhouette ----------------------------------------------------------- */

bool vol_faces_light(const mesh_cpu_t *mesh, int triangle, const vol_light_t *light) {
    const uint32_t *i = mesh->indices + 3 * triangle;
    vec3 e1, e2, n, to_light;
    glm_vec3_sub(mesh->positions[i[1]], mesh->positions[i[0]], e1);
    glm_vec3_sub(mesh->positions[i[2]], mesh->positions[i[0]], e2);
    glm_vec3_cross(e1, e2, n);
    if (light->directional)
        glm_vec3_copy((float *)light->vector, to_light);
    else
        glm_vec3_sub((float *)light->vector, mesh->positions[i[0]], to_light);
    return glm_vec3_dot(n, to_light) > 0.0f;
}

int vol_find_silhouette(const mesh_cpu_t *mesh, const vol_adjacency_t *adj, const vol_light_t *light,
                        vol_segment_t *out) {
    int count = 0;
    for (int e = 0; e < adj->edge_count; e++) {
        const vol_edge_t *edge = &adj->edges[e];
        bool f0 = vol_faces_light(mesh, (int)edge->tri[0], light), f1 = vol_faces_light(mesh, (int)edge->tri[1], light);
        if (f0 == f1) continue;
        /* tri[0] runs v[0] -> v[1]; tri[1] the other way. */
        out[count++] = f0 ? (vol_segment_t){{edge->v[0], edge->v[1]}} : (vol_segment_t){{edge->v[1], edge->v[0]}};
    }
    return count;
}

/* ---- extrusion ------------------------------------------------------------ */

void vol_extrude_point(const vec3 v, const vol_light_t *light, float distance, vec3 out) {
    vec3 away;
    if (light->directional) {
        glm_vec3_negate_to((float *)light->vector, away);
    } else {
        glm_vec3_sub((float *)v, (float *)light->vector, away);
        glm_vec3_normalize(away);
    }
    glm_vec3_copy((float *)v, out);
    glm_vec3_muladds(away, distance, out);
}

/* The light-facing triangle runs a -> b; the side of the volume continues
 * that surface, so it must run through the edge the other way, b -> a, to
 * be wound consistently with it: triangles (b, a, a') and (b, a', b'). */
int vol_extrude_silhouette(const mesh_cpu_t *mesh, const vol_segment_t *edges, int count, const vol_light_t *light,
                           float distance, vec3 *out) {
    for (int e = 0; e < count; e++) {
        const float *a = mesh->positions[edges[e].v[0]], *b = mesh->positions[edges[e].v[1]];
        vec3 a2, b2;
        vol_extrude_point(a, light, distance, a2);
        vol_extrude_point(b, light, distance, b2);
        vec3 *q = out + VOL_VERTICES_PER_EDGE * e;
        glm_vec3_copy((float *)b, q[0]);
        glm_vec3_copy((float *)a, q[1]);
        glm_vec3_copy(a2, q[2]);
        glm_vec3_copy((float *)b, q[3]);
        glm_vec3_copy(a2, q[4]);
        glm_vec3_copy(b2, q[5]);
    }
    return VOL_VERTICES_PER_EDGE * count;
}

/* ---- the z-pass passes ---------------------------------------------------- */

void vol_ambient_pass_state(void) {
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

void vol_zpass_stencil(bool single_pass, vol_draw_fn draw_volumes, void *user) {
    /* Count only: no colour, and the volumes must not hide what is behind
     * them from each other, so no depth writes; the depth test stays on so
     * only faces in front of the visible surface count. */
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilMask(0xff);
    if (single_pass) {
        /* Both sides at once: the order of +1 and -1 at a pixel is arbitrary,
         * so the count may go below 0 on the way; wrapping keeps the sum right. */
        glDisable(GL_CULL_FACE);
        glStencilOpSeparate(GL_FRONT, GL_KEEP, GL_KEEP, GL_INCR_WRAP);
        glStencilOpSeparate(GL_BACK, GL_KEEP, GL_KEEP, GL_DECR_WRAP);
        draw_volumes(user);
    } else {
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK); /* front faces: entering a volume */
        glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
        draw_volumes(user);
        glCullFace(GL_FRONT); /* back faces: leaving it */
        glStencilOp(GL_KEEP, GL_KEEP, GL_DECR);
        draw_volumes(user);
        glCullFace(GL_BACK);
        glDisable(GL_CULL_FACE);
    }
}

void vol_lit_pass_state(void) {
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_FALSE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_EQUAL); /* exactly the surfaces the ambient pass left visible */
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 0, 0xff); /* outside every volume */
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE); /* added to the ambient image */
}
