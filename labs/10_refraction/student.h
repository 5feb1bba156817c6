/* Lab 10 — Refraction: what you implement in C (student.c).
 *
 * The same rules as your GLSL (shaders/refract.glsl), in C: the lab's
 * ray-traced reference, the paths of the vectors view and the Fresnel plot
 * run on these. README: "What you implement". All directions are unit
 * vectors in world space; a direction of travel points where the light goes
 * (the eye's ray: from the eye into the scene). */
#ifndef LAB10_STUDENT_H
#define LAB10_STUDENT_H

#include <stdbool.h>

#include <cglm/cglm.h>

/* The `fresnel` parameter's items: how cross_surface() weighs reflection. */
enum { FRESNEL_EXACT, FRESNEL_SCHLICK, FRESNEL_OFF };

/* Snell's law in the convention of GLSL's refract(I, N, eta): i the
 * incident direction of travel, n the unit normal on i's side of the
 * surface (n . i <= 0), eta = n1 / n2 (the index i travels in over the one
 * beyond). Writes the unit refracted direction to t and returns true; past
 * the critical angle (total internal reflection) writes the zero vector and
 * returns false. Written out from Snell's law, not copied from a formula
 * sheet (README, Snell's law). */
bool refract_dir(const vec3 i, const vec3 n, float eta, vec3 t);

/* The Fresnel reflectance of a smooth dielectric interface for unpolarised
 * light: cos_i the cosine of the angle of incidence (0..1, measured on the
 * incident side, of index n1; n2 beyond). Returns R = (R_s + R_p) / 2 and
 * writes R_s and R_p where the pointers are not NULL; all three are 1 past
 * the critical angle. */
float fresnel_exact(float cos_i, float n1, float n2, float *r_s, float *r_p);

/* Schlick's approximation of the same R, with the README's rule for
 * leaving a denser medium (n1 > n2); 1 past the critical angle. */
float fresnel_schlick(float cos_i, float n1, float n2);

/* What happens where a ray meets the surface of a glass object of index
 * `ior` standing in air (index 1). */
typedef struct crossing_t {
    vec3 reflected;      /* the mirror direction about the surface (unit) */
    vec3 refracted;      /* the refracted direction (unit); zero at total internal reflection */
    float reflectance;   /* R: the share of the light reflected */
    float transmittance; /* T: the share refracted; R + T = 1 */
    bool entering;       /* the ray goes from the air into the glass */
    bool tir;            /* total internal reflection (then R = 1, T = 0) */
} crossing_t;

/* The crossing of a ray travelling along i at a surface whose unit normal n
 * points OUT of the glass (as the mesh's normals do): entering when
 * n . i < 0, leaving when n . i > 0 (README, Entering and leaving). R by the
 * `fresnel` mode: FRESNEL_EXACT, FRESNEL_SCHLICK, or FRESNEL_OFF (R = 0,
 * T = 1, except R = 1, T = 0 at total internal reflection). */
void cross_surface(const vec3 i, const vec3 n, float ior, int fresnel, crossing_t *out);

/* The indices for red, green and blue of a glass of index n_d (at the
 * yellow d line) and Abbe number V (README, Dispersion). */
void dispersion_indices(float n_d, float abbe, vec3 rgb);

#endif
