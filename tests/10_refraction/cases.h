/* Lab 10 — what the producer (produce.c) and the judge share: the layout
 * of the records between them. */
#ifndef LAB10_CASES_H
#define LAB10_CASES_H

/* The GLSL probe's modes (shaders/probe_refract.frag): which function of
 * refract.glsl each pixel evaluates on its two inputs a and b (vec4 each). */
enum {
    PROBE_REFRACT,         /* refract_dir(i = a.xyz, n = b.xyz, eta = a.w): (t, 0) */
    PROBE_FRESNEL,         /* (fresnel_exact(a.x, a.y, a.z), fresnel_schlick(a.x, a.y, a.z), 0, 0) */
    PROBE_CROSS_REFRACTED, /* cross_surface(i = a.xyz, n = b.xyz, ior = a.w, fresnel = b.w): (refracted, R) */
    PROBE_CROSS_REFLECTED, /* the same: (reflected, T) */
    PROBE_CROSS_FLAGS,     /* the same: (entering, tir, 0, 0) as 0 / 1 */
    PROBE_MODES
};
#define PROBE_INPUTS_MAX 2048

/* A crossing as the "cross" case sends it: crossing_t's fields as floats. */
typedef struct cross_record_t {
    float reflected[3], refracted[3], reflectance, transmittance, entering, tir;
} cross_record_t;

/* The glass cases render into a float target at most this large, looking
 * up one of these cubes at mip level 0. */
#define GLASS_SIZE_MAX 512
enum { CUBE_DIRECTION, CUBE_WHITE };
/* The direction cube: radiance d * 0.5 + 0.5 (env_direction_cube), at this face size. */
#define DIRECTION_CUBE_SIZE 256

#endif
