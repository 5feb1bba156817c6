/* Lab 08 — the world (world.c): what the graded tests' judges may use. */
#ifndef LAB08_WORLD_H
#define LAB08_WORLD_H

#include "shadelab/app.h"
#include "shadelab/env.h"

/* The items of the `convert` parameter: who builds the cube map. */
enum { CONVERT_CPU, CONVERT_GPU };

/* The face size the `face_size` parameter asks for (64 .. 512). */
int lab08_face_size(const app_t *app);

/* The environment the lab shows: the --env file (in the layout
 * --env-layout names or its shape says) or the shipped map the `env`
 * parameter picks, read and checked (env_load), halved to what GL takes.
 * False, with the message logged, when it cannot be used. Needs a GL
 * context. */
bool lab08_load_env(const app_t *app, env_image_t *env);

#endif
