/* Lab 08 — the producer of the graded tests (see tests/common/producer.h):
 * what the student's code computes, handed to the judge as data: the C
 * functions on batches of inputs, the GLSL functions on the same through a
 * probe, the cube maps latlong_to_cube() and the GPU conversion (the
 * student's env_map.glsl in the kit's env_convert.frag) make, and the
 * texel solid angles of the stretch task. */
#include <stdlib.h>
#include <string.h>

#include "cases.h"
#include "lab.h"
#include "producer.h"
#include "shadelab/gl.h"
#include "shadelab/log.h"
#include "shadelab/mesh.h"

/* "dirs" (vec4 each, xyz used) and "uvs" (vec4: u, v, and for cube_dir the
 * face in z): every C function on them. Results, a vec4 per input:
 * "latlong" (u, v), "latlong_dir" (xyz), "ball" (u, v), "ball_dir" (xyz,
 * w = 1 when inside), "cube" (s, t, face), "cube_dir" (xyz). */
static void c_functions_case(prod_t *p) {
    int nd, nu;
    const float(*dirs)[4] = prod_in_array(p, "dirs", sizeof(float[4]), &nd);
    const float(*uvs)[4] = prod_in_array(p, "uvs", sizeof(float[4]), &nu);
    if (nd > FUNCTION_INPUTS_MAX || nu > FUNCTION_INPUTS_MAX) prod_fail(p, "at most %d inputs", FUNCTION_INPUTS_MAX);
    float(*out)[4] = calloc((size_t)(nd > nu ? nd : nu) + 1, sizeof *out);
    if (!out) prod_fail(p, "no memory");
    static const char *const names[6] = {"latlong", "latlong_dir", "ball", "ball_dir", "cube", "cube_dir"};
    for (int k = 0; k < 6; k++) {
        bool on_dirs = k % 2 == 0; /* latlong, ball, cube: on directions; their inverses on (u, v) */
        int n = on_dirs ? nd : nu;
        for (int i = 0; i < n; i++) {
            float *o = out[i];
            memset(o, 0, sizeof out[i]);
            const float *d = dirs[on_dirs ? i : 0], *uv = uvs[on_dirs ? 0 : i];
            switch (k) {
            case 0: dir_to_latlong(d, o); break;
            case 1: latlong_to_dir(uv, o); break;
            case 2: dir_to_ball(d, o); break;
            case 3: o[3] = ball_to_dir(uv, o) ? 1.0f : 0.0f; break;
            case 4: o[2] = (float)cube_face(d, o); break;
            default: cube_dir((int)uv[2], uv, o); break;
            }
        }
        prod_out(p, names[k], out, sizeof *out * (size_t)n);
    }
    free(out);
}

/* "inputs" (vec4 each) and "mode" (cases.h): the GLSL function on each,
 * through probe_env.frag: "results". */
static void glsl_functions_case(prod_t *p) {
    prod_probe_t probe;
    tex_t input;
    int n = prod_probe_batch(p, "inputs", 1, 4096, "probe_env.frag", &probe, &input);
    prod_probe_send(p, &probe, n);
    tex_destroy(&input);
}

/* The lat-long image of a conversion case: "width" x "width"/2, "pixels" (RGB). */
static void latlong_input(prod_t *p, img_t *img) {
    int w = prod_in_int(p, "width"), n;
    if (w < 2 || w > CONVERT_LATLONG_MAX || w % 2) prod_fail(p, "a lat-long 2 to %d wide, even", CONVERT_LATLONG_MAX);
    const float *px = prod_in_array(p, "pixels", sizeof(float) * 3, &n);
    if (n != w * (w / 2) || !img_alloc(img, w, w / 2, 3)) prod_fail(p, "the lat-long's pixels do not fit its size");
    memcpy(img->data, px, sizeof(float) * 3 * (size_t)n);
}

static int face_size(prod_t *p) {
    int size = prod_in_int(p, "size");
    if (size < 1 || size > CONVERT_FACE_MAX) prod_fail(p, "faces of 1 to %d texels", CONVERT_FACE_MAX);
    return size;
}

/* latlong_to_cube() on the lat-long: "face0" .. "face5" (RGB images, grey
 * 0.18 where it wrote nothing). */
static void cube_cpu_case(prod_t *p) {
    img_t ll = {0}, faces[6] = {{0}};
    latlong_input(p, &ll);
    int size = face_size(p);
    for (int f = 0; f < 6; f++) {
        if (!img_alloc(&faces[f], size, size, 3)) prod_fail(p, "no memory");
        for (int i = 0; i < size * size * 3; i++) faces[f].data[i] = 0.18f;
    }
    latlong_to_cube(&ll, size, faces);
    for (int f = 0; f < 6; f++) {
        char name[8];
        snprintf(name, sizeof name, "face%d", f);
        prod_out_image(p, name, &faces[f]);
        img_free(&faces[f]);
    }
    img_free(&ll);
}

/* The same through the GPU: env_convert.frag with the student's
 * env_map.glsl renders each face; read back as "face0" .. "face5". */
static void cube_gpu_case(prod_t *p) {
    img_t ll = {0};
    latlong_input(p, &ll);
    int size = face_size(p);
    app_t *app = prod_open_plain(p, 64, 64);
    prod_probe_t probe;
    prod_probe_open(p, app, "env_convert.frag", 1, &probe);
    tex_t source, cube;
    env_image_t env = {.img = ll, .layout = ENV_LATLONG};
    if (!env_texture(&source, &env) || !env_convert_cube(&source, ENV_LATLONG, &probe.prog, size, &cube))
        prod_fail(p, "converting on the GPU failed: %s", log_last_error());
    prod_out_cube(p, &cube);
    prod_probe_close(&probe);
    tex_destroy(&source), tex_destroy(&cube);
    img_free(&ll);
}

/* cube_texel_solid_angle() for every texel of a face of "size": "omega"
 * (double each, row by row). */
static void solid_angle_case(prod_t *p) {
    int size = face_size(p);
    double *omega = calloc((size_t)size * (size_t)size, sizeof *omega);
    if (!omega) prod_fail(p, "no memory");
    for (int y = 0; y < size; y++)
        for (int x = 0; x < size; x++) omega[y * size + x] = cube_texel_solid_angle(size, x, y);
    prod_out(p, "omega", omega, sizeof *omega * (size_t)size * (size_t)size);
    free(omega);
}

PRODUCER_CASES({"c_functions", c_functions_case}, {"glsl_functions", glsl_functions_case}, {"cube_cpu", cube_cpu_case},
               {"cube_gpu", cube_gpu_case}, {"solid_angle", solid_angle_case});
