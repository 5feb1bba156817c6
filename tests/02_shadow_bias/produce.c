/* Lab 02 — the producer of the graded tests (see tests/common/producer.h):
 * what the student's code computes, handed to the judges as data. Probes
 * and renders are the common cases; this lab adds the texel size and the
 * depth pass's GL state. */
#include "cases.h"
#include "lab.h"
#include "producer.h"
#include "shadelab/gl.h"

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

PRODUCER_CASES({"texel", texel_case}, {"depth_state", depth_state_case});
