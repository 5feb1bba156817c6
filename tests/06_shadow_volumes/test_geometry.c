/* Lab 06 — graded tests of the CPU half: edge adjacency, facing, silhouettes
 * and extrusion, each against a reference written here from the definition
 * (REFERENCE: shadow volumes), on a box, a torus, a torus knot and the bunny;
 * and the refusal of meshes that are not closed. No GL context is needed. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <criterion/criterion.h>

#include "lab.h"
#include "shadelab/log.h"

extern const lab_def_t lab_def;

/* ---- meshes -------------------------------------------------------------------- */

enum { MESH_BOX, MESH_TORUS, MESH_KNOT, MESH_BUNNY, MESH_COUNT };
static const char *mesh_names[MESH_COUNT] = {"box", "torus", "knot", "bunny"};

static void make_mesh(int which, mesh_cpu_t *m) {
    switch (which) {
    case MESH_BOX: cr_assert(mesh_box(m, &(mesh_box_desc_t){.size = {1.0f, 0.6f, 1.4f}})); break;
    case MESH_TORUS: cr_assert(mesh_torus(m, &(mesh_torus_desc_t){.ring_segments = 32, .tube_segments = 12})); break;
    case MESH_KNOT:
        cr_assert(mesh_torus_knot(m, &(mesh_torus_knot_desc_t){.segments = 120, .tube_segments = 10}));
        break;
    default:
        cr_assert(mesh_load_gltf(m, SHADELAB_ROOT_DIR "/assets/bunny.gltf"), "assets/bunny.gltf: %s", log_last_error());
    }
    /* Off the axes, so no triangle is edge-on to the lights below by accident. */
    mat4 t;
    glm_translate_make(t, (vec3){0.3f, 0.2f, -0.1f});
    glm_rotate(t, 0.4f, (vec3){0.3f, 1.0f, 0.2f});
    mesh_transform(m, t);
    cr_assert(mesh_weld(m, 1e-5f));
}

/* ---- references from the definition -------------------------------------------- */

/* A directed half-edge a -> b of triangle tri, sortable by (a, b). */
typedef struct ref_half_t {
    uint32_t a, b;
    int tri;
} ref_half_t;

static int cmp_half(const void *x, const void *y) {
    const ref_half_t *p = x, *q = y;
    if (p->a != q->a) return p->a < q->a ? -1 : 1;
    return p->b < q->b ? -1 : p->b > q->b;
}

static ref_half_t *half_edges(const mesh_cpu_t *m, int *count) {
    int n = m->index_count;
    ref_half_t *h = malloc(sizeof *h * (size_t)n);
    for (int i = 0; i < n; i++) h[i] = (ref_half_t){m->indices[i], m->indices[i / 3 * 3 + (i + 1) % 3], i / 3};
    qsort(h, (size_t)n, sizeof *h, cmp_half);
    *count = n;
    return h;
}

/* The triangle that runs through a -> b, or -1. */
static int find_half(const ref_half_t *h, int n, uint32_t a, uint32_t b) {
    ref_half_t key = {a, b, 0};
    const ref_half_t *f = bsearch(&key, h, (size_t)n, sizeof *h, cmp_half);
    return f ? f->tri : -1;
}

static bool tri_runs(const mesh_cpu_t *m, int tri, uint32_t a, uint32_t b) {
    for (int k = 0; k < 3; k++)
        if (m->indices[3 * tri + k] == a && m->indices[3 * tri + (k + 1) % 3] == b) return true;
    return false;
}

/* n · (to the light), in double, and how sure its sign is (the cosine). */
static double facing(const mesh_cpu_t *m, int tri, const vol_light_t *l, double *cosine) {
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

/* ---- adjacency ------------------------------------------------------------------- */

static void check_adjacency(int which) {
    mesh_cpu_t m;
    make_mesh(which, &m);
    const char *name = mesh_names[which];
    vol_adjacency_t adj;
    cr_assert(vol_adjacency_alloc(&adj, &m));
    char why[512] = "";
    cr_assert(build_adjacency(&m, &adj, why, (int)sizeof why), "%s is closed, but build_adjacency refused it: %s", name,
              why);
    int tris = m.index_count / 3;
    cr_assert_eq(adj.edge_count, 3 * tris / 2, "%s: %d triangles, so %d edges (each shared by two); got %d", name, tris,
                 3 * tris / 2, adj.edge_count);
    /* Each edge once, with the two triangles that share it, tri[0] running v[0] -> v[1]. */
    ref_half_t *seen = malloc(sizeof *seen * (size_t)adj.edge_count);
    for (int e = 0; e < adj.edge_count; e++) {
        const vol_edge_t *edge = &adj.edges[e];
        uint32_t a = edge->v[0], b = edge->v[1];
        cr_assert(a != b && a < (uint32_t)m.vertex_count && b < (uint32_t)m.vertex_count,
                  "%s: edge %d has vertices %u, %u", name, e, a, b);
        cr_assert(edge->tri[0] < (uint32_t)tris && edge->tri[1] < (uint32_t)tris && edge->tri[0] != edge->tri[1],
                  "%s: edge %d names triangles %u and %u (the mesh has %d)", name, e, edge->tri[0], edge->tri[1], tris);
        cr_assert(tri_runs(&m, (int)edge->tri[0], a, b),
                  "%s: edge %d (%u -> %u): triangle tri[0] = %u does not run through it from v[0] to v[1]", name, e, a,
                  b, edge->tri[0]);
        cr_assert(tri_runs(&m, (int)edge->tri[1], b, a),
                  "%s: edge %d (%u -> %u): triangle tri[1] = %u is not the other triangle of the edge", name, e, a, b,
                  edge->tri[1]);
        seen[e] = (ref_half_t){a < b ? a : b, a < b ? b : a, e};
    }
    qsort(seen, (size_t)adj.edge_count, sizeof *seen, cmp_half);
    for (int e = 1; e < adj.edge_count; e++)
        cr_assert(seen[e].a != seen[e - 1].a || seen[e].b != seen[e - 1].b, "%s: edge %u-%u is listed twice", name,
                  seen[e].a, seen[e].b);
    free(seen);
    vol_adjacency_free(&adj);
    mesh_free(&m);
}

Test(adjacency, box) { check_adjacency(MESH_BOX); }
Test(adjacency, torus_and_knot) {
    check_adjacency(MESH_TORUS);
    check_adjacency(MESH_KNOT);
}
Test(adjacency, bunny) { check_adjacency(MESH_BUNNY); }

/* A 100k-triangle knot, as the lab's --bench uses: an O(n^2) search takes
 * minutes here, sorting or hashing well under a second. */
Test(adjacency, large_mesh_fast, .timeout = 10) {
    mesh_cpu_t m;
    cr_assert(mesh_torus_knot(&m, &(mesh_torus_knot_desc_t){.segments = 2500, .tube_segments = 20}));
    cr_assert(mesh_weld(&m, 1e-5f));
    vol_adjacency_t adj;
    cr_assert(vol_adjacency_alloc(&adj, &m));
    char why[256] = "";
    cr_assert(build_adjacency(&m, &adj, why, (int)sizeof why), "the knot is closed: %s", why);
    cr_expect_eq(adj.edge_count, 150000, "100000 triangles: 150000 edges, got %d", adj.edge_count);
    vol_adjacency_free(&adj);
    mesh_free(&m);
}

/* ---- refusal --------------------------------------------------------------------- */

/* Every integer written in `text`. */
static int integers_in(const char *text, long *out, int max) {
    int n = 0;
    for (const char *p = text; *p && n < max;) {
        if (*p >= '0' && *p <= '9') {
            char *end;
            out[n++] = strtol(p, &end, 10);
            p = end;
        } else {
            p++;
        }
    }
    return n;
}

static bool names_count(const char *why, long total, long part_a, long part_b) {
    long v[64];
    int n = integers_in(why, v, 64);
    bool has_total = false, has_a = false, has_b = false;
    for (int i = 0; i < n; i++) has_total |= v[i] == total, has_a |= v[i] == part_a, has_b |= v[i] == part_b;
    return has_total || (has_a && has_b);
}

static void expect_refused(mesh_cpu_t *m, const char *what, long total, long open, long crowded) {
    vol_adjacency_t adj;
    cr_assert(vol_adjacency_alloc(&adj, m));
    char why[512] = "";
    bool ok = build_adjacency(m, &adj, why, (int)sizeof why);
    cr_expect(!ok,
              "%s is not closed (%ld edges with one triangle, %ld with more than two): build_adjacency must "
              "return false",
              what, open, crowded);
    cr_expect(why[0] != '\0', "%s: refused without a message in `why`", what);
    cr_expect(names_count(why, total, open, crowded),
              "%s: the message should say how many edges are bad (%ld: %ld open, %ld shared by more than two); it "
              "says \"%s\"",
              what, total, open, crowded, why);
    vol_adjacency_free(&adj);
}

Test(refusal, open_and_non_manifold_meshes) {
    mesh_cpu_t m;
    cr_assert(mesh_box(&m, &(mesh_box_desc_t){.welded = true}));
    m.index_count -= 6; /* the last face gone: a hole with 4 edges */
    expect_refused(&m, "a box without one face", 4, 4, 0);
    mesh_free(&m);
    /* A closed box with a fin on one edge: that edge has three triangles, the
     * fin's two other edges one each. */
    cr_assert(mesh_box(&m, &(mesh_box_desc_t){.welded = true}));
    mesh_cpu_t fin;
    cr_assert(mesh_alloc(&fin, m.vertex_count + 1, m.index_count + 3));
    memcpy(fin.positions, m.positions, sizeof(vec3) * (size_t)m.vertex_count);
    memcpy(fin.indices, m.indices, sizeof(uint32_t) * (size_t)m.index_count);
    glm_vec3_copy((vec3){3.0f, 3.0f, 3.0f}, fin.positions[m.vertex_count]);
    fin.indices[m.index_count] = m.indices[0];
    fin.indices[m.index_count + 1] = m.indices[1];
    fin.indices[m.index_count + 2] = (uint32_t)m.vertex_count;
    expect_refused(&fin, "a box with a fin on one edge", 3, 2, 1);
    mesh_free(&fin);
    mesh_free(&m);
    /* Two closed tetrahedra sharing one edge: four triangles on it, which
     * pair off if half-edges are matched greedily. */
    cr_assert(mesh_alloc(&m, 6, 24));
    const float p[6][3] = {{0, 0, 0}, {1, 0, 0}, {0.5f, 1, 0.3f}, {0.5f, 0.2f, 1}, {0.5f, -1, 0.3f}, {0.5f, 0.2f, -1}};
    for (int i = 0; i < 6; i++) glm_vec3_copy((float *)p[i], m.positions[i]);
    /* Each tetrahedron (0, 1, c, d) wound consistently: (0,2,1) (0,1,3) (0,3,2) (1,2,3). */
    const uint32_t tets[2][2] = {{2, 3}, {4, 5}};
    for (int k = 0; k < 2; k++) {
        uint32_t c = tets[k][0], d = tets[k][1];
        const uint32_t t[12] = {0, c, 1, 0, 1, d, 0, d, c, 1, c, d};
        memcpy(m.indices + 12 * k, t, sizeof t);
    }
    expect_refused(&m, "two tetrahedra sharing an edge", 1, 0, 1);
    mesh_free(&m);
}

/* The lab itself refuses a --model that is not closed, naming the caster. */
Test(refusal, lab_refuses_open_model) {
    app_opts_t o = {.backend = CTX_HEADLESS,
                    .width = 64,
                    .height = 64,
                    .quiet = true,
                    .model = SHADELAB_ROOT_DIR "/tests/06_shadow_volumes/data/open_box.gltf"};
    app_t *app = app_open(&lab_def, &o);
    cr_assert(app == NULL, "the lab started with an open mesh (a box without its top) as a caster");
    const char *msg = log_last_error();
    cr_expect(strstr(msg, "bunny") && names_count(msg, 4, 4, 0),
              "the message should name the caster and the 4 open edges; it says \"%s\"", msg);
}

/* ---- facing --------------------------------------------------------------------- */

Test(silhouette, faces_light) {
    mesh_cpu_t m;
    cr_assert(mesh_alloc(&m, 3, 3));
    /* A large triangle in the plane y = 1 facing +y, far from the origin:
     * n·l and n·(l - v0) disagree for a light at the origin. */
    glm_vec3_copy((vec3){10, 1, 10}, m.positions[0]);
    glm_vec3_copy((vec3){12, 1, 8}, m.positions[1]);
    glm_vec3_copy((vec3){8, 1, 8}, m.positions[2]);
    m.indices[0] = 0, m.indices[1] = 1, m.indices[2] = 2;
    double c;
    cr_assert(facing(&m, 0, &(vol_light_t){.vector = {0, 5, 0}}, &c) > 0, "the test triangle must face +y");
    struct {
        vol_light_t l;
        bool expect;
        const char *what;
    } cases[] = {
        {{false, {0, 5, 0}}, true, "point light above the triangle's plane"},
        {{false, {0, 0.5f, 0}}, false, "point light below the plane (n·l > 0 there: use l - v0)"},
        {{false, {40, 1.5f, -30}}, true, "point light far to the side, just above the plane"},
        {{true, {0, 1, 0}}, true, "directional light from above"},
        {{true, {0.6f, -0.8f, 0}}, false, "directional light from below"},
        {{true, {0.995f, 0.0998f, 0}}, true, "directional light grazing from above"},
    };
    for (int i = 0; i < (int)(sizeof cases / sizeof cases[0]); i++)
        cr_expect_eq(faces_light(&m, 0, &cases[i].l), cases[i].expect, "%s: faces_light should be %s", cases[i].what,
                     cases[i].expect ? "true" : "false");
    /* Winding decides, not the vertex normals (which point the other way here). */
    for (int k = 0; k < 3; k++) glm_vec3_copy((vec3){0, -1, 0}, m.normals[k]);
    cr_expect(faces_light(&m, 0, &(vol_light_t){false, {0, 5, 0}}),
              "use the geometric normal (b - a) x (c - a), not the vertex normals");
    mesh_free(&m);
}

/* ---- silhouettes ----------------------------------------------------------------- */

#define LIGHT_CASES 5
static const vol_light_t lights[LIGHT_CASES] = {
    {false, {2.3f, 3.1f, 1.7f}},   {false, {-1.9f, 0.4f, -2.6f}},  {false, {0.2f, -3.0f, 0.9f}},
    {true, {0.36f, 0.80f, 0.48f}}, {true, {-0.62f, 0.20f, 0.76f}},
};

/* The reference silhouette: directed edges a -> b of light-facing triangles
 * whose neighbour across the edge does not face the light. Edges where
 * either triangle is within 1e-4 of edge-on are ambiguous in float and
 * reported in *ambiguous instead. */
static int ref_silhouette(const mesh_cpu_t *m, const ref_half_t *h, int nh, const vol_light_t *l, ref_half_t *out,
                          ref_half_t *ambiguous, int *n_ambiguous) {
    int n = 0;
    *n_ambiguous = 0;
    for (int i = 0; i < nh; i++) {
        int t = h[i].tri, u = find_half(h, nh, h[i].b, h[i].a);
        cr_assert(u >= 0, "reference: mesh not closed");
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

static bool is_ambiguous(const ref_half_t *amb, int n, uint32_t a, uint32_t b) {
    for (int i = 0; i < n; i++)
        if ((amb[i].a == a && amb[i].b == b) || (amb[i].a == b && amb[i].b == a)) return true;
    return false;
}

static void check_silhouettes(int which) {
    mesh_cpu_t m;
    make_mesh(which, &m);
    int nh;
    ref_half_t *h = half_edges(&m, &nh);
    /* The reference adjacency, so a mistake in build_adjacency does not fail this test too. */
    vol_adjacency_t adj;
    cr_assert(vol_adjacency_alloc(&adj, &m));
    for (int i = 0; i < nh; i++)
        if (h[i].a < h[i].b)
            adj.edges[adj.edge_count++] =
                (vol_edge_t){{h[i].a, h[i].b}, {(uint32_t)h[i].tri, (uint32_t)find_half(h, nh, h[i].b, h[i].a)}};
    ref_half_t *ref = malloc(sizeof *ref * (size_t)nh), *amb = malloc(sizeof *amb * (size_t)nh);
    vol_segment_t *got = malloc(sizeof *got * (size_t)adj.edge_count);
    for (int li = 0; li < LIGHT_CASES; li++) {
        const vol_light_t *l = &lights[li];
        int n_amb, n_ref = ref_silhouette(&m, h, nh, l, ref, amb, &n_amb);
        int n_got = find_silhouette(&m, &adj, l, got);
        cr_assert(n_got >= 0 && n_got <= adj.edge_count, "%s, light %d: find_silhouette returned %d", mesh_names[which],
                  li, n_got);
        /* Every edge found is a silhouette edge, in the light-facing triangle's direction. */
        int matched = 0;
        for (int i = 0; i < n_got; i++) {
            uint32_t a = got[i].v[0], b = got[i].v[1];
            if (is_ambiguous(amb, n_amb, a, b)) continue;
            ref_half_t key = {a, b, 0};
            bool in_ref = false;
            for (int k = 0; k < n_ref && !in_ref; k++) in_ref = ref[k].a == a && ref[k].b == b;
            if (!in_ref) {
                bool reversed = false;
                for (int k = 0; k < n_ref && !reversed; k++) reversed = ref[k].a == b && ref[k].b == a;
                cr_assert(false, "%s, %s light %d: edge %u -> %u is %s", mesh_names[which],
                          l->directional ? "directional" : "point", li, key.a, key.b,
                          reversed ? "a silhouette edge, but written the wrong way round: write it as the "
                                     "light-facing triangle runs through it"
                                   : "not a silhouette edge (both its triangles face the light, or neither)");
            }
            matched++;
        }
        cr_assert_eq(matched, n_ref, "%s, %s light %d: %d silhouette edges expected, %d found", mesh_names[which],
                     l->directional ? "directional" : "point", li, n_ref, matched);
    }
    free(ref), free(amb), free(got), free(h);
    vol_adjacency_free(&adj);
    mesh_free(&m);
}

Test(silhouette, box_and_torus) {
    check_silhouettes(MESH_BOX);
    check_silhouettes(MESH_TORUS);
}
Test(silhouette, knot_and_bunny) {
    check_silhouettes(MESH_KNOT);
    check_silhouettes(MESH_BUNNY);
}

/* ---- extrusion -------------------------------------------------------------------- */

static bool near3(const float *a, const vec3 b, float tol) { return glm_vec3_distance((float *)a, (float *)b) <= tol; }

/* Which of the quad's corners (0 a, 1 b, 2 a', 3 b') v is, or -1. */
static int corner(const float *v, const vec3 *c, float tol) {
    for (int k = 0; k < 4; k++)
        if (near3(v, c[k], tol)) return k;
    return -1;
}

static void tri_normal(const float *a, const float *b, const float *c, vec3 n) {
    vec3 e1, e2;
    glm_vec3_sub((float *)b, (float *)a, e1);
    glm_vec3_sub((float *)c, (float *)a, e2);
    glm_vec3_cross(e1, e2, n);
}

/* Runs the student's extrusion on the reference silhouette. check_winding:
 * also whether each quad faces out of the volume. */
static void check_extrusion(int which, bool check_winding) {
    mesh_cpu_t m;
    make_mesh(which, &m);
    int nh;
    ref_half_t *h = half_edges(&m, &nh);
    ref_half_t *ref = malloc(sizeof *ref * (size_t)nh), *amb = malloc(sizeof *amb * (size_t)nh);
    vol_segment_t *seg = malloc(sizeof *seg * (size_t)nh);
    vec3 *out = malloc(sizeof(vec3) * (size_t)nh * VOL_VERTICES_PER_EDGE);
    const float distance = 7.5f, tol = 1e-3f * distance;
    for (int li = 0; li < LIGHT_CASES; li++) {
        const vol_light_t *l = &lights[li];
        const char *kind = l->directional ? "directional" : "point";
        int n_amb, n = ref_silhouette(&m, h, nh, l, ref, amb, &n_amb);
        for (int i = 0; i < n; i++) seg[i] = (vol_segment_t){{ref[i].a, ref[i].b}};
        int written = extrude_silhouette(&m, seg, n, l, distance, out);
        cr_assert_eq(written, VOL_VERTICES_PER_EDGE * n, "%s, %s light %d: %d edges should give %d vertices, got %d",
                     mesh_names[which], kind, li, n, VOL_VERTICES_PER_EDGE * n, written);
        for (int i = 0; i < n; i++) {
            vec3 c[4];
            glm_vec3_copy(m.positions[seg[i].v[0]], c[0]);
            glm_vec3_copy(m.positions[seg[i].v[1]], c[1]);
            for (int k = 0; k < 2; k++) {
                vec3 away;
                if (l->directional)
                    glm_vec3_negate_to((float *)l->vector, away);
                else
                    glm_vec3_sub(c[k], (float *)l->vector, away);
                glm_vec3_normalize(away);
                glm_vec3_copy(c[k], c[2 + k]);
                glm_vec3_muladds(away, distance, c[2 + k]);
            }
            const vec3 *q = out + VOL_VERTICES_PER_EDGE * i;
            if (check_winding) {
                /* Orientation only (positions are the other test's): both ends
                 * of the edge must be among the vertices. */
                bool has_a = false, has_b = false;
                for (int k = 0; k < 6; k++) has_a |= near3(q[k], c[0], tol), has_b |= near3(q[k], c[1], tol);
                cr_assert(has_a && has_b, "%s, edge %d: the quad does not start at the silhouette edge",
                          mesh_names[which], i);
            } else {
                int use[4] = {0}, ids[6];
                for (int k = 0; k < 6; k++) {
                    ids[k] = corner(q[k], c, tol);
                    cr_assert(ids[k] >= 0,
                              "%s, %s light %d, edge %d: vertex %d (%.3f %.3f %.3f) is neither an end of the edge "
                              "nor an end moved %g away from the light",
                              mesh_names[which], kind, li, i, k, q[k][0], q[k][1], q[k][2], distance);
                    use[ids[k]]++;
                }
                for (int t = 0; t < 2; t++)
                    cr_assert(ids[3 * t] != ids[3 * t + 1] && ids[3 * t + 1] != ids[3 * t + 2] &&
                                  ids[3 * t] != ids[3 * t + 2],
                              "%s, edge %d: triangle %d of the quad is degenerate", mesh_names[which], i, t);
                cr_assert(use[0] && use[1] && use[2] && use[3],
                          "%s, edge %d: the two triangles miss a corner of the quad", mesh_names[which], i);
                /* The corners both triangles use must be a diagonal (a, b') or (b, a'). */
                bool diag_ab2 = use[0] == 2 && use[3] == 2, diag_ba2 = use[1] == 2 && use[2] == 2;
                cr_assert(diag_ab2 || diag_ba2, "%s, edge %d: the triangles overlap instead of tiling the quad",
                          mesh_names[which], i);
            }
            vec3 n0, n1;
            tri_normal(q[0], q[1], q[2], n0);
            tri_normal(q[3], q[4], q[5], n1);
            cr_assert(glm_vec3_dot(n0, n1) > 0.0f, "%s, edge %d: the quad's two triangles are wound opposite ways",
                      mesh_names[which], i);
            if (!check_winding) continue;
            /* The occluder's side: the light-facing triangle's third vertex. */
            int tri = ref[i].tri;
            uint32_t third = 0;
            for (int k = 0; k < 3; k++) {
                uint32_t v = m.indices[3 * tri + k];
                if (v != seg[i].v[0] && v != seg[i].v[1]) third = v;
            }
            vec3 mid, inward;
            glm_vec3_lerp(c[0], c[1], 0.5f, mid);
            glm_vec3_sub(m.positions[third], mid, inward);
            cr_assert(glm_vec3_dot(n0, inward) < 0.0f,
                      "%s, %s light %d, edge %d (%u -> %u): the quad faces into the volume (towards the caster); "
                      "it must continue the light-facing triangle's winding, i.e. run through the edge b -> a",
                      mesh_names[which], kind, li, i, seg[i].v[0], seg[i].v[1]);
        }
    }
    free(ref), free(amb), free(seg), free(out), free(h);
    mesh_free(&m);
}

Test(extrusion, quads_reach_away_from_the_light) {
    check_extrusion(MESH_BOX, false);
    check_extrusion(MESH_KNOT, false);
    check_extrusion(MESH_BUNNY, false);
}

Test(extrusion, quads_face_outward) {
    check_extrusion(MESH_BOX, true);
    check_extrusion(MESH_TORUS, true);
    check_extrusion(MESH_BUNNY, true);
}
