/* Lab 10 — Refraction: your C code. README: "What you implement". */
#include "student.h"

#include <math.h>

bool refract_dir(const vec3 i, const vec3 n, float eta, vec3 t) {
    /* TODO(lab): Snell's law, split into the parts along n and across it
     * (README, Snell's law). For now the ray goes straight on. */
    (void)n, (void)eta;
    glm_vec3_copy((float *)i, t);
    return true;
}

float fresnel_exact(float cos_i, float n1, float n2, float *r_s, float *r_p) {
    /* TODO(lab): the Fresnel equations for s and p (README, Fresnel). For
     * now nothing is reflected. */
    (void)cos_i, (void)n1, (void)n2;
    if (r_s) *r_s = 0.0f;
    if (r_p) *r_p = 0.0f;
    return 0.0f;
}

float fresnel_schlick(float cos_i, float n1, float n2) {
    /* TODO(lab): Schlick's approximation, and which cosine it takes. */
    (void)cos_i, (void)n1, (void)n2;
    return 0.0f;
}

void cross_surface(const vec3 i, const vec3 n, float ior, int fresnel, crossing_t *out) {
    /* TODO(lab): entering or leaving (the sign of n . i), the normal and
     * eta that refract_dir() needs for each, the mirror direction, R and T
     * by the mode. For now: glass that is not there. */
    (void)n, (void)ior, (void)fresnel;
    glm_vec3_copy((float *)i, out->refracted);
    glm_vec3_copy((float *)i, out->reflected);
    out->reflectance = 0.0f;
    out->transmittance = 1.0f;
    out->entering = true;
    out->tir = false;
}

void dispersion_indices(float n_d, float abbe, vec3 rgb) {
    /* TODO(lab): the spread n_F - n_C from the Abbe number, over red, green
     * and blue (README, Dispersion). For now one index for all. */
    (void)abbe;
    glm_vec3_fill(rgb, n_d);
}
