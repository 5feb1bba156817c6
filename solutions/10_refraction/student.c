/* Lab 10 — Refraction: the reference solution's C code. */
#include "student.h"

#include <math.h>

bool refract_dir(const vec3 i, const vec3 n, float eta, vec3 t) {
    /* The tangential part of the direction scales by eta (Snell: sin t =
     * eta sin i); the normal part is what keeps t a unit vector. */
    float c = -glm_vec3_dot((float *)i, (float *)n); /* cos of the incidence angle */
    float sin2_t = eta * eta * (1.0f - c * c);
    if (sin2_t > 1.0f) {
        glm_vec3_zero(t);
        return false;
    }
    float cos_t = sqrtf(1.0f - sin2_t);
    for (int k = 0; k < 3; k++) t[k] = eta * i[k] + (eta * c - cos_t) * n[k];
    glm_vec3_normalize(t);
    return true;
}

/* cos of the transmitted angle, or -1 past the critical angle. */
static float cos_transmitted(float cos_i, float n1, float n2) {
    float s = n1 / n2, sin2_t = s * s * (1.0f - cos_i * cos_i);
    return sin2_t > 1.0f ? -1.0f : sqrtf(1.0f - sin2_t);
}

float fresnel_exact(float cos_i, float n1, float n2, float *r_s, float *r_p) {
    float ct = cos_transmitted(cos_i, n1, n2), rs = 1.0f, rp = 1.0f;
    if (ct >= 0.0f) {
        float s = (n1 * cos_i - n2 * ct) / (n1 * cos_i + n2 * ct);
        float p = (n1 * ct - n2 * cos_i) / (n1 * ct + n2 * cos_i);
        rs = s * s, rp = p * p;
    }
    if (r_s) *r_s = rs;
    if (r_p) *r_p = rp;
    return 0.5f * (rs + rp);
}

float fresnel_schlick(float cos_i, float n1, float n2) {
    float c = cos_i;
    if (n1 > n2) { /* the angle on the less dense side */
        c = cos_transmitted(cos_i, n1, n2);
        if (c < 0.0f) return 1.0f;
    }
    float r0 = (n1 - n2) / (n1 + n2);
    r0 *= r0;
    return r0 + (1.0f - r0) * powf(1.0f - c, 5.0f);
}

void cross_surface(const vec3 i, const vec3 n, float ior, int fresnel, crossing_t *out) {
    float d = glm_vec3_dot((float *)i, (float *)n);
    out->entering = d < 0.0f;
    /* The normal on the incident side, and the indices on either side. */
    vec3 facing;
    glm_vec3_scale((float *)n, out->entering ? 1.0f : -1.0f, facing);
    float n1 = out->entering ? 1.0f : ior, n2 = out->entering ? ior : 1.0f, cos_i = fabsf(d);
    for (int k = 0; k < 3; k++) out->reflected[k] = i[k] + 2.0f * cos_i * facing[k];
    glm_vec3_normalize(out->reflected);
    out->tir = !refract_dir(i, facing, n1 / n2, out->refracted);
    float r = out->tir ? 1.0f
              : fresnel == FRESNEL_EXACT   ? fresnel_exact(cos_i, n1, n2, NULL, NULL)
              : fresnel == FRESNEL_SCHLICK ? fresnel_schlick(cos_i, n1, n2)
                                           : 0.0f;
    out->reflectance = r;
    out->transmittance = 1.0f - r;
}

void dispersion_indices(float n_d, float abbe, vec3 rgb) {
    /* V = (n_d - 1) / (n_F - n_C): the blue F line and the red C line lie
     * that far apart, green at n_d between them. */
    float spread = (n_d - 1.0f) / abbe;
    rgb[0] = n_d - 0.5f * spread;
    rgb[1] = n_d;
    rgb[2] = n_d + 0.5f * spread;
}
