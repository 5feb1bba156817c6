#include "shadelab/cam.h"

#include <math.h>

static float clampf(float v, float lo, float hi) { return v < lo ? lo : v > hi ? hi : v; }

void cam_from_preset(cam_t *c, const cam_preset_t *p) {
    glm_vec3_copy((float *)p->target, c->target);
    c->yaw = p->yaw;
    c->pitch = clampf(p->pitch, -89.0f, 89.0f);
    c->distance = p->distance > 0.0f ? p->distance : 5.0f;
    c->fov_y = p->fov_y;
}

void cam_eye(const cam_t *c, vec3 eye) {
    float yaw = glm_rad(c->yaw), pitch = glm_rad(c->pitch);
    vec3 dir = {cosf(pitch) * sinf(yaw), sinf(pitch), cosf(pitch) * cosf(yaw)};
    glm_vec3_scale(dir, c->distance, dir);
    glm_vec3_add((float *)c->target, dir, eye);
}

void cam_view(const cam_t *c, mat4 view) {
    vec3 eye;
    cam_eye(c, eye);
    glm_lookat(eye, (float *)c->target, (vec3){0.0f, 1.0f, 0.0f}, view);
}

void cam_proj(const cam_t *c, float aspect, mat4 proj) {
    float fov = c->fov_y > 0.0f ? c->fov_y : 45.0f;
    float n = c->znear > 0.0f ? c->znear : 0.1f, f = c->zfar > 0.0f ? c->zfar : 100.0f;
    glm_perspective(glm_rad(fov), aspect, n, f, proj);
}

void cam_orbit(cam_t *c, float dyaw, float dpitch) {
    c->yaw = fmodf(c->yaw + dyaw, 360.0f);
    c->pitch = clampf(c->pitch + dpitch, -89.0f, 89.0f);
}

void cam_zoom(cam_t *c, float factor) {
    if (factor > 0.0f) c->distance = clampf(c->distance * factor, 0.05f, 1000.0f);
}
