/* Lab 05 — the producer of the graded tests (see tests/common/producer.h):
 * what the student's code computes, handed to the judges as data. Renders
 * are the common case; this lab adds its compare sampler's state and the
 * filters evaluated along a line of ground points with the lab's own shadow
 * map and uniforms. */
#include "lab.h"
#include "producer.h"
#include "shadelab/gl.h"

/* The sampler configure_compare_sampler() set up: "state" = compare mode,
 * compare function, min filter, mag filter. */
static void sampler_case(prod_t *p) {
    prod_open_plain(p, 32, 32);
    unsigned s = lab05_compare_sampler();
    int state[4];
    glGetSamplerParameteriv(s, GL_TEXTURE_COMPARE_MODE, &state[0]);
    glGetSamplerParameteriv(s, GL_TEXTURE_COMPARE_FUNC, &state[1]);
    glGetSamplerParameteriv(s, GL_TEXTURE_MIN_FILTER, &state[2]);
    glGetSamplerParameteriv(s, GL_TEXTURE_MAG_FILTER, &state[3]);
    prod_out(p, "state", state, sizeof state);
}

/* Filter "method" (0 hard .. 4 PCSS) at "count" ground points from "start"
 * in steps of "step", after one frame of the lab opened as the judge asks:
 * "results". */
static void filter_line_case(prod_t *p) {
    app_t *app = prod_open_lab(p);
    if (!app_render(app, 0, NULL)) prod_fail(p, "rendering a frame failed");
    vec3 start, step;
    PROD_IN(p, "start", start);
    PROD_IN(p, "step", step);
    int n = prod_in_int(p, "count");
    prod_probe_t probe;
    prod_probe_open(p, app, "probe_filter.frag", n, &probe);
    lab05_bind_filter(app, &probe.prog);
    shd_set_mat4(&probe.prog, "u_light_view_proj", (const float *)lab05_shadow_map()->view_proj);
    shd_set_vec3(&probe.prog, "u_start", start);
    shd_set_vec3(&probe.prog, "u_step", step);
    shd_set_int(&probe.prog, "u_method", prod_in_int(p, "method"));
    prod_probe_send(p, &probe, n);
}

PRODUCER_CASES({"sampler", sampler_case}, {"filter_line", filter_line_case});
