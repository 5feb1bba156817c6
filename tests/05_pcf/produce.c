/* Lab 05 — the producer of the graded tests (see tests/common/producer.h):
 * what the student's code computes, handed to the judges as data. Renders
 * are the common case; this lab adds its compare sampler's state and the
 * filters evaluated along lines of world points with the lab's own shadow
 * map and uniforms. */
#include <stdlib.h>
#include <string.h>

#include "cases.h"
#include "lab.h"
#include "producer.h"
#include "shadelab/gl.h"
#include "shadelab/mesh.h"

static sampler_state_t sampler_state(unsigned s) {
    sampler_state_t st;
    glGetSamplerParameteriv(s, GL_TEXTURE_COMPARE_MODE, &st.mode);
    glGetSamplerParameteriv(s, GL_TEXTURE_COMPARE_FUNC, &st.func);
    glGetSamplerParameteriv(s, GL_TEXTURE_MIN_FILTER, &st.min);
    glGetSamplerParameteriv(s, GL_TEXTURE_MAG_FILTER, &st.mag);
    return st;
}

/* "state": the lab's compare sampler, configured by the lab's init from a
 * fresh sampler. "preset": two more samplers, each first set to the opposite
 * of what hardware PCF needs (a fresh sampler's defaults already include
 * GL_LEQUAL and a linear magnification filter, which would hide a parameter
 * left unset), then configured one after the other. A depth texture with the
 * same opposite parameters is bound meanwhile, so that state set on the
 * texture instead of the sampler shows too. */
static void sampler_case(prod_t *p) {
    prod_open_plain(p, 32, 32);
    sampler_state_t lab = sampler_state(lab05_compare_sampler());
    PROD_OUT(p, "state", lab);
    unsigned samplers[2], texture;
    glGenSamplers(2, samplers);
    glGenTextures(1, &texture);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 4, 4, 0, GL_DEPTH_COMPONENT, GL_FLOAT, NULL);
    for (int i = 0; i < 3; i++) {
        bool tex = i == 2;
        unsigned id = tex ? texture : samplers[i];
#define HOSTILE(name, value) (tex ? glTexParameteri(GL_TEXTURE_2D, name, value) : glSamplerParameteri(id, name, value))
        HOSTILE(GL_TEXTURE_COMPARE_MODE, GL_NONE);
        HOSTILE(GL_TEXTURE_COMPARE_FUNC, GL_GEQUAL);
        HOSTILE(GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        HOSTILE(GL_TEXTURE_MAG_FILTER, GL_NEAREST);
#undef HOSTILE
    }
    configure_compare_sampler(samplers[0]);
    configure_compare_sampler(samplers[1]);
    sampler_state_t preset[2] = {sampler_state(samplers[0]), sampler_state(samplers[1])};
    PROD_OUT(p, "preset", preset);
    glDeleteSamplers(2, samplers);
    glDeleteTextures(1, &texture);
}

/* A depth texture of depth 0 everywhere: no reference passes GL_LEQUAL. As
 * large as a small map, so that the sampler's white border blends in only
 * at the very edge. */
static unsigned blocking_map(prod_t *p) {
    enum { SIZE = 512 };
    float *zeros = calloc(SIZE * SIZE, sizeof *zeros);
    if (!zeros) prod_fail(p, "filters: no memory");
    unsigned t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, SIZE, SIZE, 0, GL_DEPTH_COMPONENT, GL_FLOAT, zeros);
    free(zeros);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    return t;
}

/* Applies a job's ';'-separated assignments to the lab's parameters. */
static void apply_sets(prod_t *p, app_t *app, const char *sets) {
    char buf[sizeof((filter_job_t *)0)->sets + 1];
    snprintf(buf, sizeof buf, "%s", sets);
    for (char *save = NULL, *a = strtok_r(buf, ";", &save); a; a = strtok_r(NULL, ";", &save))
        if (!par_set_string(app_params(app), a)) prod_fail(p, "filters: the lab refuses the assignment \"%s\"", a);
}

/* "jobs" (filter_job_t each, cases.h), run in order in the lab opened as the
 * judge asks: "results". */
static void filters_case(prod_t *p) {
    app_t *app = prod_open_lab(p);
    int n, total = 0, widest = 1;
    const filter_job_t *jobs = prod_in_array(p, "jobs", sizeof(filter_job_t), &n);
    for (int k = 0; k < n; k++) {
        if (jobs[k].count < 1 || jobs[k].count > FILTER_POINTS_MAX || jobs[k].method < 0 || jobs[k].method >= M_COUNT ||
            !memchr(jobs[k].sets, '\0', sizeof jobs[k].sets))
            prod_fail(p, "filters: job %d is malformed", k);
        total += jobs[k].count;
        if (jobs[k].count > widest) widest = jobs[k].count;
    }
    if (!app_render(app, 0, NULL)) prod_fail(p, "rendering a frame failed");
    prod_probe_t probe;
    prod_probe_open(p, app, "probe_filter.frag", widest, &probe);
    unsigned blocking = blocking_map(p);
    float(*results)[4] = calloc((size_t)total + 1, sizeof *results);
    if (!results) prod_fail(p, "filters: no memory");
    for (int k = 0, at = 0; k < n; at += jobs[k++].count) {
        const filter_job_t *job = &jobs[k];
        if (job->sets[0]) {
            apply_sets(p, app, job->sets);
            if (!app_render(app, 0, NULL)) prod_fail(p, "rendering a frame failed");
        }
        shd_use(&probe.prog);
        lab05_bind_filter(app, &probe.prog);
        if (job->blocking_cmp) {
            glActiveTexture(GL_TEXTURE1);
            glBindTexture(GL_TEXTURE_2D, blocking);
        }
        shd_set_mat4(&probe.prog, "u_light_view_proj", (const float *)lab05_shadow_map()->view_proj);
        shd_set_vec3(&probe.prog, "u_start", job->start);
        shd_set_vec3(&probe.prog, "u_step", job->step);
        shd_set_int(&probe.prog, "u_method", job->method);
        prod_probe_draw(p, &probe, job->count, &results[at]);
    }
    prod_out(p, "results", results, sizeof *results * (size_t)total);
    free(results);
    glDeleteTextures(1, &blocking);
    prod_probe_close(&probe);
}

PRODUCER_CASES({"sampler", sampler_case}, {"filters", filters_case});
