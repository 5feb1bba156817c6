/* Lab 10 — the producer of the graded tests (see tests/common/producer.h):
 * what the student's code computes, handed to the judge as data: the GLSL
 * functions on batches of inputs through a probe, the C functions on the
 * judge's inputs, and the glass rendered by the lab with the student's
 * shaders, looking up a cube the judge can read directions from. */
#include <stdlib.h>
#include <string.h>

#include "cases.h"
#include "lab.h"
#include "producer.h"
#include "shadelab/gl.h"
#include "shadelab/log.h"

/* "pairs" (2n vec4: a0, b0, a1, b1, ...) and "modes" (1 to 4): each GLSL
 * function on each pair, "results" (n per mode, in the order of the modes). */
static void functions_case(prod_t *p) {
    prod_probe_t probe;
    tex_t input;
    int n = prod_probe_batch(p, "pairs", 2, PROBE_INPUTS_MAX, "probe_refract.frag", &probe, &input), count;
    const int *modes = prod_in_array(p, "modes", sizeof(int), &count);
    if (count < 1 || count > 4) prod_fail(p, "1 to 4 modes");
    float(*results)[4] = calloc((size_t)probe.width * (size_t)count, sizeof *results);
    if (!results) prod_fail(p, "no memory");
    for (int j = 0; j < count; j++) {
        tex_bind(&input, 0); /* reading the last results back unbound it */
        shd_use(&probe.prog);
        shd_set_int(&probe.prog, "u_mode", modes[j]);
        prod_probe_draw(p, &probe, n, results + (size_t)j * (size_t)n);
    }
    prod_out(p, "results", results, sizeof *results * (size_t)n * (size_t)count);
    free(results);
    prod_probe_close(&probe);
    tex_destroy(&input);
}

/* The inputs of the C cases: "inputs", n records of `size` floats. */
static const float *c_inputs(prod_t *p, int size, int *n) {
    const float *in = prod_in_array(p, "inputs", sizeof(float) * (size_t)size, n);
    if (*n < 1 || *n > 4096) prod_fail(p, "1 to 4096 inputs");
    return in;
}

static void *c_results(prod_t *p, int n, size_t size) {
    void *out = calloc((size_t)n, size);
    if (!out) prod_fail(p, "no memory");
    return out;
}

/* "inputs" (i, n, eta: 7 floats each): refract_dir(), "results" (t and
 * the returned flag: 4 floats each). */
static void refract_case(prod_t *p) {
    int n;
    const float *in = c_inputs(p, 7, &n);
    float(*out)[4] = c_results(p, n, sizeof *out);
    for (int k = 0; k < n; k++) {
        const float *r = in + 7 * k;
        vec3 t = {0};
        bool ok = refract_dir(r, r + 3, r[6], t);
        glm_vec3_copy(t, out[k]);
        out[k][3] = ok ? 1.0f : 0.0f;
    }
    prod_out(p, "results", out, sizeof *out * (size_t)n);
    free(out);
}

/* "inputs" (cos_i, n1, n2): fresnel_exact() with R_s and R_p, and
 * fresnel_schlick(), "results" (R, R_s, R_p, Schlick). */
static void fresnel_case(prod_t *p) {
    int n;
    const float *in = c_inputs(p, 3, &n);
    float(*out)[4] = c_results(p, n, sizeof *out);
    for (int k = 0; k < n; k++) {
        const float *r = in + 3 * k;
        out[k][0] = fresnel_exact(r[0], r[1], r[2], &out[k][1], &out[k][2]);
        out[k][3] = fresnel_schlick(r[0], r[1], r[2]);
    }
    prod_out(p, "results", out, sizeof *out * (size_t)n);
    free(out);
}

/* "inputs" (i, n, ior, mode: 8 floats): cross_surface(), "results"
 * (cross_record_t each). */
static void cross_case(prod_t *p) {
    int n;
    const float *in = c_inputs(p, 8, &n);
    cross_record_t *out = c_results(p, n, sizeof *out);
    for (int k = 0; k < n; k++) {
        const float *r = in + 8 * k;
        crossing_t c;
        memset(&c, 0, sizeof c);
        cross_surface(r, r + 3, r[6], (int)r[7], &c);
        glm_vec3_copy(c.reflected, out[k].reflected);
        glm_vec3_copy(c.refracted, out[k].refracted);
        out[k].reflectance = c.reflectance, out[k].transmittance = c.transmittance;
        out[k].entering = c.entering ? 1.0f : 0.0f, out[k].tir = c.tir ? 1.0f : 0.0f;
    }
    prod_out(p, "results", out, sizeof *out * (size_t)n);
    free(out);
}

/* "inputs" (n_d, V): dispersion_indices(), "results" (vec3 each). */
static void dispersion_case(prod_t *p) {
    int n;
    const float *in = c_inputs(p, 2, &n);
    vec3 *out = c_results(p, n, sizeof *out);
    for (int k = 0; k < n; k++) dispersion_indices(in[2 * k], in[2 * k + 1], out[k]);
    prod_out(p, "results", out, sizeof *out * (size_t)n);
    free(out);
}

/* A cube of radiance 1 everywhere. */
static bool white_cube(tex_t *cube) {
    img_t faces[6] = {{0}};
    bool ok = true;
    for (int f = 0; f < 6 && ok; f++) {
        ok = img_alloc(&faces[f], 4, 4, 3);
        for (int i = 0; ok && i < 4 * 4 * 3; i++) faces[f].data[i] = 1.0f;
    }
    ok = ok && env_cube_upload(cube, faces);
    for (int f = 0; f < 6; f++) img_free(&faces[f]);
    return ok;
}

typedef struct glass_draw_t {
    app_t *app;
    lab10_glass_draw_t draw;
    bool drawn;
} glass_draw_t;

static void draw_glass(void *user) {
    glass_draw_t *d = user;
    d->drawn = lab10_draw_glass(d->app, &d->draw);
}

/* The lab opened as the judge asked; "view_proj" (mat4), "eye" (vec3),
 * "width", "height", "output" (lab.h's OUTPUT_*), "cube" (cases.h's
 * CUBE_*) and optionally "ior_rgb" (vec3: the indices per channel,
 * dispersion on): the glass alone drawn by the lab with the student's
 * shaders into a float target (alpha 0 where it is not), looking up the
 * cube at mip level 0: "image". */
static void glass_case(prod_t *p) {
    app_t *app = prod_open_lab(p);
    app_camera_t cam;
    memset(&cam, 0, sizeof cam);
    int w, h;
    prod_in_view(p, GLASS_SIZE_MAX, cam.view_proj, cam.inv_view_proj, cam.eye, &w, &h);
    vec3 rgb;
    glass_draw_t d = {app, {.camera = &cam, .output = prod_in_int(p, "output")}};
    if (prod_has(p, "ior_rgb")) {
        PROD_IN(p, "ior_rgb", rgb);
        d.draw.ior_rgb = rgb;
    }
    tex_t cube = {0};
    bool made =
        prod_in_int(p, "cube") == CUBE_WHITE ? white_cube(&cube) : env_direction_cube(DIRECTION_CUBE_SIZE, &cube);
    if (!made) prod_fail(p, "no cube to look up: %s", log_last_error());
    d.draw.cube = &cube;
    img_t out = {0};
    if (!fbo_draw_to_image(w, h, draw_glass, &d, &out) || !d.drawn)
        prod_fail(p, "drawing or reading the image failed: %s", log_last_error());
    prod_out_image(p, "image", &out);
    img_free(&out);
    tex_destroy(&cube);
}

PRODUCER_CASES({"functions", functions_case}, {"refract", refract_case}, {"fresnel", fresnel_case},
               {"cross", cross_case}, {"dispersion", dispersion_case}, {"glass", glass_case});
