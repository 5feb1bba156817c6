/* Lab 11 — the producer of the graded tests (see tests/common/producer.h):
 * what the student's code computes, handed to the judge as data: the C
 * functions on the judge's texels and queries, the lab's own pipeline on a
 * shipped environment, the GLSL functions through a probe, and the objects
 * rendered by the lab with the student's shaders, looking up cubes the
 * judge can read. */
#include <stdlib.h>
#include <string.h>

#include "cases.h"
#include "lab.h"
#include "producer.h"
#include "shadelab/gl.h"
#include "shadelab/log.h"

static void *results(prod_t *p, int n, size_t size) {
    void *out = calloc((size_t)(n > 0 ? n : 1), size);
    if (!out) prod_fail(p, "no memory");
    return out;
}

/* The judge's texels ("texels": texel_record_t each) as sh_texels_t. */
static void in_texels(prod_t *p, sh_texels_t *t) {
    int n;
    const texel_record_t *in = prod_in_array(p, "texels", sizeof *in, &n);
    if (n < 1 || n > TEXELS_MAX) prod_fail(p, "1 to %d texels", TEXELS_MAX);
    if (!sh_texels_alloc(t, n)) prod_fail(p, "no memory");
    for (int k = 0; k < n; k++) {
        t->x[k] = in[k].d[0], t->y[k] = in[k].d[1], t->z[k] = in[k].d[2];
        t->r[k] = in[k].l[0], t->g[k] = in[k].l[1], t->b[k] = in[k].l[2];
    }
}

static const float *in_queries(prod_t *p, const char *name, int size, int *n) {
    const float *q = prod_in_array(p, name, sizeof(float) * (size_t)size, n);
    if (*n < 1 || *n > QUERIES_MAX) prod_fail(p, "1 to %d queries", QUERIES_MAX);
    return q;
}

/* "faces" (6 n x n RGB images, face after face, rows top first) and
 * "size" (n): cube_texels(), "texels" (texel_record_t each). */
static void texels_case(prod_t *p) {
    int n = prod_in_int(p, "size"), count;
    if (n < 1 || n > 64) prod_fail(p, "faces of 1 to 64 texels per side");
    const float *in = prod_in_array(p, "faces", sizeof(float) * 3 * (size_t)n * (size_t)n, &count);
    if (count != 6) prod_fail(p, "six faces");
    img_t faces[6] = {{0}};
    for (int f = 0; f < 6; f++) {
        if (!img_alloc(&faces[f], n, n, 3)) prod_fail(p, "no memory");
        memcpy(faces[f].data, in + (size_t)f * 3 * n * n, sizeof(float) * 3 * (size_t)n * (size_t)n);
    }
    sh_texels_t t;
    if (!sh_texels_alloc(&t, 6 * n * n)) prod_fail(p, "no memory");
    cube_texels(faces, &t);
    int total = 6 * n * n; /* what was allocated, whatever the student's code did to t.count */
    texel_record_t *out = results(p, total, sizeof *out);
    for (int k = 0; k < total; k++) out[k] = (texel_record_t){{t.x[k], t.y[k], t.z[k]}, {t.r[k], t.g[k], t.b[k]}};
    prod_out(p, "texels", out, sizeof *out * (size_t)total);
    free(out);
    sh_texels_free(&t);
    for (int f = 0; f < 6; f++) img_free(&faces[f]);
}

/* "texels" and "normals" (vec3 each): irradiance_at(), "results" (vec3 each). */
static void irradiance_case(prod_t *p) {
    sh_texels_t t;
    in_texels(p, &t);
    int n;
    const float *q = in_queries(p, "normals", 3, &n);
    vec3 *out = results(p, n, sizeof *out);
    for (int k = 0; k < n; k++) irradiance_at(&t, q + 3 * k, out[k]);
    prod_out(p, "results", out, sizeof *out * (size_t)n);
    free(out);
    sh_texels_free(&t);
}

/* "texels" and "queries" (r, s: 4 floats each): phong_at(), "results". */
static void phong_case(prod_t *p) {
    sh_texels_t t;
    in_texels(p, &t);
    int n;
    const float *q = in_queries(p, "queries", 4, &n);
    vec3 *out = results(p, n, sizeof *out);
    for (int k = 0; k < n; k++) phong_at(&t, q + 4 * k, q[4 * k + 3], out[k]);
    prod_out(p, "results", out, sizeof *out * (size_t)n);
    free(out);
    sh_texels_free(&t);
}

/* "texels" and "bands" (int): project_sh(), "coeffs" (25 x 3 floats) and
 * "bands" as the student set them. */
static void project_case(prod_t *p) {
    sh_texels_t t;
    in_texels(p, &t);
    sh_rgb_t out;
    memset(&out, 0, sizeof out);
    project_sh(&t, prod_in_int(p, "bands"), &out);
    PROD_OUT(p, "coeffs", out.c);
    PROD_OUT(p, "bands", out.bands);
    sh_texels_free(&t);
}

/* "coeffs" (9 x 3 floats) and "normals": irradiance_sh9(), "results". */
static void sh9_case(prod_t *p) {
    sh_rgb_t l;
    memset(&l, 0, sizeof l);
    l.bands = 3;
    memcpy(l.c, prod_in(p, "coeffs", sizeof(float[9][3])), sizeof(float[9][3]));
    int n;
    const float *q = in_queries(p, "normals", 3, &n);
    vec3 *out = results(p, n, sizeof *out);
    for (int k = 0; k < n; k++) irradiance_sh9(&l, q + 3 * k, out[k]);
    prod_out(p, "results", out, sizeof *out * (size_t)n);
    free(out);
}

/* "bands" (ints): cosine_band() of each, "results" (floats). */
static void cosine_case(prod_t *p) {
    int n;
    const int *l = prod_in_array(p, "bands", sizeof(int), &n);
    if (n < 1 || n > 64) prod_fail(p, "1 to 64 bands");
    float *out = results(p, n, sizeof *out);
    for (int k = 0; k < n; k++) out[k] = cosine_band(l[k]);
    prod_out(p, "results", out, sizeof *out * (size_t)n);
    free(out);
}

/* The lab opened as the judge asked (its `env`, `input`, `map_size`): the
 * lab's own pipeline with the student's code on the environment's faces
 * (lab11_env_faces): the brute-force map "face0".."face5" and the
 * coefficients "coeffs" (25 x 3). */
static void pipeline_case(prod_t *p) {
    app_t *app = prod_open_lab(p);
    int input = lab11_input_size(app), size = lab11_map_size(app);
    if (input > PIPELINE_MAX || size > PIPELINE_MAX) prod_fail(p, "sizes up to %d", PIPELINE_MAX);
    img_t small[6] = {{0}}, map[6] = {{0}};
    sh_texels_t t;
    if (!lab11_downsample(lab11_env_faces(), input, small) || !lab11_texels(small, &t) ||
        !lab11_irradiance_map(NULL, &t, size, 1, true, map, NULL))
        prod_fail(p, "the map could not be made: %s", log_last_error());
    for (int f = 0; f < 6; f++) {
        char name[8];
        snprintf(name, sizeof name, "face%d", f);
        prod_out_image(p, name, &map[f]);
        img_free(&map[f]);
        img_free(&small[f]);
    }
    PROD_OUT(p, "coeffs", lab11_env_sh()->c);
    sh_texels_free(&t);
}

/* "inputs" (vec4 each), "mode" (cases.h's PROBE_*) and "coeffs" (9 x 3
 * floats, u_sh): the GLSL function on each, "results". */
static void functions_case(prod_t *p) {
    prod_probe_t probe;
    tex_t input;
    int n = prod_probe_batch(p, "inputs", 1, PROBE_INPUTS_MAX, "probe_irradiance.frag", &probe, &input);
    glUniform3fv(glGetUniformLocation(probe.prog.id, "u_sh"), 9, prod_in(p, "coeffs", sizeof(float[9][3])));
    prod_probe_send(p, &probe, n);
    tex_destroy(&input);
}

/* A cube the judge can read: the direction cube, or a chain of constant levels. */
static bool judge_cube(int kind, tex_t *cube) {
    if (kind == CUBE_DIRECTION) return env_direction_cube(DIRECTION_CUBE_SIZE, cube);
    img_t levels[LAB11_GLOSSY_LEVELS][6];
    memset(levels, 0, sizeof levels);
    bool ok = true;
    for (int k = 0; k < LAB11_GLOSSY_LEVELS && ok; k++)
        for (int f = 0; f < 6 && ok; f++) {
            int n = LAB11_GLOSSY_SIZE >> k;
            ok = img_alloc(&levels[k][f], n, n, 3);
            for (int i = 0; ok && i < n * n * 3; i++) levels[k][f].data[i] = (float)k / 5.0f;
        }
    ok = ok && env_cube_upload_levels(cube, (const img_t(*)[6])levels, LAB11_GLOSSY_LEVELS);
    for (int k = 0; k < LAB11_GLOSSY_LEVELS; k++)
        for (int f = 0; f < 6; f++) img_free(&levels[k][f]);
    return ok;
}

typedef struct objects_draw_t {
    app_t *app;
    lab11_draw_t draw;
} objects_draw_t;

static void draw_objects(void *user) {
    objects_draw_t *d = user;
    lab11_draw_objects(d->app, &d->draw);
}

/* The lab opened as the judge asked; "view_proj" (mat4), "eye" (vec3),
 * "width", "height", "output" (lab.h's OUTPUT_*), "irradiance" and
 * "glossy" (CUBE_*: what the objects look up) and optionally "coeffs" (9 or
 * 25 x 3 floats: the coefficients instead of the lab's): the objects alone
 * drawn by the lab with the student's shaders into a float target (alpha 0
 * where there are none), environment lighting only: "image". */
static void objects_case(prod_t *p) {
    app_t *app = prod_open_lab(p);
    app_camera_t cam;
    memset(&cam, 0, sizeof cam);
    int w, h;
    prod_in_view(p, RENDER_SIZE_MAX, cam.view_proj, cam.inv_view_proj, cam.eye, &w, &h);
    objects_draw_t d = {app, {.camera = &cam, .output = prod_in_int(p, "output"), .lighting = LIGHTING_ENVIRONMENT}};
    tex_t irradiance = {0}, glossy = {0};
    int ki = prod_in_int(p, "irradiance"), kg = prod_in_int(p, "glossy");
    if ((ki != CUBE_LAB && !judge_cube(ki, &irradiance)) || (kg != CUBE_LAB && !judge_cube(kg, &glossy)))
        prod_fail(p, "no cube to look up: %s", log_last_error());
    d.draw.irradiance = ki != CUBE_LAB ? &irradiance : NULL;
    d.draw.glossy = kg != CUBE_LAB ? &glossy : NULL;
    sh_rgb_t l;
    if (prod_has(p, "coeffs")) {
        int n;
        const float(*c)[3] = prod_in_array(p, "coeffs", sizeof(float[3]), &n);
        if (n != 9 && n != 25) prod_fail(p, "9 or 25 coefficients");
        memset(&l, 0, sizeof l);
        l.bands = n == 9 ? 3 : 5;
        memcpy(l.c, c, sizeof(float[3]) * (size_t)n);
        d.draw.sh = &l;
    }
    img_t out = {0};
    if (!fbo_draw_to_image(w, h, draw_objects, &d, &out))
        prod_fail(p, "drawing or reading the image failed: %s", log_last_error());
    prod_out_image(p, "image", &out);
    img_free(&out);
    tex_destroy(&irradiance);
    tex_destroy(&glossy);
}

PRODUCER_CASES({"texels", texels_case}, {"irradiance", irradiance_case}, {"phong", phong_case},
               {"project", project_case}, {"sh9", sh9_case}, {"cosine", cosine_case}, {"pipeline", pipeline_case},
               {"functions", functions_case}, {"objects", objects_case});
