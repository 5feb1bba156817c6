/* Lab 03 — the producer of the graded tests (see tests/common/producer.h):
 * what the student's code computes, handed to the judges as data. Probes
 * and renders are the common cases; this lab adds the face matrices,
 * cube_shadow_lit() evaluated against a cube map the judge fills, and the
 * cube map the lab's depth pass renders. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cases.h"
#include "lab.h"
#include "producer.h"
#include "shadelab/gl.h"
#include "shadelab/log.h"
#include "shadelab/mesh.h"

/* cube_face_view() of faces 0..5 for each of "lights" (vec3 each), and
 * cube_face_proj() for each pair of "nears" and "fars" (floats): "views"
 * (6 mat4 per light, face order), "projs" (one mat4 per pair). */
static void faces_case(prod_t *p) {
    int lights_n, nears_n, fars_n;
    const vec3 *lights = prod_in_array(p, "lights", sizeof(vec3), &lights_n);
    const float *nears = prod_in_array(p, "nears", sizeof(float), &nears_n);
    const float *fars = prod_in_array(p, "fars", sizeof(float), &fars_n);
    if (nears_n != fars_n) prod_fail(p, "faces: %d near distances but %d far ones", nears_n, fars_n);
    mat4 *views = calloc((size_t)lights_n * 6 + 1, sizeof(mat4)), *projs = calloc((size_t)nears_n + 1, sizeof(mat4));
    if (!views || !projs) prod_fail(p, "faces: no memory");
    for (int l = 0; l < lights_n; l++) {
        vec3 light;
        glm_vec3_copy((float *)lights[l], light);
        for (int f = 0; f < 6; f++) cube_face_view(f, light, views[6 * l + f]);
    }
    for (int k = 0; k < nears_n; k++) cube_face_proj(nears[k], fars[k], projs[k]);
    prod_out(p, "views", views, sizeof(mat4) * 6 * (size_t)lights_n);
    prod_out(p, "projs", projs, sizeof(mat4) * (size_t)nears_n);
    free(views);
    free(projs);
}

/* "jobs" (lit_job_t each, cases.h): for each, the cube map filled with the
 * job's face values, the lab's uniforms set to the job's, and
 * probe_lit.frag drawn at its points: "results". */
static void lit_case(prod_t *p) {
    int n;
    const lit_job_t *jobs = prod_in_array(p, "jobs", sizeof(lit_job_t), &n);
    for (int k = 0; k < n; k++)
        if (jobs[k].count < 1 || jobs[k].count > LIT_POINTS_MAX) prod_fail(p, "lit: job %d is malformed", k);
    app_t *app = prod_open_plain(p, 64, 64);
    prod_probe_t probe;
    prod_probe_open(p, app, "probe_lit.frag", LIT_POINTS_MAX, &probe);
    /* A few texels a side: every texel of a face holds the same value, so
     * which texel the lookup picks inside a face does not matter. */
    enum { SIDE = 4 };
    tex_t cube;
    if (!tex_create(&cube, &(tex_desc_t){.kind = TEX_CUBE, .width = SIDE, .format = GL_R32F, .nearest = true}))
        prod_fail(p, "lit: no cube map");
    float(*results)[4] = calloc((size_t)n * LIT_POINTS_MAX + 1, sizeof *results);
    if (!results) prod_fail(p, "lit: no memory");
    int at = 0;
    for (int k = 0; k < n; k++) {
        const lit_job_t *job = &jobs[k];
        glBindTexture(GL_TEXTURE_CUBE_MAP, cube.id);
        for (int f = 0; f < 6; f++) {
            float texels[SIDE * SIDE];
            for (int i = 0; i < SIDE * SIDE; i++) texels[i] = job->faces[f];
            glTexSubImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + (GLenum)f, 0, 0, 0, SIDE, SIDE, GL_RED, GL_FLOAT, texels);
        }
        shd_use(&probe.prog);
        tex_bind(&cube, 0);
        shd_set_int(&probe.prog, "u_cube_map", 0);
        shd_set_vec3(&probe.prog, "u_light_pos", job->light);
        shd_set_float(&probe.prog, "u_far", job->far);
        shd_set_float(&probe.prog, "u_bias", job->bias);
        glUniform3fv(glGetUniformLocation(probe.prog.id, "u_points"), job->count, &job->points[0][0]);
        fbo_bind(&probe.fbo);
        glViewport(0, 0, probe.width, 1);
        glDisable(GL_DEPTH_TEST);
        mesh_draw_fullscreen();
        img_t out = {0};
        if (!tex_read(&probe.target, 0, &out)) prod_fail(p, "lit: reading the results failed");
        memcpy(results[at], out.data, sizeof *results * (size_t)job->count);
        img_free(&out);
        at += job->count;
    }
    prod_out(p, "results", results, sizeof *results * (size_t)at);
    free(results);
    tex_destroy(&cube);
    shd_destroy(&probe.prog);
    fbo_destroy(&probe.fbo);
    tex_destroy(&probe.target);
}

/* The lab opened as the judge asks (its parameters, passes = layered
 * among them), one frame drawn: the cube map of that frame's depth pass as
 * "face0" .. "face5"; then the same frame with passes = six, as "six0" ..
 * "six5", so that the judge can tell the layered pass's mistakes from the
 * face matrices' and stored_distance()'s. */
static void cube_case(prod_t *p) {
    app_t *app = prod_open_lab(p);
    int view = app_find_view(app, "cube_faces");
    img_t img = {0};
    if (!app_render(app, view, &img)) prod_fail(p, "cube: rendering the lab failed: %s", log_last_error());
    img_free(&img);
    prod_out_cube(p, lab03_cube_map());
    if (!app_set(app, "passes=six") || !app_render(app, view, &img))
        prod_fail(p, "cube: rendering the six passes failed: %s", log_last_error());
    img_free(&img);
    for (int f = 0; f < 6; f++) {
        char name[8];
        snprintf(name, sizeof name, "six%d", f);
        if (!tex_read(lab03_cube_map(), f, &img)) prod_fail(p, "cube: reading face %d failed", f);
        prod_out_image(p, name, &img);
        img_free(&img);
    }
}

PRODUCER_CASES({"faces", faces_case}, {"lit", lit_case}, {"cube", cube_case});
