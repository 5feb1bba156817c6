/* Lab 02 — the producer of the graded tests (see tests/common/producer.h):
 * what the student's code computes, handed to the judges as data. Probes
 * and renders are the common cases; this lab adds the texel size, the
 * depth pass's GL state and the receiver-plane probe. */
#include "cases.h"
#include "lab.h"
#include "producer.h"
#include "shadelab/gl.h"
#include "shadelab/log.h"
#include "shadelab/mesh.h"
#include "shadelab/shd.h"
#include "shadelab/tex.h"

/* shadow_texel_world() of each of "projs" at the matching "sizes": "texels". */
static void texel_case(prod_t *p) {
    int n, m;
    const mat4 *projs = prod_in_array(p, "projs", sizeof(mat4), &n);
    const int *sizes = prod_in_array(p, "sizes", sizeof(int), &m);
    if (n != m || n > 64) prod_fail(p, "texel: %d matrices, %d sizes", n, m);
    float out[64];
    for (int i = 0; i < n; i++) out[i] = shadow_texel_world(projs[i], sizes[i]);
    prod_out(p, "texels", out, sizeof(float) * (size_t)n);
}

/* The GL state depth_pass_state() leaves after each of "settings", called
 * one after the other in one context: "states". */
static void depth_state_case(prod_t *p) {
    int n;
    const bias_settings_t *settings = prod_in_array(p, "settings", sizeof(bias_settings_t), &n);
    if (n > 16) prod_fail(p, "at most 16 settings");
    prod_open_plain(p, 8, 8);
    depth_state_t out[16];
    for (int i = 0; i < n; i++) {
        depth_pass_state(&settings[i]);
        GLint mode = 0, front = 0;
        glGetFloatv(GL_POLYGON_OFFSET_FACTOR, &out[i].factor);
        glGetFloatv(GL_POLYGON_OFFSET_UNITS, &out[i].units);
        glGetIntegerv(GL_CULL_FACE_MODE, &mode);
        glGetIntegerv(GL_FRONT_FACE, &front);
        out[i].offset_fill = glIsEnabled(GL_POLYGON_OFFSET_FILL);
        out[i].cull = glIsEnabled(GL_CULL_FACE);
        out[i].cull_mode = mode;
        out[i].front_face = front;
    }
    prod_out(p, "states", out, sizeof(depth_state_t) * (size_t)n);
}

/* receiver_plane_bias() on each of "cases" (rp_case_t), through
 * shaders/probe_receiver.frag drawn into an RP_SIZE x RP_SIZE target: the
 * common probe's target is one row, and screen derivatives need a 2x2 block
 * of pixels. "results": RP_SIZE * RP_SIZE vec4s per case. */
static void receiver_plane_case(prod_t *p) {
    int n;
    const rp_case_t *cases = prod_in_array(p, "cases", sizeof(rp_case_t), &n);
    if (n < 1 || n > 16) prod_fail(p, "receiver_plane: %d cases (1 to 16)", n);
    prod_probe_t probe;
    prod_probe_open(p, prod_open_plain(p, RP_SIZE, RP_SIZE), "probe_receiver.frag", 1, &probe);
    tex_t target = {0};
    fbo_t fbo = {0};
    if (!tex_create(&target,
                    &(tex_desc_t){.width = RP_SIZE, .height = RP_SIZE, .format = GL_RGBA32F, .nearest = true}) ||
        !fbo_create(&fbo, &(fbo_desc_t){.color = &target}))
        prod_fail(p, "receiver_plane: no target: %s", log_last_error());
    static float out[16][RP_SIZE * RP_SIZE][4];
    const float size[2] = {RP_SIZE, RP_SIZE};
    for (int i = 0; i < n; i++) {
        const rp_case_t *c = &cases[i];
        shd_use(&probe.prog);
        shd_set_mat4(&probe.prog, "u_inv_view_proj", (const float *)c->inv_view_proj);
        shd_set_mat4(&probe.prog, "u_light_view_proj", (const float *)c->light_view_proj);
        shd_set_vec4(&probe.prog, "u_plane", c->plane);
        shd_set_vec2(&probe.prog, "u_size", size);
        shd_set_float(&probe.prog, "u_texel", c->texel);
        shd_set_int(&probe.prog, "u_edge_on", c->edge_on);
        fbo_bind(&fbo);
        glViewport(0, 0, RP_SIZE, RP_SIZE);
        glDisable(GL_DEPTH_TEST);
        mesh_draw_fullscreen();
        img_t img = {0};
        if (!tex_read(&target, 0, &img))
            prod_fail(p, "receiver_plane: reading the results failed: %s", log_last_error());
        memcpy(out[i], img.data, sizeof out[i]);
        img_free(&img);
    }
    prod_out(p, "results", out, sizeof out[0] * (size_t)n);
    fbo_destroy(&fbo);
    tex_destroy(&target);
    prod_probe_close(&probe);
}

PRODUCER_CASES({"texel", texel_case}, {"depth_state", depth_state_case}, {"receiver_plane", receiver_plane_case});
