/* Lab 09 — the producer of the graded tests (see tests/common/producer.h):
 * what the student's code computes, handed to the judge as data: the GLSL
 * functions on batches of inputs through a probe, normal_matrix() and
 * cube_face_camera() on the judge's inputs, the mirror rendered by the lab
 * with the student's shaders, and a cube map rendered through the
 * student's face cameras. */
#include <stdlib.h>
#include <string.h>

#include "cases.h"
#include "lab.h"
#include "producer.h"
#include "shadelab/gl.h"
#include "shadelab/log.h"

/* "pairs" (2n vec4: a0, b0, a1, b1, ...), "mode" and the uniforms
 * "matrix" (mat3), "box_min", "box_max", "probe", "centre", "half" (vec3):
 * the GLSL function on each pair, "results". */
static void functions_case(prod_t *p) {
    prod_probe_t probe;
    tex_t input;
    int n = prod_probe_batch(p, "pairs", 2, PROBE_INPUTS_MAX, "probe_reflect.frag", &probe, &input);
    float m[9], v[3];
    PROD_IN(p, "matrix", m);
    shd_set_mat3(&probe.prog, "u_matrix", m);
    static const char *const vecs[5][2] = {{"box_min", "u_box_min"},
                                           {"box_max", "u_box_max"},
                                           {"probe", "u_probe"},
                                           {"centre", "u_centre"},
                                           {"half", "u_half"}};
    for (int k = 0; k < 5; k++) {
        PROD_IN(p, vecs[k][0], v);
        shd_set_vec3(&probe.prog, vecs[k][1], v);
    }
    prod_probe_send(p, &probe, n);
    tex_destroy(&input);
}

/* "models" (mat4 each): normal_matrix() of each, "normals" (mat3 each). */
static void normal_matrix_case(prod_t *p) {
    int n;
    const mat4 *models = prod_in_array(p, "models", sizeof(mat4), &n);
    if (n < 1 || n > 1024) prod_fail(p, "1 to 1024 models");
    mat3 *out = calloc((size_t)n, sizeof *out);
    if (!out) prod_fail(p, "no memory");
    for (int i = 0; i < n; i++) normal_matrix(models[i], out[i]);
    prod_out(p, "normals", out, sizeof *out * (size_t)n);
    free(out);
}

/* "centre" (vec3), "near", "far": cube_face_camera() for the six faces,
 * "views" and "projs" (6 mat4 each). */
static void face_cameras_case(prod_t *p) {
    vec3 centre;
    PROD_IN(p, "centre", centre);
    float near = prod_in_float(p, "near"), far = prod_in_float(p, "far");
    mat4 views[6], projs[6];
    memset(views, 0, sizeof views);
    memset(projs, 0, sizeof projs);
    for (int f = 0; f < 6; f++) cube_face_camera(f, centre, near, far, views[f], projs[f]);
    prod_out(p, "views", views, sizeof views);
    prod_out(p, "projs", projs, sizeof projs);
}

typedef struct mirror_draw_t {
    app_t *app;
    const lab09_camera_t *camera;
    int output;
    tex_t cube;
} mirror_draw_t;

static void draw_mirror(void *user) {
    mirror_draw_t *d = user;
    lab09_draw_mirror(d->app, d->camera, &d->cube, d->output, 0.0f);
}

/* The lab opened as the judge asked; "view_proj" (mat4), "eye" (vec3),
 * "width", "height", "output" (lab.h's OUTPUT_*): the mirror alone drawn by
 * the lab with the student's shaders into a float target (alpha 0 where
 * it is not), looking up the direction cube at mip level 0: "image". */
static void mirror_case(prod_t *p) {
    app_t *app = prod_open_lab(p);
    lab09_camera_t cam;
    int w, h;
    prod_in_view(p, MIRROR_SIZE_MAX, cam.view_proj, cam.inv_view_proj, cam.eye, &w, &h);
    mirror_draw_t draw = {app, &cam, prod_in_int(p, "output")};
    if (!env_direction_cube(DIRECTION_CUBE_SIZE, &draw.cube)) prod_fail(p, "no direction cube: %s", log_last_error());
    img_t out = {0};
    if (!fbo_draw_to_image(w, h, draw_mirror, &draw, &out))
        prod_fail(p, "drawing or reading the image failed: %s", log_last_error());
    prod_out_image(p, "image", &out);
    img_free(&out);
}

/* The cube of cases.h's scene rendered through the student's face
 * cameras: "face0" .. "face5" (RGBA, radiance, rows as tex_read gives). */
static void cube_faces_case(prod_t *p) {
    app_t *app = prod_open_lab(p);
    scene_t scene = {0};
    if (!cube_test_scene(&scene)) prod_fail(p, "no test scene");
    tex_t cube = {0};
    if (!lab09_render_cube(app, &scene, cube_test_centre, CUBE_TEST_SIZE, false, &cube))
        prod_fail(p, "rendering the cube failed: %s", log_last_error());
    prod_out_cube(p, &cube);
    tex_destroy(&cube);
    scene_destroy(&scene);
}

PRODUCER_CASES({"functions", functions_case}, {"normal_matrix", normal_matrix_case},
               {"face_cameras", face_cameras_case}, {"mirror", mirror_case}, {"cube_faces", cube_faces_case});
