/* cam — an orbit camera and named presets.
 *
 * The eye sits at `distance` from `target`, at `yaw` degrees around +y
 * (0 = on the +z side looking towards -z) and `pitch` degrees above the
 * horizon. Matrices follow GLM/cglm: right-handed view, GL clip space. */
#ifndef SHADELAB_CAM_H
#define SHADELAB_CAM_H

#include <cglm/cglm.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct cam_t {
    vec3 target;
    float yaw, pitch;  /* degrees; pitch is kept within (-89, 89) */
    float distance;    /* > 0 */
    float fov_y;       /* vertical field of view in degrees; 0 = 45 */
    float znear, zfar; /* 0 = 0.1 and 100 */
} cam_t;

/* A named camera the grader and the README pictures use. */
typedef struct cam_preset_t {
    const char *name;
    const char *help;
    vec3 target;
    float yaw, pitch, distance, fov_y;
} cam_preset_t;

void cam_from_preset(cam_t *cam, const cam_preset_t *preset);
void cam_eye(const cam_t *cam, vec3 eye);
void cam_view(const cam_t *cam, mat4 view);
void cam_proj(const cam_t *cam, float aspect, mat4 proj);
/* Mouse orbiting: degrees of yaw and pitch to add. */
void cam_orbit(cam_t *cam, float dyaw, float dpitch);
/* Multiplies the distance (scroll zoom); factor > 0. */
void cam_zoom(cam_t *cam, float factor);

#ifdef __cplusplus
}
#endif
#endif
