/* Lab 04 — the producer of the graded tests (see tests/common/producer.h):
 * what the student's code computes, handed to the judges as data. Renders
 * are the common case; this lab adds the split distances and the cascade
 * fit, called with the judge's arguments. */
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
    fit_case_t out[32];
    if (n > 32) prod_fail(p, "at most 32 fits");
    for (int i = 0; i < n; i++) {
        out[i] = in[i];
        fit_cascade((const vec3 *)out[i].corners, 8, out[i].light, out[i].resolution, out[i].stabilize != 0,
                    out[i].view, out[i].proj);
    }
    prod_out(p, "fits", out, sizeof(fit_case_t) * (size_t)n);
}

/* The light maps of one frame of the lab opened as the judge asks: "maps". */
static void maps_case(prod_t *p) {
    app_t *app = prod_open_lab(p);
    if (!app_render(app, 0, NULL)) prod_fail(p, "rendering a frame failed");
    maps_t m = {0};
    m.count = lab04_light_maps(m.view_proj, m.split_far);
    PROD_OUT(p, "maps", m);
}

PRODUCER_CASES({"splits", splits_case}, {"fit", fit_case}, {"maps", maps_case});
