/* Lab 05 — records that the producer (produce.c) and the judges (test_pcf.c)
 * exchange. */
#ifndef LAB05_CASES_H
#define LAB05_CASES_H

/* At most this many points per job: the probe's target is one row wide. */
#define FILTER_POINTS_MAX 1024

/* One evaluation of a filter along a line of world points, in the producer's
 * "filters" case. The jobs of a request ("jobs", an array) run in order in
 * one lab; their results come back concatenated ("results", a vec4 per
 * point, the filter's value in x). */
typedef struct filter_job_t {
    /* Parameter assignments ("name=value", ';' between them) made before the
     * job, on top of those of the jobs before it; the lab then renders a
     * frame, so that a new shadow_map_size gets its map. "" changes nothing. */
    char sets[160];
    int method; /* M_HARD .. M_PCSS: the filter the probe calls */
    int count;  /* points start + i * step, i = 0 .. count - 1 */
    /* 1: the texture unit of u_shadow_cmp holds a map of depth 0 (every
     * comparison fails) while u_shadow_map keeps the lab's: what reads the
     * compare sampler shows 0. */
    int blocking_cmp;
    float start[3], step[3];
} filter_job_t;

/* The compare sampler's state as configure_compare_sampler() left it:
 * compare mode, compare function, min filter, mag filter. */
typedef struct sampler_state_t {
    int mode, func, min, mag;
} sampler_state_t;

#endif
