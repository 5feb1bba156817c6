/* Lab 07 — the meshes and lights both halves of the tests use (cases.h). */
#include "cases.h"

#include <stdio.h>

const char *const mesh_names[MESHES] = {"box", "torus", "bunny"};

const vol_light_t lights[LIGHTS] = {
    {false, {2.3f, 3.1f, 1.7f}},
    {false, {-1.9f, 0.4f, -2.6f}},
    {true, {0.36f, 0.80f, 0.48f}},
};

bool make_mesh(int which, const char *root, mesh_cpu_t *m) {
    char bunny[1024];
    snprintf(bunny, sizeof bunny, "%s/assets/bunny.gltf", root);
    bool ok = which == MESH_BOX     ? mesh_box(m, &(mesh_box_desc_t){.size = {1.0f, 0.6f, 1.4f}})
              : which == MESH_TORUS ? mesh_torus(m, &(mesh_torus_desc_t){.ring_segments = 24, .tube_segments = 10})
                                    : mesh_load_gltf(m, bunny);
    if (!ok) return false;
    mat4 t;
    glm_translate_make(t, (vec3){0.3f, 0.2f, -0.1f});
    glm_rotate(t, 0.4f, (vec3){0.3f, 1.0f, 0.2f});
    mesh_transform(m, t);
    return mesh_weld(m, 1e-5f);
}
