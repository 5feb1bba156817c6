/* Lab 06 — graded tests of the CPU half: edge adjacency, facing, silhouettes
 * and extrusion, each against a reference written here from the definition
 * (REFERENCE: shadow volumes), on a box, a torus, a torus knot and the bunny;
 * and the refusal of meshes that are not closed. The producer runs the
 * student's functions on the test meshes (cases.c builds them alike on both
 * sides) and sends what they returned; the checks run here. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <criterion/criterion.h>

#include "cases.h"
#include "judge.h"
#include "shadelab/log.h"
#include "world.h"

static void mesh(int which, mesh_cpu_t *m) {
    cr_assert(make_mesh(which, lab_world.root_dir, m), "test mesh %s: %s", mesh_names[which], log_last_error());
}

/* ---- adjacency ------------------------------------------------------------------- */

static void check_adjacency(int which, double cpu_seconds) {
    mesh_cpu_t m;
    mesh(which, &m);
    const char *name = mesh_names[which];
    wire_t in = {0}, out;
    wire_add(&in, "mesh", WIRE_BYTES, &which, sizeof which);
    judge_produce_limited("adjacency", &in, cpu_seconds, &out);
    int ok, edge_count, n;
    const vol_edge_t *edges;
    JUDGE_GET(&out, "ok", ok);
    JUDGE_GET(&out, "edge_count", edge_count);
    judge_get_array(&out, "edges", sizeof(vol_edge_t), &edges, &n);
    cr_assert(ok, "%s is closed, but build_adjacency() refused it: %s", name, judge_get_text(&out, "why"));
    int tris = m.index_count / 3;
    cr_assert_eq(edge_count, 3 * tris / 2,
                 "build_adjacency(), %s: %d triangles, so %d edges (each shared by two); got %d", name, tris,
                 3 * tris / 2, edge_count);
    cr_assert_eq(n, edge_count, "%s: the adjacency holds %d edges but says %d", name, n, edge_count);
    /* Each edge once, with the two triangles that share it, tri[0] running v[0] -> v[1]. */
    ref_half_t *seen = malloc(sizeof *seen * (size_t)n);
    for (int e = 0; e < n; e++) {
        const vol_edge_t *edge = &edges[e];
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
    qsort(seen, (size_t)n, sizeof *seen, cmp_half);
    for (int e = 1; e < n; e++)
        cr_assert(seen[e].a != seen[e - 1].a || seen[e].b != seen[e - 1].b, "%s: edge %u-%u is listed twice", name,
                  seen[e].a, seen[e].b);
    free(seen);
    wire_free(&in), wire_free(&out);
    mesh_free(&m);
}

Test(adjacency, box) { check_adjacency(MESH_BOX, JUDGE_CPU_SECONDS); }
Test(adjacency, torus_and_knot) {
    check_adjacency(MESH_TORUS, JUDGE_CPU_SECONDS);
    check_adjacency(MESH_KNOT, JUDGE_CPU_SECONDS);
}
Test(adjacency, bunny) { check_adjacency(MESH_BUNNY, JUDGE_CPU_SECONDS); }

/* A 100k-triangle knot, as the lab's --bench uses: sorting or hashing takes
 * a fraction of a second here, an O(n^2) search minutes — far beyond the
 * producer's 4 s. */
Test(adjacency, large_mesh_fast, .timeout = 60) { check_adjacency(MESH_BIG_KNOT, 4.0); }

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

Test(refusal, open_and_non_manifold_meshes) {
    static const struct {
        const char *what;
        long total, open, crowded;
    } bad[BAD_MESHES] = {{"a box without one face", 4, 4, 0},
                         {"a box with a fin on one edge", 3, 2, 1},
                         {"two tetrahedra sharing an edge", 1, 0, 1},
                         {"a box with fins on three edges", 9, 6, 3}};
    wire_t out;
    judge_produce("refusal", NULL, &out);
    int ok[BAD_MESHES];
    judge_get(&out, "ok", ok, sizeof ok);
    for (int i = 0; i < BAD_MESHES; i++) {
        char name[16];
        snprintf(name, sizeof name, "why%d", i);
        const char *why = judge_get_text(&out, name);
        cr_expect(!ok[i],
                  "%s is not closed (%ld edges with one triangle, %ld with more than two): build_adjacency() must "
                  "return false",
                  bad[i].what, bad[i].open, bad[i].crowded);
        cr_expect(why[0] != '\0', "build_adjacency(), %s: refused without a message in `why`", bad[i].what);
        cr_expect(names_count(why, bad[i].total, bad[i].open, bad[i].crowded),
                  "build_adjacency(), %s: the message should say how many edges are bad (%ld: %ld open, %ld shared "
                  "by more than two); it says \"%s\"",
                  bad[i].what, bad[i].total, bad[i].open, bad[i].crowded, why);
    }
    /* The same refusal with a `why` of SMALL_WHY_SIZE bytes: the message is
     * cut to fit, terminated, and nothing after it is touched. */
    unsigned char small[SMALL_WHY_BUFFER];
    judge_get(&out, "small", small, sizeof small);
    int first_touched = -1;
    for (int k = SMALL_WHY_SIZE; k < SMALL_WHY_BUFFER && first_touched < 0; k++)
        if (small[k] != SMALL_WHY_FILL) first_touched = k;
    cr_expect(first_touched < 0,
              "build_adjacency(), %s, with why_size = %d: byte %d of `why` was written; at most why_size bytes "
              "(the terminating NUL included) may be, a longer message must be cut",
              bad[0].what, SMALL_WHY_SIZE, first_touched);
    cr_expect(memchr(small, '\0', SMALL_WHY_SIZE) != NULL,
              "build_adjacency(), %s, with why_size = %d: the first %d bytes of `why` hold no terminating NUL (the "
              "message cut to fit must still be a string)",
              bad[0].what, SMALL_WHY_SIZE, SMALL_WHY_SIZE);
    wire_free(&out);
}

/* The lab itself refuses a --model that is not closed, naming the file. */
Test(refusal, lab_refuses_open_model) {
    wire_t out;
    judge_produce("open_model", NULL, &out);
    int opened;
    JUDGE_GET(&out, "opened", opened);
    cr_assert(!opened, "the lab started with an open mesh (a box without its top) as a caster");
    const char *msg = judge_get_text(&out, "message");
    cr_expect(strstr(msg, "open_box.gltf") && names_count(msg, 4, 4, 0),
              "the message should name the --model file (open_box.gltf) and the 4 open edges; it says \"%s\"", msg);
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
        /* Winding decides, not the vertex normals (which point the other way in this case). */
        {{false, {0, 5, 0}}, true, "with vertex normals pointing down (use the geometric normal (b - a) x (c - a))"},
    };
    enum { N = (int)(sizeof cases / sizeof cases[0]) };
    vol_light_t ls[N];
    for (int i = 0; i < N; i++) ls[i] = cases[i].l;
    /* The last case's mesh has its normals flipped: the producer runs every
     * case on the mesh as sent, so two requests. */
    int got[N];
    for (int flip = 0; flip < 2; flip++) {
        for (int k = 0; k < 3; k++) glm_vec3_copy((vec3){0, flip ? -1.0f : 1.0f, 0}, m.normals[k]);
        wire_t in = {0}, out;
        wire_add(&in, "positions", WIRE_BYTES, m.positions, 3 * sizeof(vec3));
        wire_add(&in, "normals", WIRE_BYTES, m.normals, 3 * sizeof(vec3));
        wire_add(&in, "lights", WIRE_BYTES, flip ? &ls[N - 1] : ls, sizeof(vol_light_t) * (flip ? 1 : N - 1));
        judge_produce("faces_light", &in, &out);
        judge_get(&out, "facing", flip ? &got[N - 1] : got, sizeof(int) * (flip ? 1 : N - 1));
        wire_free(&in), wire_free(&out);
    }
    for (int i = 0; i < N; i++)
        cr_expect_eq(got[i] != 0, cases[i].expect, "%s: faces_light() should be %s", cases[i].what,
                     cases[i].expect ? "true" : "false");
    mesh_free(&m);
}

/* ---- silhouettes ----------------------------------------------------------------- */

static bool is_ambiguous(const ref_half_t *amb, int n, uint32_t a, uint32_t b) {
    for (int i = 0; i < n; i++)
        if ((amb[i].a == a && amb[i].b == b) || (amb[i].a == b && amb[i].b == a)) return true;
    return false;
}

static void check_silhouettes(int which) {
    mesh_cpu_t m;
    mesh(which, &m);
    int nh;
    ref_half_t *h = half_edges(&m, &nh);
    ref_half_t *ref = malloc(sizeof *ref * (size_t)nh), *amb = malloc(sizeof *amb * (size_t)nh);
    bool *found = malloc(sizeof *found * (size_t)nh);
    wire_t in = {0}, out;
    wire_add(&in, "mesh", WIRE_BYTES, &which, sizeof which);
    judge_produce("silhouettes", &in, &out);
    for (int li = 0; li < LIGHT_CASES; li++) {
        const vol_light_t *l = &lights[li];
        int n_amb, n_ref = ref_silhouette(&m, h, nh, l, ref, amb, &n_amb), n_got, n_sent;
        cr_assert(n_ref >= 0, "reference: mesh %s is not closed", mesh_names[which]);
        char name[32];
        snprintf(name, sizeof name, "count%d", li);
        JUDGE_GET(&out, name, n_got);
        snprintf(name, sizeof name, "segments%d", li);
        const vol_segment_t *got;
        judge_get_array(&out, name, sizeof(vol_segment_t), &got, &n_sent);
        cr_assert(n_got >= 0 && n_got <= nh / 2 && n_got == n_sent,
                  "find_silhouette(), %s, light %d: returned %d (the adjacency has %d edges)", mesh_names[which], li,
                  n_got, nh / 2);
        /* Every edge found is a silhouette edge, in the light-facing
         * triangle's direction, and found once. */
        int matched = 0;
        memset(found, 0, sizeof *found * (size_t)nh);
        for (int i = 0; i < n_got; i++) {
            uint32_t a = got[i].v[0], b = got[i].v[1];
            if (is_ambiguous(amb, n_amb, a, b)) continue;
            int at = -1;
            for (int k = 0; k < n_ref && at < 0; k++)
                if (ref[k].a == a && ref[k].b == b) at = k;
            if (at < 0) {
                bool reversed = false;
                for (int k = 0; k < n_ref && !reversed; k++) reversed = ref[k].a == b && ref[k].b == a;
                cr_assert(false, "find_silhouette(), %s, %s light %d: edge %u -> %u is %s", mesh_names[which],
                          l->directional ? "directional" : "point", li, a, b,
                          reversed ? "a silhouette edge, but written the wrong way round: write it as the "
                                     "light-facing triangle runs through it"
                                   : "not a silhouette edge (both its triangles face the light, or neither)");
            }
            cr_assert(!found[at], "find_silhouette(), %s, %s light %d: edge %u -> %u is listed twice",
                      mesh_names[which], l->directional ? "directional" : "point", li, a, b);
            found[at] = true;
            matched++;
        }
        cr_assert_eq(matched, n_ref, "find_silhouette(), %s, %s light %d: %d silhouette edges expected, %d found",
                     mesh_names[which], l->directional ? "directional" : "point", li, n_ref, matched);
    }
    free(found);
    free(ref), free(amb), free(h);
    wire_free(&in), wire_free(&out);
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

/* How far v is from the nearest of the quad's corners c. */
static float nearest_corner(const float *v, const vec3 *c) {
    float best = INFINITY;
    for (int k = 0; k < 4; k++) best = fminf(best, glm_vec3_distance((float *)v, (float *)c[k]));
    return best;
}

static void tri_normal(const float *a, const float *b, const float *c, vec3 n) {
    vec3 e1, e2;
    glm_vec3_sub((float *)b, (float *)a, e1);
    glm_vec3_sub((float *)c, (float *)a, e2);
    glm_vec3_cross(e1, e2, n);
}

/* Corner tolerance: float error is about 1e-6 of the distance; any of the
 * mistakes (no normalize, a fixed distance, the midpoint's direction) is
 * off by far more than 1e-4 of it. */
static float corner_tolerance(float distance) { return 1e-4f * distance + 1e-5f; }

/* Runs the student's extrusion on the reference silhouette, at every
 * distance of cases.c. check_winding: also whether each quad faces out of
 * the volume. */
static void check_extrusion(int which, bool check_winding) {
    mesh_cpu_t m;
    mesh(which, &m);
    int nh;
    ref_half_t *h = half_edges(&m, &nh);
    ref_half_t *ref = malloc(sizeof *ref * (size_t)nh), *amb = malloc(sizeof *amb * (size_t)nh);
    vol_segment_t *seg = malloc(sizeof *seg * (size_t)nh);
    wire_t in = {0}, res;
    wire_add(&in, "mesh", WIRE_BYTES, &which, sizeof which);
    judge_produce("extrusion", &in, &res);
    for (int li = 0; li < LIGHT_CASES; li++)
        for (int di = 0; di < EXTRUDE_DISTANCES; di++) {
            const vol_light_t *l = &lights[li];
            const char *kind = l->directional ? "directional" : "point";
            const float distance = extrude_distances[di], tol = corner_tolerance(distance);
            int n = ref_segments(&m, h, nh, l, ref, amb, seg), written, sent;
            char name[32];
            snprintf(name, sizeof name, "written%d_%d", di, li);
            JUDGE_GET(&res, name, written);
            snprintf(name, sizeof name, "vertices%d_%d", di, li);
            const vec3 *out;
            judge_get_array(&res, name, sizeof(vec3), &out, &sent);
            cr_assert_eq(written, VOL_VERTICES_PER_EDGE * n,
                         "extrude_silhouette(), %s, %s light %d: %d edges should give %d vertices, got %d",
                         mesh_names[which], kind, li, n, VOL_VERTICES_PER_EDGE * n, written);
            cr_assert_eq(sent, written, "%s: the lab's process sent %d vertices of %d", mesh_names[which], sent,
                         written);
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
                    cr_assert(has_a && has_b,
                              "extrude_silhouette(), %s, edge %d: the quad does not start at the "
                              "silhouette edge",
                              mesh_names[which], i);
                } else {
                    int use[4] = {0}, ids[6];
                    for (int k = 0; k < 6; k++) {
                        ids[k] = corner(q[k], c, tol);
                        cr_assert(ids[k] >= 0,
                                  "extrude_silhouette(), %s, %s light %d, distance %g, edge %d: vertex %d (%.4f %.4f "
                                  "%.4f) is neither an end of the edge nor an end moved %g away from the light (the "
                                  "nearest such point is %.4f away)",
                                  mesh_names[which], kind, li, distance, i, k, q[k][0], q[k][1], q[k][2], distance,
                                  nearest_corner(q[k], c));
                        use[ids[k]]++;
                    }
                    for (int t = 0; t < 2; t++)
                        cr_assert(ids[3 * t] != ids[3 * t + 1] && ids[3 * t + 1] != ids[3 * t + 2] &&
                                      ids[3 * t] != ids[3 * t + 2],
                                  "extrude_silhouette(), %s, edge %d: triangle %d of the quad is degenerate",
                                  mesh_names[which], i, t);
                    cr_assert(use[0] && use[1] && use[2] && use[3],
                              "extrude_silhouette(), %s, edge %d: the two triangles miss a corner of the quad",
                              mesh_names[which], i);
                    /* The corners both triangles use must be a diagonal (a, b') or (b, a'). */
                    bool diag_ab2 = use[0] == 2 && use[3] == 2, diag_ba2 = use[1] == 2 && use[2] == 2;
                    cr_assert(diag_ab2 || diag_ba2,
                              "extrude_silhouette(), %s, edge %d: the triangles overlap instead of tiling the quad",
                              mesh_names[which], i);
                }
                vec3 n0, n1;
                tri_normal(q[0], q[1], q[2], n0);
                tri_normal(q[3], q[4], q[5], n1);
                cr_assert(glm_vec3_dot(n0, n1) > 0.0f,
                          "extrude_silhouette(), %s, edge %d: the quad's two triangles are wound opposite ways",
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
                          "extrude_silhouette(), %s, %s light %d, edge %d (%u -> %u): the quad faces into the volume "
                          "(towards the caster); it must continue the light-facing triangle's winding, i.e. run "
                          "through the edge b -> a",
                          mesh_names[which], kind, li, i, seg[i].v[0], seg[i].v[1]);
            }
        }
    free(ref), free(amb), free(seg), free(h);
    wire_free(&in), wire_free(&res);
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

/* ---- extrusion on the GPU (going further) ------------------------------------------ */

/* The mesh's vertices by x, to find the vertex at a position. */
typedef struct by_x_t {
    float x;
    uint32_t v;
} by_x_t;

static int cmp_x(const void *p, const void *q) {
    float a = ((const by_x_t *)p)->x, b = ((const by_x_t *)q)->x;
    return a < b ? -1 : a > b;
}

/* The vertex of m within tol of p, or -1. */
static int vertex_at(const mesh_cpu_t *m, const by_x_t *xs, const float *p, float tol) {
    int lo = 0, hi = m->vertex_count;
    while (lo < hi) {
        int mid = (lo + hi) / 2;
        if (xs[mid].x < p[0] - tol)
            lo = mid + 1;
        else
            hi = mid;
    }
    for (int i = lo; i < m->vertex_count && xs[i].x <= p[0] + tol; i++)
        if (near3(m->positions[xs[i].v], p, tol)) return (int)xs[i].v;
    return -1;
}

/* The reference silhouette edge u -> v (ref is sorted as the half-edges are), or -1. */
static int ref_edge(const ref_half_t *ref, int n, uint32_t u, uint32_t v) {
    ref_half_t key = {u, v, 0};
    const ref_half_t *f = bsearch(&key, ref, (size_t)n, sizeof *ref, cmp_half);
    return f ? (int)(f - ref) : -1;
}

typedef struct gpu_case_t {
    const mesh_cpu_t *m;
    const ref_half_t *h;
    int nh;
    const by_x_t *xs;
    ref_half_t *ref, *amb;
    bool *found;
} gpu_case_t;

/* What the shader emitted for light li at distance di: whole quads, each
 * on a silhouette edge (edges within 1e-4 of edge-on may have one or
 * not), each edge once, each quad exactly as extrude_silhouette() must
 * make it: the ends and the ends moved `distance` away from the light,
 * tiled by two triangles wound alike, facing out of the volume. */
static void check_gpu_case(const gpu_case_t *g, const char *mesh_name, int li, int di, const vec4 *got, int nv) {
    const mesh_cpu_t *m = g->m;
    const vol_light_t *l = &lights[li];
    const float distance = extrude_distances[di], tol = corner_tolerance(distance);
    int n_amb, n_ref = ref_silhouette(m, g->h, g->nh, l, g->ref, g->amb, &n_amb);
    char who[160];
    snprintf(who, sizeof who, "shaders/extrude.geom, %s, %s light %d, distance %g", mesh_name,
             l->directional ? "directional" : "point", li, distance);
    cr_assert(nv % 6 == 0,
              "%s: emitted %d triangles, not whole quads (two triangles each, one after the other); the mesh has %d "
              "silhouette edges for this light",
              who, nv / 3, n_ref);
    memset(g->found, 0, sizeof *g->found * (size_t)(n_ref > 0 ? n_ref : 1));
    int matched = 0;
    for (int qi = 0; qi < nv / 6; qi++) {
        vec3 q[6];
        for (int k = 0; k < 6; k++) {
            const float *v = got[6 * qi + k];
            cr_assert(fabsf(v[3] - 1.0f) < 1e-5f,
                      "%s: quad %d, vertex %d has w = %g with u_view_proj the identity: emit u_view_proj * "
                      "vec4(corner, 1.0), the corner a finite u_distance away",
                      who, qi, k, v[3]);
            glm_vec3_copy((float *)v, q[k]);
        }
        /* The edge it stands on: the mesh's vertices among its corners. */
        int ends[6], n_ends = 0;
        for (int k = 0; k < 6; k++) {
            int v = vertex_at(m, g->xs, q[k], 1e-5f);
            bool seen = v < 0;
            for (int e = 0; e < n_ends && !seen; e++) seen = ends[e] == v;
            if (!seen) ends[n_ends++] = v;
        }
        int at = -1;
        bool ambiguous = false, mesh_edge = false;
        uint32_t eu = 0, ev = 0;
        for (int i = 0; i < n_ends && at < 0; i++)
            for (int j = i + 1; j < n_ends && at < 0; j++) {
                uint32_t u = (uint32_t)ends[i], v = (uint32_t)ends[j];
                if (find_half(g->h, g->nh, u, v) < 0) continue;
                mesh_edge = true, eu = u, ev = v;
                at = ref_edge(g->ref, n_ref, u, v);
                if (at < 0) at = ref_edge(g->ref, n_ref, v, u);
                ambiguous |= is_ambiguous(g->amb, n_amb, u, v);
            }
        if (at < 0 && ambiguous) continue;
        cr_assert(at >= 0 || mesh_edge,
                  "%s: quad %d does not stand on an edge of the mesh (%d of its corners are mesh vertices, and no "
                  "two of them share an edge): the triangle is gl_in[0], gl_in[2], gl_in[4], the neighbours' "
                  "vertices are at the odd indices",
                  who, qi, n_ends);
        cr_assert(at >= 0,
                  "%s: quad %d stands on edge %u-%u, which is not a silhouette edge (both of its triangles face the "
                  "light, or neither): the neighbour across gl_in[0]-gl_in[2] has the vertices gl_in[0], gl_in[1], "
                  "gl_in[2], but in which order does it run through the shared edge? Facing as in faces_light()",
                  who, qi, eu, ev);
        const ref_half_t *e = &g->ref[at];
        cr_assert(!g->found[at],
                  "%s: silhouette edge %u -> %u has two quads: emit it from one of its two triangles only (the one "
                  "that faces the light)",
                  who, e->a, e->b);
        g->found[at] = true;
        matched++;
        /* Its corners: a, b, and both moved `distance` away from the light. */
        vec3 c[4];
        glm_vec3_copy(m->positions[e->a], c[0]);
        glm_vec3_copy(m->positions[e->b], c[1]);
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
        int use[4] = {0}, ids[6];
        for (int k = 0; k < 6; k++) {
            ids[k] = corner(q[k], c, tol);
            cr_assert(ids[k] >= 0,
                      "%s: edge %u -> %u, vertex %d of its quad (%.4f %.4f %.4f) is neither an end of the edge nor an "
                      "end moved %g away from the light (the nearest such point is %.4f away)",
                      who, e->a, e->b, k, q[k][0], q[k][1], q[k][2], distance, nearest_corner(q[k], c));
            use[ids[k]]++;
        }
        for (int t = 0; t < 2; t++)
            cr_assert(ids[3 * t] != ids[3 * t + 1] && ids[3 * t + 1] != ids[3 * t + 2] && ids[3 * t] != ids[3 * t + 2],
                      "%s: edge %u -> %u: triangle %d of its quad is degenerate", who, e->a, e->b, t);
        cr_assert(use[0] && use[1] && use[2] && use[3] &&
                      ((use[0] == 2 && use[3] == 2) || (use[1] == 2 && use[2] == 2)),
                  "%s: edge %u -> %u: the two triangles do not tile the quad (a strip of four vertices does)", who,
                  e->a, e->b);
        vec3 n0, n1;
        tri_normal(q[0], q[1], q[2], n0);
        tri_normal(q[3], q[4], q[5], n1);
        cr_assert(glm_vec3_dot(n0, n1) > 0.0f, "%s: edge %u -> %u: the quad's two triangles are wound opposite ways",
                  who, e->a, e->b);
        /* The occluder's side: the light-facing triangle's third vertex. */
        uint32_t third = 0;
        for (int k = 0; k < 3; k++) {
            uint32_t v = m->indices[3 * e->tri + k];
            if (v != e->a && v != e->b) third = v;
        }
        vec3 mid, inward;
        glm_vec3_lerp(c[0], c[1], 0.5f, mid);
        glm_vec3_sub(m->positions[third], mid, inward);
        cr_assert(glm_vec3_dot(n0, inward) < 0.0f,
                  "%s: edge %u -> %u: the quad faces into the volume (towards the caster); it continues the "
                  "light-facing triangle's surface, so it must run through the edge b -> a",
                  who, e->a, e->b);
    }
    cr_assert_eq(matched, n_ref, "%s: %d silhouette edges, but quads on %d of them", who, n_ref, matched);
}

/* The producer runs the student's geometry shader on the mesh with the
 * reference adjacency and captures what it emits; it is judged against
 * the silhouette and the quads defined from the mesh alone. */
static void check_gpu_extrusion(int which) {
    mesh_cpu_t m;
    mesh(which, &m);
    int nh;
    ref_half_t *h = half_edges(&m, &nh);
    by_x_t *xs = malloc(sizeof *xs * (size_t)m.vertex_count);
    gpu_case_t g = {.m = &m, .h = h, .nh = nh, .xs = xs};
    g.ref = malloc(sizeof *g.ref * (size_t)nh), g.amb = malloc(sizeof *g.amb * (size_t)nh);
    g.found = malloc(sizeof *g.found * (size_t)nh);
    cr_assert(h && xs && g.ref && g.amb && g.found);
    for (int v = 0; v < m.vertex_count; v++) xs[v] = (by_x_t){m.positions[v][0], (uint32_t)v};
    qsort(xs, (size_t)m.vertex_count, sizeof *xs, cmp_x);
    wire_t in = {0}, out;
    wire_add(&in, "mesh", WIRE_BYTES, &which, sizeof which);
    judge_produce("gpu_extrusion", &in, &out);
    for (int li = 0; li < LIGHT_CASES; li++)
        for (int di = 0; di < EXTRUDE_DISTANCES; di++) {
            char name[32];
            snprintf(name, sizeof name, "gpu%d_%d", di, li);
            const vec4 *got;
            int nv;
            judge_get_array(&out, name, sizeof(vec4), &got, &nv);
            check_gpu_case(&g, mesh_names[which], li, di, got, nv);
        }
    free(g.ref), free(g.amb), free(g.found), free(xs), free(h);
    wire_free(&in), wire_free(&out);
    mesh_free(&m);
}

Test(gpu_extrusion, quads_match_silhouette) {
    check_gpu_extrusion(MESH_BOX);
    check_gpu_extrusion(MESH_TORUS);
    check_gpu_extrusion(MESH_KNOT);
    check_gpu_extrusion(MESH_BUNNY);
}
