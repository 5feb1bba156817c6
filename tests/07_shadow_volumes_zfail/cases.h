/* Lab 07 — what the producer (produce.c) and the judges share: the test
 * meshes and lights, and the layout of the records between them. */
#ifndef LAB07_CASES_H
#define LAB07_CASES_H

#include <stdbool.h>

#include "shadelab/volume.h"

enum { MESH_BOX, MESH_TORUS, MESH_BUNNY, MESHES };
extern const char *const mesh_names[MESHES];

/* A test mesh, welded, placed off the axes; the bunny from root/assets. */
bool make_mesh(int which, const char *root, mesh_cpu_t *m);

#define LIGHTS 3
extern const vol_light_t lights[LIGHTS];

/* One needs_zfail() call ("needs_zfail"): its arguments and its answer. */
typedef struct zfail_case_t {
    mesh_bounds_t bounds;
    vol_light_t light;
    vec3 eye, near[4];
    int answer;
} zfail_case_t;

#endif
