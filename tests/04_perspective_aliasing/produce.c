/* Lab 04 — the producer of the graded tests (see tests/common/producer.h):
 * what the student's code computes, handed to the judges as data. Renders
 * are the common case; this lab adds the split distances, the cascade fit
 * and the LiSPSM matrix, called with the judge's arguments. */
#include "cases.h"
#include "lab.h"
#include "producer.h"

static void splits_case(prod_t *p) {
    int n;
    const split_case_t *in = prod_in_array(p, "splits", sizeof(split_case_t), &n);
    split_case_t out[16];
    if (n > 16) prod_fail(p, "at most 16 split cases");
    for (int i = 0; i < n; i++) {
        out[i] = in[i];
        if (out[i].m < 1 || out[i].m > 7) prod_fail(p, "a split case with %d slices", out[i].m);
        split_distances(out[i].n, out[i].f, out[i].m, out[i].lambda, out[i].c);
    }
    prod_out(p, "splits", out, sizeof(split_case_t) * (size_t)n);
}

static void fit_case(prod_t *p) {
    int n;
    const fit_case_t *in = prod_in_array(p, "fits", sizeof(fit_case_t), &n);
    static fit_case_t out[48];
    if (n > 48) prod_fail(p, "at most 48 fits");
    for (int i = 0; i < n; i++) {
        out[i] = in[i];
        if (out[i].count < 1 || out[i].count > LAB04_FIT_POINTS) prod_fail(p, "a fit with %d points", out[i].count);
        fit_cascade((const vec3 *)out[i].points, out[i].count, out[i].light, out[i].resolution, out[i].stabilize != 0,
                    out[i].view, out[i].proj);
    }
    prod_out(p, "fits", out, sizeof(fit_case_t) * (size_t)n);
}

static void lispsm_case(prod_t *p) {
    int n;
    const lispsm_case_t *in = prod_in_array(p, "lispsm", sizeof(lispsm_case_t), &n);
    static lispsm_case_t out[24];
    if (n > 24) prod_fail(p, "at most 24 LiSPSM cases");
    for (int i = 0; i < n; i++) {
        out[i] = in[i];
        if (out[i].count < 1 || out[i].count > LAB04_BODY_POINTS)
            prod_fail(p, "a LiSPSM body of %d points", out[i].count);
        lispsm_matrix((const vec3 *)out[i].body, out[i].count, out[i].light, out[i].eye, out[i].view_dir,
                      out[i].z_near, out[i].z_far, out[i].n_override, out[i].out);
    }
    prod_out(p, "lispsm", out, sizeof(lispsm_case_t) * (size_t)n);
}

/* The light maps of one frame of the lab opened as the judge asks: "maps". */
static void maps_case(prod_t *p) {
    app_t *app = prod_open_lab(p);
    if (!app_render(app, 0, NULL)) prod_fail(p, "rendering a frame failed");
    maps_t m = {0};
    m.count = lab04_light_maps(m.view_proj, m.split_far);
    PROD_OUT(p, "maps", m);
}

PRODUCER_CASES({"splits", splits_case}, {"fit", fit_case}, {"lispsm", lispsm_case},
                {"maps", maps_case});
