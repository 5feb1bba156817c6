/* Lab 06 — the producer of the graded tests (see tests/common/producer.h):
 * what the student's code computes, handed to the judges as data. Renders
 * are the common case; this lab adds the CPU steps on the test meshes
 * (cases.c), the GL state of the three passes, and the probe's crossings. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cases.h"
#include "lab.h"
#include "producer.h"
#include "shadelab/log.h"

static void mesh_for(prod_t *p, mesh_cpu_t *m) {
    int which = prod_in_int(p, "mesh");
    if (which < 0 || which >= MESH_COUNT || !make_mesh(which, lab_def.world->root_dir, m))
        prod_fail(p, "test mesh %d could not be made: %s", which, log_last_error());
}

/* build_adjacency() on test mesh "mesh": "ok", "why", "edge_count", "edges". */
static void adjacency_case(prod_t *p) {
    mesh_cpu_t m;
    mesh_for(p, &m);
    vol_adjacency_t adj;
    if (!vol_adjacency_alloc(&adj, &m)) prod_fail(p, "no memory for the adjacency");
    char why[512] = "";
    int ok = build_adjacency(&m, &adj, why, (int)sizeof why);
    why[sizeof why - 1] = '\0';
    PROD_OUT(p, "ok", ok);
    prod_out_text(p, "why", why);
    PROD_OUT(p, "edge_count", adj.edge_count);
    int n = adj.edge_count < 0 ? 0 : adj.edge_count > adj.capacity ? adj.capacity : adj.edge_count;
    prod_out(p, "edges", adj.edges, sizeof(vol_edge_t) * (size_t)n);
}

/* build_adjacency() on the meshes that are not closed: "ok" (one int each),
 * "why0".. (a 512-byte `why`), and "small": bad mesh 0 again with a `why`
 * of SMALL_WHY_SIZE bytes, the whole buffer around it as it came back. */
static void refusal_case(prod_t *p) {
    int ok[BAD_MESHES];
    for (int i = 0; i < BAD_MESHES; i++) {
        mesh_cpu_t m;
        vol_adjacency_t adj;
        if (!make_bad_mesh(i, &m) || !vol_adjacency_alloc(&adj, &m)) prod_fail(p, "bad mesh %d", i);
        char why[512] = "", name[16];
        ok[i] = build_adjacency(&m, &adj, why, (int)sizeof why);
        why[sizeof why - 1] = '\0';
        snprintf(name, sizeof name, "why%d", i);
        prod_out_text(p, name, why);
        if (i == 0) {
            /* Larger than any message, so a write past why_size lands in the
             * buffer, where the judge sees it, not past it. */
            unsigned char small[SMALL_WHY_BUFFER];
            memset(small, SMALL_WHY_FILL, sizeof small);
            adj.edge_count = 0;
            build_adjacency(&m, &adj, (char *)small, SMALL_WHY_SIZE);
            prod_out(p, "small", small, sizeof small);
        }
        vol_adjacency_free(&adj);
        mesh_free(&m);
    }
    prod_out(p, "ok", ok, sizeof ok);
}

/* The lab started with the open box as its --model: "opened", "message". */
static void open_model_case(prod_t *p) {
    char path[1024];
    snprintf(path, sizeof path, "%s/tests/06_shadow_volumes/data/open_box.gltf", lab_def.world->root_dir);
    app_opts_t o = {.backend = CTX_HEADLESS, .width = 64, .height = 64, .quiet = true, .model = path};
    app_t *app = app_open(&lab_def, &o);
    int opened = app != NULL;
    PROD_OUT(p, "opened", opened);
    prod_out_text(p, "message", log_last_error());
    app_close(app);
}

/* faces_light() for triangle 0 of the mesh of "positions" and "normals",
 * under each of "lights": "facing". */
static void faces_light_case(prod_t *p) {
    const vec3 *pos = prod_in(p, "positions", 3 * sizeof(vec3)), *nor = prod_in(p, "normals", 3 * sizeof(vec3));
    int n;
    const vol_light_t *ls = prod_in_array(p, "lights", sizeof(vol_light_t), &n);
    mesh_cpu_t m;
    if (n > 16 || !mesh_alloc(&m, 3, 3)) prod_fail(p, "faces_light: bad request");
    for (int k = 0; k < 3; k++)
        glm_vec3_copy((float *)pos[k], m.positions[k]), glm_vec3_copy((float *)nor[k], m.normals[k]);
    m.indices[0] = 0, m.indices[1] = 1, m.indices[2] = 2;
    int out[16];
    for (int i = 0; i < n; i++) out[i] = faces_light(&m, 0, &ls[i]);
    prod_out(p, "facing", out, sizeof(int) * (size_t)n);
}

/* The reference adjacency as find_silhouette() may get it from any
 * build_adjacency(): every other edge written the other way round (v and
 * tri swapped, so tri[0] still runs v[0] -> v[1]) and the edges in a fixed
 * pseudo-random order. */
static void scramble_adjacency(vol_adjacency_t *adj) {
    for (int e = 1; e < adj->edge_count; e += 2) {
        vol_edge_t *x = &adj->edges[e];
        *x = (vol_edge_t){{x->v[1], x->v[0]}, {x->tri[1], x->tri[0]}};
    }
    uint32_t seed = 0x2545f491u;
    for (int e = adj->edge_count - 1; e > 0; e--) {
        seed = seed * 1664525u + 1013904223u;
        int k = (int)((seed >> 8) % (uint32_t)(e + 1));
        vol_edge_t t = adj->edges[e];
        adj->edges[e] = adj->edges[k];
        adj->edges[k] = t;
    }
}

/* find_silhouette() on test mesh "mesh" with the reference adjacency
 * (scrambled), for each light of cases.c: "count<i>", "segments<i>". */
/* The kit's reference adjacency of m, for cases that judge one step alone. */
static void reference_adjacency(prod_t *p, const mesh_cpu_t *m, vol_adjacency_t *adj) {
    int nh;
    ref_half_t *h = half_edges(m, &nh);
    if (!h || !vol_adjacency_alloc(adj, m)) prod_fail(p, "no memory");
    ref_adjacency(m, h, nh, adj);
    free(h);
}

static void silhouettes_case(prod_t *p) {
    mesh_cpu_t m;
    mesh_for(p, &m);
    vol_adjacency_t adj;
    reference_adjacency(p, &m, &adj);
    scramble_adjacency(&adj);
    vol_segment_t *got = malloc(sizeof *got * (size_t)adj.edge_count);
    for (int li = 0; li < LIGHT_CASES; li++) {
        int n = find_silhouette(&m, &adj, &lights[li], got);
        char name[32];
        snprintf(name, sizeof name, "count%d", li);
        PROD_OUT(p, name, n);
        snprintf(name, sizeof name, "segments%d", li);
        prod_out(p, name, got, sizeof *got * (size_t)(n < 0 ? 0 : n > adj.edge_count ? adj.edge_count : n));
    }
}

/* extrude_silhouette() of the reference silhouette of test mesh "mesh",
 * for each distance and light of cases.c: "written<d>_<i>", "vertices<d>_<i>". */
static void extrusion_case(prod_t *p) {
    mesh_cpu_t m;
    mesh_for(p, &m);
    int nh;
    ref_half_t *h = half_edges(&m, &nh);
    ref_half_t *ref = malloc(sizeof *ref * (size_t)nh), *amb = malloc(sizeof *amb * (size_t)nh);
    vol_segment_t *seg = malloc(sizeof *seg * (size_t)nh);
    vec3 *out = malloc(sizeof(vec3) * (size_t)nh * VOL_VERTICES_PER_EDGE);
    if (!h || !ref || !amb || !seg || !out) prod_fail(p, "no memory");
    for (int li = 0; li < LIGHT_CASES; li++) {
        int n = ref_segments(&m, h, nh, &lights[li], ref, amb, seg), max = VOL_VERTICES_PER_EDGE * n;
        for (int di = 0; di < EXTRUDE_DISTANCES; di++) {
            int written = extrude_silhouette(&m, seg, n, &lights[li], extrude_distances[di], out);
            char name[32];
            snprintf(name, sizeof name, "written%d_%d", di, li);
            PROD_OUT(p, name, written);
            snprintf(name, sizeof name, "vertices%d_%d", di, li);
            prod_out(p, name, out, sizeof(vec3) * (size_t)(written < 0 ? 0 : written > max ? max : written));
        }
    }
}

/* shaders/extrude.geom on test mesh "mesh" with the reference adjacency
 * (so that only the shader is judged), for each distance and light of
 * cases.c: "gpu<d>_<i>", the world-space vertices of the triangles it
 * emitted (vec4 each, in the order emitted). */
static void gpu_extrusion_case(prod_t *p) {
    app_t *app = prod_open_plain(p, 64, 64);
    mesh_cpu_t m;
    mesh_for(p, &m);
    vol_adjacency_t adj;
    reference_adjacency(p, &m, &adj);
    /* Room for more than the six triangles per triangle a correct shader
     * may emit, so that emitting too much shows as such. */
    int max = 3 * 8 * (m.index_count / 3);
    vec4 *out = malloc(sizeof(vec4) * (size_t)max);
    if (!out) prod_fail(p, "no memory");
    for (int li = 0; li < LIGHT_CASES; li++)
        for (int di = 0; di < EXTRUDE_DISTANCES; di++) {
            char why[6000] = "", name[32];
            int n = lab06_gpu_extrude(&m, &adj, &lights[li], extrude_distances[di], out, max, why, (int)sizeof why);
            if (n < 0) prod_fail(p, "extrusion on the GPU: %s", why);
            snprintf(name, sizeof name, "gpu%d_%d", di, li);
            prod_out(p, name, out, sizeof(vec4) * (size_t)n);
        }
    free(out);
    vol_adjacency_free(&adj);
    mesh_free(&m);
    app_close(app);
}

/* ---- the passes' GL state ------------------------------------------------------ */

/* ambient_pass_state() / lit_pass_state() from each start: "state<s>";
 * stencil_pass("single") from each start: "calls<s>" and "draws<s>". */
static void ambient_state_case(prod_t *p) { prod_send_pass_states(p, ambient_pass_state); }
static void lit_state_case(prod_t *p) { prod_send_pass_states(p, lit_pass_state); }
static void stencil_pass_case(prod_t *p) { prod_send_pass_draws(p, stencil_pass, 0); }

/* After one frame of the lab opened as the judge asks, the probe's
 * crossings closer than "distance": "crossings". */
static void probe_crossings_case(prod_t *p) {
    app_t *app = prod_open_lab(p);
    if (!app_render(app, 0, NULL)) prod_fail(p, "rendering a frame failed");
    lab06_crossing_t hits[64];
    int n = lab06_probe(app, prod_in_float(p, "distance"), hits, 64);
    prod_out(p, "crossings", hits, sizeof(lab06_crossing_t) * (size_t)(n < 0 ? 0 : n > 64 ? 64 : n));
}

PRODUCER_CASES({"adjacency", adjacency_case}, {"refusal", refusal_case}, {"open_model", open_model_case},
               {"faces_light", faces_light_case}, {"silhouettes", silhouettes_case}, {"extrusion", extrusion_case},
               {"ambient_state", ambient_state_case}, {"lit_state", lit_state_case},
               {"stencil_pass", stencil_pass_case}, {"probe_crossings", probe_crossings_case},
               {"gpu_extrusion", gpu_extrusion_case});
