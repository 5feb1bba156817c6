/* Lab 08 — what the producer (produce.c) and the judge share: the layout
 * of the records between them. */
#ifndef LAB08_CASES_H
#define LAB08_CASES_H

/* The most inputs of one "functions" request. */
#define FUNCTION_INPUTS_MAX 16384

/* The GLSL probe's modes (tests/08_environment_maps/shaders/probe_env.frag):
 * which function of env_map.glsl each pixel evaluates on its input. */
enum {
    PROBE_DIR_TO_LATLONG, /* xyz -> (u, v) */
    PROBE_LATLONG_TO_DIR, /* (u, v) -> xyz */
    PROBE_DIR_TO_BALL,    /* xyz -> (u, v) */
    PROBE_BALL_TO_DIR,    /* (u, v) -> xyz, 0 outside the disc */
    PROBE_CUBE_FACE,      /* xyz -> (s, t, face) */
    PROBE_CUBE_DIR,       /* (s, t, face) -> xyz */
    PROBE_MODES
};

/* The largest face of the conversion cases, and the widest lat-long input. */
#define CONVERT_FACE_MAX    128
#define CONVERT_LATLONG_MAX 1024

#endif
