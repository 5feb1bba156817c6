/* Lab 02 — shadow bias: your code (see student.h and README.md). */
#include "student.h"

#include "shadelab/gl.h"

/* TODO(lab): your recommended settings. All zero = no bias: acne everywhere. */
const bias_settings_t recommended_bias = {0};

float shadow_texel_world(const mat4 light_proj, int resolution) {
    (void)light_proj;
    (void)resolution;
    /* TODO(lab): recover the projection's width and height from the matrix
     * and divide the larger by the resolution. An orthographic projection
     * maps [left, right] and [bottom, top] onto [-1, 1]: where in the matrix
     * (cglm: m[column][row]) does that leave each side's length? */
    return 0.0f;
}

void depth_pass_state(const bias_settings_t *s) {
    (void)s;
    /* TODO(lab): polygon offset and front-face culling (see student.h). */
}
