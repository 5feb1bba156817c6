/* env_reference — the kit's part of lab 08's answers (library shadelab_env):
 * the angular map, the crosses, the lookup in any layout and the
 * conversion to a cube map on the CPU and the GPU, and what the labs after
 * 08 build on them (a face-image look-up, the direction cube, a lab's
 * environment and its cube in one call). The mappings they build
 * on (lat-long, mirror ball, cube-map faces, texel solid angles) are lab
 * 08's solution itself, solutions/08_environment_maps/student.c, compiled
 * into the same library with env_ names (common/CMakeLists.txt). Lab 08
 * asks students to write those; the labs after it link this library. The
 * conventions are env.h's. */
#include <math.h>
#include <string.h>

#include "shadelab/app.h"
#include "shadelab/env.h"
#include "shadelab/gl.h"
#include "shadelab/log.h"

static const float PI = 3.14159265358979f;

static float clampf(float x, float lo, float hi) { return x < lo ? lo : x > hi ? hi : x; }

/* ---- angular map ------------------------------------------------------------------ */

void env_dir_to_angular(const vec3 d, vec2 uv) {
    vec3 n = {d[0], d[1], d[2]};
    if (glm_vec3_norm2(n) > 0)
        glm_vec3_normalize(n);
    else
        n[2] = 1.0f; /* no direction: the centre, as env_angular.glsl */
    float rho = sqrtf(n[0] * n[0] + n[1] * n[1]), theta = acosf(clampf(n[2], -1.0f, 1.0f));
    if (rho < 1e-7f) {
        uv[0] = n[2] > 0 ? 0.5f : 1.0f; /* backwards: a point of the rim */
        uv[1] = 0.5f;
        return;
    }
    float r = theta / (PI * rho);
    uv[0] = 0.5f + 0.5f * n[0] * r;
    uv[1] = 0.5f - 0.5f * n[1] * r;
}

bool env_angular_to_dir(const vec2 uv, vec3 d) {
    float x = 2.0f * uv[0] - 1.0f, y = 1.0f - 2.0f * uv[1], r = sqrtf(x * x + y * y);
    if (r > 1.0f) return false;
    if (r < 1e-7f) {
        glm_vec3_copy((vec3){0.0f, 0.0f, 1.0f}, d);
        return true;
    }
    float theta = PI * r, s = sinf(theta) / r;
    d[0] = x * s;
    d[1] = y * s;
    d[2] = cosf(theta);
    return true;
}

/* ---- crosses ---------------------------------------------------------------------- */

/* Where each face's cell is in a cross (column, row), and the position
 * (a, b) in [0, 1]^2 within the cell (a right, b down) of a direction d
 * on that face: each cell is the face seen from the centre, upright for
 * the side faces, joined to -Z's edges for +Y and -Y, and (vertical cross)
 * joined to -Y's bottom edge for +Z. */
static void cross_cell(env_layout_t cross, int face, int *col, int *row) {
    static const int h[6][2] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {3, 1}, {1, 1}};
    static const int v[6][2] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 3}, {1, 1}};
    const int(*c)[2] = cross == ENV_CROSS_V ? v : h;
    *col = c[face][0];
    *row = c[face][1];
}

static void cell_position(env_layout_t cross, int face, const vec3 d, vec2 ab) {
    float x, y; /* the cell's right and down, in [-1, 1] */
    switch (face) {
    case 0: x = d[2] / d[0], y = -d[1] / d[0]; break;  /* +X: right +z */
    case 1: x = d[2] / d[0], y = d[1] / d[0]; break;   /* -X: right -z (d[0] < 0) */
    case 2: x = d[0] / d[1], y = -d[2] / d[1]; break;  /* +Y: up +z */
    case 3: x = -d[0] / d[1], y = -d[2] / d[1]; break; /* -Y: down +z (d[1] < 0) */
    case 4:                                            /* +Z */
        if (cross == ENV_CROSS_V)
            x = d[0] / d[2], y = d[1] / d[2]; /* upside down below -Y */
        else
            x = -d[0] / d[2], y = -d[1] / d[2];
        break;
    default: x = -d[0] / d[2], y = d[1] / d[2]; break; /* -Z: right +x (d[2] < 0) */
    }
    ab[0] = 0.5f * (x + 1.0f);
    ab[1] = 0.5f * (y + 1.0f);
}

void env_cross_uv(env_layout_t cross, int face, const vec2 st, vec2 uv) {
    vec3 d;
    vec2 ab;
    int col, row;
    env_cube_dir(face, st, d);
    cell_position(cross, face, d, ab);
    cross_cell(cross, face, &col, &row);
    float cols = cross == ENV_CROSS_V ? 3.0f : 4.0f, rows = cross == ENV_CROSS_V ? 4.0f : 3.0f;
    uv[0] = ((float)col + ab[0]) / cols;
    uv[1] = ((float)row + ab[1]) / rows;
}

/* ---- look-up and conversion -------------------------------------------------------- */

void env_lookup(const env_image_t *env, const vec3 d_in, vec3 out) {
    const img_t *img = &env->img;
    vec2 uv;
    /* No direction (zero, or not finite): straight ahead, -z. */
    vec3 d = {0.0f, 0.0f, -1.0f};
    float len2 = d_in[0] * d_in[0] + d_in[1] * d_in[1] + d_in[2] * d_in[2];
    if (isfinite(len2) && len2 > 0) glm_vec3_copy((float *)d_in, d);
    switch (env->layout) {
    case ENV_BALL: env_dir_to_ball(d, uv); break;
    case ENV_ANGULAR: env_dir_to_angular(d, uv); break;
    case ENV_CROSS_H:
    case ENV_CROSS_V: {
        /* Within the face's own cell only: its neighbours in the image are
         * not its neighbours on the sphere. */
        vec2 st, ab;
        int face = env_cube_face(d, st), col, row;
        cell_position(env->layout, face, d, ab);
        cross_cell(env->layout, face, &col, &row);
        int n = img->width / (env->layout == ENV_CROSS_V ? 3 : 4);
        env_bilinear(img, ((float)col + ab[0]) * (float)n, ((float)row + ab[1]) * (float)n, col * n, row * n,
                     (col + 1) * n, (row + 1) * n, false, out);
        return;
    }
    default: env_dir_to_latlong(d, uv); break;
    }
    env_bilinear(img, uv[0] * (float)img->width, uv[1] * (float)img->height, 0, 0, img->width, img->height,
                 env->layout == ENV_LATLONG, out);
}

bool env_to_cube(const env_image_t *env, int size, img_t faces[6]) {
    memset(faces, 0, sizeof(img_t) * 6);
    for (int f = 0; f < 6; f++) {
        if (!img_alloc(&faces[f], size, size, 3)) {
            for (int k = 0; k < f; k++) img_free(&faces[k]);
            return false;
        }
        for (int y = 0; y < size; y++)
            for (int x = 0; x < size; x++) {
                /* Row 0 of a face image is at t = 1 (tex_read's order). */
                vec2 st = {((float)x + 0.5f) / (float)size, 1.0f - ((float)y + 0.5f) / (float)size};
                vec3 d;
                env_cube_dir(f, st, d);
                env_lookup(env, d, img_px(&faces[f], x, y));
            }
    }
    return true;
}

bool env_make_cube(const env_image_t *env, int size, const char *const dirs[SHD_MAX_DIRS], tex_t *cube) {
    memset(cube, 0, sizeof *cube);
    if (env->layout == ENV_CROSS_H || env->layout == ENV_CROSS_V) {
        img_t faces[6];
        if (!env_to_cube(env, size, faces)) return false;
        bool ok = env_cube_upload(cube, faces);
        for (int f = 0; f < 6; f++) img_free(&faces[f]);
        return ok;
    }
    shd_desc_t d = {.vs = "fullscreen.vert", .fs = "env_convert.frag"};
    for (int i = 0; i < SHD_MAX_DIRS && dirs[i]; i++) d.dirs[i] = dirs[i];
    shd_t prog;
    tex_t source = {0};
    if (!shd_create(&prog, &d)) {
        log_error("converting the environment to a cube map: %s", prog.error);
        return false;
    }
    bool ok = env_texture(&source, env) && env_convert_cube(&source, env->layout, &prog, size, cube);
    tex_destroy(&source);
    shd_destroy(&prog);
    return ok;
}

void env_faces_lookup(const img_t faces[6], const vec3 d, vec3 out) {
    vec2 st;
    int face = env_cube_face(d, st);
    const img_t *img = &faces[face];
    env_bilinear(img, st[0] * (float)img->width, (1.0f - st[1]) * (float)img->height, 0, 0, img->width, img->height,
                 false, out);
}

bool env_direction_cube(int size, tex_t *cube) {
    img_t faces[6] = {{0}};
    bool ok = true;
    for (int f = 0; f < 6 && ok; f++) {
        ok = img_alloc(&faces[f], size, size, 3);
        for (int y = 0; ok && y < size; y++)
            for (int x = 0; x < size; x++) {
                /* tex_read's rows: row 0 is t = 1 */
                vec2 st = {((float)x + 0.5f) / (float)size, 1.0f - ((float)y + 0.5f) / (float)size};
                vec3 d;
                env_cube_dir(f, st, d);
                float *px = img_px(&faces[f], x, y);
                for (int c = 0; c < 3; c++) px[c] = d[c] * 0.5f + 0.5f;
            }
    }
    ok = ok && env_cube_upload(cube, faces);
    for (int f = 0; f < 6; f++) img_free(&faces[f]);
    return ok;
}

bool env_lab_cube(struct app_t *app, const char *param, int max_size, int size, env_image_t *env, tex_t *cube) {
    env_image_t next;
    if (!env_load_for_lab(app, param, max_size, &next)) return false;
    const char *dirs[SHD_MAX_DIRS];
    app_shader_dirs(app, dirs);
    tex_t made;
    if (!env_make_cube(&next, size, dirs, &made)) {
        env_free(&next);
        return false;
    }
    env_free(env);
    tex_destroy(cube);
    *env = next, *cube = made;
    return true;
}
