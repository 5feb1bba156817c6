/* Lab 09 — what the producer (produce.c) and the judge share: the layout
 * of the records between them and the test scene of the cube-face case. */
#ifndef LAB09_CASES_H
#define LAB09_CASES_H

#include "shadelab/scene.h"

/* The GLSL probe's modes (shaders/probe_reflect.frag): which function of
 * reflect.glsl each pixel evaluates on its two inputs a and b (vec4 each). */
enum {
    PROBE_MIRROR,         /* mirror_direction(v = a, n = b) */
    PROBE_MIRROR_BUILTIN, /* mirror_direction_builtin(v = a, n = b) */
    PROBE_WORLD_NORMAL,   /* world_normal(u_matrix, n = a) */
    PROBE_VIEW_VECTOR,    /* view_vector(eye = a, p = b) */
    PROBE_BOX,            /* box_project(p = a, r = b, u_box_min, u_box_max, u_probe) */
    PROBE_BOX_ORIENTED,   /* box_project_oriented(p = a, r = b, u_matrix, u_centre, u_half, u_probe) */
    PROBE_MODES
};
#define PROBE_INPUTS_MAX 2048

/* The mirror cases render into a float target at most this large. */
#define MIRROR_SIZE_MAX 512
/* The direction cube the mirror cases look up: radiance = d * 0.5 + 0.5
 * for the unit direction d through each texel centre, at this face size. */
#define DIRECTION_CUBE_SIZE 128

/* The cube-face case's scene: boxes around `cube_test_centre`, one on each
 * axis and a few small ones off the axes, so that a face turned or
 * mirrored shows. Seen without the sky, on the clear colour. */
typedef struct cube_test_box_t {
    float at[3], size[3], color[3];
} cube_test_box_t;
static const float cube_test_centre[3] = {0.5f, 1.0f, -0.25f};
static const cube_test_box_t cube_test_boxes[] = {
    {{2.5f, 0.0f, 0.0f}, {0.4f, 1.6f, 1.6f}, {0.9f, 0.2f, 0.2f}},
    {{-2.5f, 0.0f, 0.0f}, {0.4f, 1.6f, 1.6f}, {0.4f, 0.1f, 0.1f}},
    {{0.0f, 2.5f, 0.0f}, {1.6f, 0.4f, 1.6f}, {0.2f, 0.9f, 0.2f}},
    {{0.0f, -2.5f, 0.0f}, {1.6f, 0.4f, 1.6f}, {0.1f, 0.4f, 0.1f}},
    {{0.0f, 0.0f, 2.5f}, {1.6f, 1.6f, 0.4f}, {0.2f, 0.3f, 0.9f}},
    {{0.0f, 0.0f, -2.5f}, {1.6f, 1.6f, 0.4f}, {0.1f, 0.1f, 0.4f}},
    {{1.6f, 1.1f, -0.9f}, {0.5f, 0.5f, 0.5f}, {0.9f, 0.9f, 0.2f}},
    {{-1.2f, -1.5f, 1.3f}, {0.5f, 0.5f, 0.5f}, {0.2f, 0.9f, 0.9f}},
    {{0.7f, -0.9f, -1.8f}, {0.4f, 0.4f, 0.4f}, {0.9f, 0.2f, 0.9f}},
    {{-0.8f, 1.9f, 0.6f}, {0.4f, 0.4f, 0.4f}, {0.9f, 0.6f, 0.2f}},
};
#define CUBE_TEST_BOXES ((int)(sizeof cube_test_boxes / sizeof cube_test_boxes[0]))
#define CUBE_TEST_SIZE  48
/* Adds the boxes to `scene` (cpu_only or not, as it is set). */
static inline bool cube_test_scene(scene_t *scene) {
    for (int i = 0; i < CUBE_TEST_BOXES; i++) {
        const cube_test_box_t *b = &cube_test_boxes[i];
        mesh_cpu_t m;
        mat4 t;
        mesh_box(&m, &(mesh_box_desc_t){.size = {b->size[0], b->size[1], b->size[2]}});
        glm_translate_make(
            t, (vec3){cube_test_centre[0] + b->at[0], cube_test_centre[1] + b->at[1], cube_test_centre[2] + b->at[2]});
        if (!scene_add(scene, "box", &m, t, b->color, false)) return false;
    }
    return true;
}

/* The clear colour a cube face shows where nothing was drawn (lab.c). */
static const float cube_test_clear[3] = {0.02f, 0.02f, 0.03f};

#endif
