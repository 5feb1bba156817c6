#include "shadelab/light.h"

#include <math.h>

void light_direction(float azimuth_deg, float elevation_deg, vec3 out) {
    float az = glm_rad(azimuth_deg), el = glm_rad(elevation_deg);
    out[0] = cosf(el) * sinf(az);
    out[1] = sinf(el);
    out[2] = cosf(el) * cosf(az);
}

void light_set_uniforms(const light_t *l, float spot_angle_deg, const vec3 eye, const shd_t *s) {
    shd_set_int(s, "u_light_type", (int)l->type);
    shd_set_vec3(s, "u_light_dir", l->direction);
    shd_set_vec3(s, "u_light_pos", l->position);
    vec3 axis;
    glm_vec3_sub((float *)l->target, (float *)l->position, axis);
    glm_vec3_normalize(axis);
    shd_set_vec3(s, "u_spot_axis", axis);
    shd_set_float(s, "u_spot_cos", cosf(glm_rad(0.5f * spot_angle_deg)));
    shd_set_vec3(s, "u_eye", eye);
}
