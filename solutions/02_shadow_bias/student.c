/* Lab 02 — shadow bias: reference solution. */
#include "student.h"

#include <math.h>

#include "shadelab/gl.h"

/* A small constant for the quantisation of the depth itself, a slope term
 * for grazing light, and half a texel of normal offset for the rest. More
 * offset lifts the thin tile's shadow off the ground at low light (a full
 * texel leaks ~5% of its contact shadow at 8° with a 1024 map). No polygon
 * offset or culling: both move shadows away from thin casters' contacts. */
const bias_settings_t recommended_bias = {
    .constant = 0.0003f,
    .slope = 0.0003f,
    .slope_max = 0.003f,
    .normal_offset = 0.5f,
};

float shadow_texel_world(const mat4 light_proj, int resolution) {
    float width = 2.0f / fabsf(light_proj[0][0]), height = 2.0f / fabsf(light_proj[1][1]);
    return fmaxf(width, height) / (float)resolution;
}

void depth_pass_state(const bias_settings_t *s) {
    if (s->offset_factor != 0.0f || s->offset_units != 0.0f) {
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(s->offset_factor, s->offset_units);
    } else {
        glDisable(GL_POLYGON_OFFSET_FILL);
    }
    if (s->cull_front) {
        glEnable(GL_CULL_FACE);
        glCullFace(GL_FRONT);
    } else {
        glDisable(GL_CULL_FACE);
    }
}
