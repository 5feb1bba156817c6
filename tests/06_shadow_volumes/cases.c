/* Lab 06 — the meshes, lights and references both halves of the tests use
 * (cases.h). */
#include "cases.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "shadelab/log.h"

const char *const mesh_names[MESH_COUNT] = {"box", "torus", "knot", "bunny", "100k-triangle knot"};

bool make_mesh(int which, const char *root, mesh_cpu_t *m) {
    char bunny[1024];
    snprintf(bunny, sizeof bunny, "%s/assets/bunny.gltf", root);
    bool ok = which == MESH_BOX     ? mesh_box(m, &(mesh_box_desc_t){.size = {1.0f, 0.6f, 1.4f}})
              : which == MESH_TORUS ? mesh_torus(m, &(mesh_torus_desc_t){.ring_segments = 32, .tube_segments = 12})
              : which == MESH_KNOT ? mesh_torus_knot(m, &(mesh_torus_knot_desc_t){.segments = 120, .tube_segments = 10})
              : which == MESH_BUNNY
                  ? mesh_load_gltf(m, bunny)
                  : mesh_torus_knot(m, &(mesh_torus_knot_desc_t){.segments = 2500, .tube_segments = 20});
    if (!ok) return false;
    if (which != MESH_BIG_KNOT) {
        /* Off the axes, so no triangle is edge-on to the lights below by accident. */
        mat4 t;
        glm_translate_make(t, (vec3){0.3f, 0.2f, -0.1f});
        glm_rotate(t, 0.4f, (vec3){0.3f, 1.0f, 0.2f});
        mesh_transform(m, t);
    }
    return mesh_weld(m, 1e-5f);
}

/* A closed box with a fin on the first edge of each of the triangles
 * `on`: each of those edges gets a third triangle, and each fin two edges
 * of its own with one triangle. */
static bool box_with_fins(mesh_cpu_t *m, const int *on, int fins) {
    mesh_cpu_t box;
    if (!mesh_box(&box, &(mesh_box_desc_t){.welded = true})) return false;
    bool ok = mesh_alloc(m, box.vertex_count + fins, box.index_count + 3 * fins);
    if (ok) {
        memcpy(m->positions, box.positions, sizeof(vec3) * (size_t)box.vertex_count);
        memcpy(m->indices, box.indices, sizeof(uint32_t) * (size_t)box.index_count);
        for (int f = 0; f < fins; f++) {
            uint32_t tip = (uint32_t)(box.vertex_count + f), *t = m->indices + box.index_count + 3 * f;
            glm_vec3_copy((vec3){3.0f, 3.0f + (float)f, 3.0f}, m->positions[tip]);
            t[0] = box.indices[3 * on[f]];
            t[1] = box.indices[3 * on[f] + 1];
            t[2] = tip;
        }
    }
    mesh_free(&box);
    return ok;
}

bool make_bad_mesh(int which, mesh_cpu_t *m) {
    if (which == 0) {
        if (!mesh_box(m, &(mesh_box_desc_t){.welded = true})) return false;
        m->index_count -= 6; /* the last face gone: a hole with 4 edges */
        return true;
    }
    /* Fins on one edge, or on three edges of three different faces. */
    if (which == 1) return box_with_fins(m, (const int[]){0}, 1);
    if (which == 3) return box_with_fins(m, (const int[]){0, 4, 8}, 3);
    /* Two closed tetrahedra sharing one edge: four triangles on it, which
     * pair off if half-edges are matched greedily. */
    if (!mesh_alloc(m, 6, 24)) return false;
    const float p[6][3] = {{0, 0, 0}, {1, 0, 0}, {0.5f, 1, 0.3f}, {0.5f, 0.2f, 1}, {0.5f, -1, 0.3f}, {0.5f, 0.2f, -1}};
    for (int i = 0; i < 6; i++) glm_vec3_copy((float *)p[i], m->positions[i]);
    /* Each tetrahedron (0, 1, c, d) wound consistently: (0,2,1) (0,1,3) (0,3,2) (1,2,3). */
    const uint32_t tets[2][2] = {{2, 3}, {4, 5}};
    for (int k = 0; k < 2; k++) {
        uint32_t c = tets[k][0], d = tets[k][1];
        const uint32_t t[12] = {0, c, 1, 0, 1, d, 0, d, c, 1, c, d};
        memcpy(m->indices + 12 * k, t, sizeof t);
    }
    return true;
}

const vol_light_t lights[LIGHT_CASES] = {
    {false, {2.3f, 3.1f, 1.7f}},
    {false, {-1.9f, 0.4f, -2.6f}},
    {false, {0.2f, -3.0f, 0.9f}},
    {true, {0.36f, 0.80f, 0.48f}},                    /* unit as written */
    {true, {-0.61938093f, 0.19980030f, 0.75924114f}}, /* (-0.62, 0.20, 0.76), normalized in double */
};

const float extrude_distances[EXTRUDE_DISTANCES] = {7.5f, 2.25f, 31.0f};

int cmp_half(const void *x, const void *y) {
    const ref_half_t *p = x, *q = y;
    if (p->a != q->a) return p->a < q->a ? -1 : 1;
    return p->b < q->b ? -1 : p->b > q->b;
}

ref_half_t *half_edges(const mesh_cpu_t *m, int *count) {
    int n = m->index_count;
    ref_half_t *h = malloc(sizeof *h * (size_t)n);
    for (int i = 0; i < n; i++) h[i] = (ref_half_t){m->indices[i], m->indices[i / 3 * 3 + (i + 1) % 3], i / 3};
    qsort(h, (size_t)n, sizeof *h, cmp_half);
    *count = n;
    return h;
}

/* The triangle that runs through a -> b, or -1. */
int find_half(const ref_half_t *h, int n, uint32_t a, uint32_t b) {
    ref_half_t key = {a, b, 0};
    const ref_half_t *f = bsearch(&key, h, (size_t)n, sizeof *h, cmp_half);
    return f ? f->tri : -1;
}

bool tri_runs(const mesh_cpu_t *m, int tri, uint32_t a, uint32_t b) {
    for (int k = 0; k < 3; k++)
        if (m->indices[3 * tri + k] == a && m->indices[3 * tri + (k + 1) % 3] == b) return true;
    return false;
}

/* n · (to the light), in double, and how sure its sign is (the cosine). */
double facing(const mesh_cpu_t *m, int tri, const vol_light_t *l, double *cosine) {
    const float *p0 = m->positions[m->indices[3 * tri]], *p1 = m->positions[m->indices[3 * tri + 1]],
                *p2 = m->positions[m->indices[3 * tri + 2]];
    double e1[3], e2[3], n[3], d[3];
    for (int k = 0; k < 3; k++) {
        e1[k] = (double)p1[k] - p0[k];
        e2[k] = (double)p2[k] - p0[k];
        d[k] = l->directional ? (double)l->vector[k] : (double)l->vector[k] - p0[k];
    }
    n[0] = e1[1] * e2[2] - e1[2] * e2[1];
    n[1] = e1[2] * e2[0] - e1[0] * e2[2];
    n[2] = e1[0] * e2[1] - e1[1] * e2[0];
    double dot = n[0] * d[0] + n[1] * d[1] + n[2] * d[2];
    double len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) * sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (cosine) *cosine = len > 0 ? dot / len : 0;
    return dot;
}

void ref_adjacency(const mesh_cpu_t *m, const ref_half_t *h, int nh, vol_adjacency_t *adj) {
    (void)m;
    for (int i = 0; i < nh; i++)
        if (h[i].a < h[i].b)
            adj->edges[adj->edge_count++] =
                (vol_edge_t){{h[i].a, h[i].b}, {(uint32_t)h[i].tri, (uint32_t)find_half(h, nh, h[i].b, h[i].a)}};
}

/* The reference silhouette: directed edges a -> b of light-facing triangles
 * whose neighbour across the edge does not face the light. Edges where
 * either triangle is within 1e-4 of edge-on are ambiguous in float and
 * reported in *ambiguous instead. */
int ref_silhouette(const mesh_cpu_t *m, const ref_half_t *h, int nh, const vol_light_t *l, ref_half_t *out,
                   ref_half_t *ambiguous, int *n_ambiguous) {
    int n = 0;
    *n_ambiguous = 0;
    for (int i = 0; i < nh; i++) {
        int t = h[i].tri, u = find_half(h, nh, h[i].b, h[i].a);
        if (u < 0) return -1;
        double ct, cu;
        bool ft = facing(m, t, l, &ct) > 0, fu = facing(m, u, l, &cu) > 0;
        if (fabs(ct) < 1e-4 || fabs(cu) < 1e-4) {
            if (h[i].a < h[i].b) ambiguous[(*n_ambiguous)++] = (ref_half_t){h[i].a, h[i].b, 0};
            continue;
        }
        if (ft && !fu) out[n++] = h[i];
    }
    return n;
}

int ref_segments(const mesh_cpu_t *m, const ref_half_t *h, int nh, const vol_light_t *l, ref_half_t *ref,
                 ref_half_t *amb, vol_segment_t *seg) {
    int n_amb, n = ref_silhouette(m, h, nh, l, ref, amb, &n_amb);
    for (int i = 0; i < n; i++) seg[i] = (vol_segment_t){{ref[i].a, ref[i].b}};
    return n;
}
