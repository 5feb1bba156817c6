/* Lab 11 — what the producer (produce.c) and the judge share: the layout
 * of the records between them. */
#ifndef LAB11_CASES_H
#define LAB11_CASES_H

/* The GLSL probe's modes (shaders/probe_irradiance.frag): which function of
 * irradiance.glsl each pixel evaluates on its input a (vec4). */
enum {
    PROBE_SH9,          /* irradiance_sh9(u_sh, a.xyz): (E, 0) */
    PROBE_GLOSSY_LEVEL, /* (glossy_level(a.x), 0, 0, 0) */
    PROBE_MODES
};
#define PROBE_INPUTS_MAX 2048

/* A texel as the C cases send and take it: direction, radiance x solid angle. */
typedef struct texel_record_t {
    float d[3], l[3];
} texel_record_t;
#define TEXELS_MAX  (6 * 64 * 64)
#define QUERIES_MAX 4096

/* The render case draws into a float target at most this large; the cubes
 * it may look up instead of the lab's maps. */
#define RENDER_SIZE_MAX 512
enum {
    CUBE_LAB,       /* the lab's own (made from the environment by your code) */
    CUBE_DIRECTION, /* radiance d * 0.5 + 0.5 (env_direction_cube), every level */
    CUBE_LEVELS     /* a chain whose level k is the constant k / 5 in every channel */
};
#define DIRECTION_CUBE_SIZE 128

/* The pipeline case's sizes at most (texels per side). */
#define PIPELINE_MAX 64

#endif
