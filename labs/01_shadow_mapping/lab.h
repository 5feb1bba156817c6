/* Lab 01 — what lab.c exposes to its graded tests (not student code). */
#ifndef LAB01_LAB_H
#define LAB01_LAB_H

#include "shadelab/app.h"
#include "student.h"

/* The light the parameters describe (type, direction or position/target). */
void lab01_light(const par_set_t *params, light_t *out);

/* The light camera used for the last frame (from the student's light_matrices). */
void lab01_light_camera(mat4 view, mat4 proj);

/* Builds the lab's scene into `scene` (set scene->cpu_only for tests that
 * need no GL context); `model` is an optional glTF path (--model). */
bool lab01_build_scene(scene_t *scene, const char *model);

/* The world-space box the light's matrices must enclose. */
mesh_bounds_t lab01_bounds(const scene_t *scene);

#endif
