/* light — the lights of the shadow labs and the uniforms of the shared light
 * model (common/shaders/lighting.glsl). */
#ifndef SHADELAB_LIGHT_H
#define SHADELAB_LIGHT_H

#include <cglm/cglm.h>

#include "shadelab/shd.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum light_type_t { LIGHT_DIRECTIONAL = 0, LIGHT_SPOT = 1, LIGHT_POINT = 2 } light_type_t;

typedef struct light_t {
    light_type_t type;
    vec3 direction; /* DIRECTIONAL: unit vector from the scene towards the light */
    vec3 position;  /* SPOT, POINT: where the light is */
    vec3 target;    /* SPOT: the point it is aimed at (the spot's axis) */
} light_t;

/* Unit vector towards a light at a compass angle (0 = +z, 90 = +x) and an
 * elevation above the horizon, both in degrees. */
void light_direction(float azimuth_deg, float elevation_deg, vec3 out);

/* Sets u_light_type, u_light_dir, u_light_pos, u_spot_axis, u_spot_cos and
 * u_eye for lighting.glsl. spot_angle_deg: the spot's full cone angle. */
void light_set_uniforms(const light_t *light, float spot_angle_deg, const vec3 eye, const shd_t *shd);

#ifdef __cplusplus
}
#endif
#endif
