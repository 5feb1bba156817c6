/* Procedural meshes: winding agrees with the normals (outward), bounds, and
 * closedness where a shape is closed. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <criterion/criterion.h>

#include "shadelab/log.h"
#include "shadelab/mesh.h"
#include "shadelab/scene.h"

/* Every triangle's geometric normal (counter-clockwise) points the way its
 * vertex normals do, and for closed shapes away from the centre. */
static void check_winding(const mesh_cpu_t *m, const char *what, bool outward_from_origin) {
    int bad = 0, out_bad = 0;
    for (int t = 0; t < m->index_count; t += 3) {
        const float *a = m->positions[m->indices[t]], *b = m->positions[m->indices[t + 1]],
                    *c = m->positions[m->indices[t + 2]];
        vec3 e1, e2, n, vn = {0}, centroid = {0};
        glm_vec3_sub((float *)b, (float *)a, e1);
        glm_vec3_sub((float *)c, (float *)a, e2);
        glm_vec3_cross(e1, e2, n);
        if (glm_vec3_norm(n) < 1e-9f) continue; /* degenerate (poles) */
        for (int k = 0; k < 3; k++) {
            glm_vec3_add(vn, m->normals[m->indices[t + k]], vn);
            glm_vec3_add(centroid, m->positions[m->indices[t + k]], centroid);
        }
        if (glm_vec3_dot(n, vn) <= 0.0f) bad++;
        if (outward_from_origin && glm_vec3_dot(n, centroid) <= 0.0f) out_bad++;
    }
    cr_expect_eq(bad, 0, "%s: %d triangles are wound against their vertex normals", what, bad);
    cr_expect_eq(out_bad, 0, "%s: %d triangles face inward", what, out_bad);
}

static void check_unit_normals(const mesh_cpu_t *m, const char *what) {
    for (int i = 0; i < m->vertex_count; i++)
        cr_assert_float_eq(glm_vec3_norm(m->normals[i]), 1.0f, 1e-4f, "%s: normal %d is not unit length", what, i);
}

static void check_bounds(const mesh_cpu_t *m, vec3 lo, vec3 hi, const char *what) {
    mesh_bounds_t b = mesh_bounds(m);
    for (int k = 0; k < 3; k++) {
        cr_expect_float_eq(b.min[k], lo[k], 1e-4f, "%s: min[%d] = %f, expected %f", what, k, b.min[k], lo[k]);
        cr_expect_float_eq(b.max[k], hi[k], 1e-4f, "%s: max[%d] = %f, expected %f", what, k, b.max[k], hi[k]);
    }
}

Test(mesh, plane) {
    mesh_cpu_t m;
    cr_assert(mesh_plane(&m, &(mesh_plane_desc_t){.size = {4, 2}, .segments = 3}));
    cr_expect_eq(m.vertex_count, 16);
    cr_expect_eq(m.index_count, 54);
    check_winding(&m, "plane", false);
    for (int t = 0; t < m.index_count; t += 3) {
        vec3 e1, e2, n;
        glm_vec3_sub(m.positions[m.indices[t + 1]], m.positions[m.indices[t]], e1);
        glm_vec3_sub(m.positions[m.indices[t + 2]], m.positions[m.indices[t]], e2);
        glm_vec3_cross(e1, e2, n);
        cr_assert(n[1] > 0.0f, "plane triangles must face +y");
    }
    check_bounds(&m, (vec3){-2, 0, -1}, (vec3){2, 0, 1}, "plane");
    mesh_free(&m);
}

Test(mesh, defaults_when_zero) {
    mesh_cpu_t m;
    cr_assert(mesh_box(&m, NULL));
    check_bounds(&m, (vec3){-0.5f, -0.5f, -0.5f}, (vec3){0.5f, 0.5f, 0.5f}, "default box");
    mesh_free(&m);
    cr_assert(mesh_sphere(&m, &(mesh_sphere_desc_t){0}));
    check_bounds(&m, (vec3){-0.5f, -0.5f, -0.5f}, (vec3){0.5f, 0.5f, 0.5f}, "default sphere");
    mesh_free(&m);
}

Test(mesh, box) {
    mesh_cpu_t m;
    cr_assert(mesh_box(&m, &(mesh_box_desc_t){.size = {1, 2, 3}}));
    cr_expect_eq(m.index_count, 36);
    check_winding(&m, "box", true);
    check_unit_normals(&m, "box");
    check_bounds(&m, (vec3){-0.5f, -1, -1.5f}, (vec3){0.5f, 1, 1.5f}, "box");
    mesh_free(&m);
}

Test(mesh, sphere) {
    mesh_cpu_t m;
    cr_assert(mesh_sphere(&m, &(mesh_sphere_desc_t){.radius = 2, .slices = 24, .stacks = 12}));
    check_winding(&m, "sphere", true);
    check_unit_normals(&m, "sphere");
    for (int i = 0; i < m.vertex_count; i++) {
        cr_assert_float_eq(glm_vec3_norm(m.positions[i]), 2.0f, 1e-4f);
        vec3 n;
        glm_vec3_normalize_to(m.positions[i], n);
        cr_assert(glm_vec3_dot(n, m.normals[i]) > 0.999f, "sphere normals are radial");
    }
    check_bounds(&m, (vec3){-2, -2, -2}, (vec3){2, 2, 2}, "sphere");
    mesh_free(&m);
}

Test(mesh, torus) {
    mesh_cpu_t m;
    cr_assert(mesh_torus(&m, &(mesh_torus_desc_t){.ring_radius = 1, .tube_radius = 0.25f}));
    check_winding(&m, "torus", false);
    check_unit_normals(&m, "torus");
    check_bounds(&m, (vec3){-1.25f, -0.25f, -1.25f}, (vec3){1.25f, 0.25f, 1.25f}, "torus");
    mesh_free(&m);
}

Test(mesh, cylinder) {
    mesh_cpu_t m;
    cr_assert(mesh_cylinder(&m, &(mesh_cylinder_desc_t){.radius = 0.5f, .height = 2, .slices = 16}));
    check_winding(&m, "cylinder", true);
    check_unit_normals(&m, "cylinder");
    check_bounds(&m, (vec3){-0.5f, -1, -0.5f}, (vec3){0.5f, 1, 0.5f}, "cylinder");
    mesh_free(&m);
}

/* Closed: every undirected edge is used by exactly two triangles, once in
 * each direction (consistent orientation). */
static void check_closed(const mesh_cpu_t *m, const char *what) {
    int n = m->index_count;
    for (int i = 0; i < n; i++) {
        uint32_t a = m->indices[i], b = m->indices[i / 3 * 3 + (i + 1) % 3];
        int forward = 0, backward = 0;
        for (int j = 0; j < n; j++) {
            uint32_t c = m->indices[j], d = m->indices[j / 3 * 3 + (j + 1) % 3];
            forward += c == a && d == b;
            backward += c == b && d == a;
        }
        cr_assert(forward == 1 && backward == 1, "%s: edge %u-%u: %d forward, %d backward uses", what, a, b, forward,
                  backward);
    }
}

Test(mesh, welded_box_is_closed) {
    mesh_cpu_t m;
    cr_assert(mesh_box(&m, &(mesh_box_desc_t){.welded = true}));
    cr_expect_eq(m.vertex_count, 8);
    check_closed(&m, "welded box");
    mesh_free(&m);
}

/* The grid shapes duplicate their seams; welding closes them, and drops
 * the triangles that collapse at a sphere's poles. */
Test(mesh, weld_closes_grid_shapes) {
    mesh_cpu_t m;
    cr_assert(mesh_torus(&m, &(mesh_torus_desc_t){.ring_segments = 24, .tube_segments = 12}));
    cr_assert(mesh_weld(&m, 1e-5f));
    cr_expect_eq(m.vertex_count, 24 * 12, "a welded torus has one vertex per grid cell");
    check_closed(&m, "welded torus");
    check_winding(&m, "welded torus", false);
    mesh_free(&m);
    cr_assert(mesh_sphere(&m, &(mesh_sphere_desc_t){.slices = 16, .stacks = 8}));
    cr_assert(mesh_weld(&m, 1e-5f));
    cr_expect_eq(m.vertex_count, 16 * 7 + 2);
    cr_expect_eq(m.index_count, 3 * (2 * 16 * 8 - 2 * 16), "the pole triangles that collapse are dropped");
    check_closed(&m, "welded sphere");
    check_winding(&m, "welded sphere", true);
    mesh_free(&m);
}

Test(mesh, torus_knot) {
    mesh_cpu_t m;
    cr_assert(mesh_torus_knot(&m, &(mesh_torus_knot_desc_t){.segments = 96, .tube_segments = 8}));
    check_winding(&m, "torus knot", false);
    check_unit_normals(&m, "torus knot");
    mesh_bounds_t b = mesh_bounds(&m);
    cr_expect(b.max[0] <= 0.5f + 0.08f + 1e-4f && b.max[0] > 0.4f, "the knot reaches radius + tube (%g)", b.max[0]);
    cr_assert(mesh_weld(&m, 1e-5f));
    cr_expect_eq(m.vertex_count, 96 * 8, "the knot's seam closes");
    check_closed(&m, "welded torus knot");
    mesh_free(&m);
}

Test(mesh, transform_and_append) {
    mesh_cpu_t a, b;
    cr_assert(mesh_box(&a, NULL));
    cr_assert(mesh_box(&b, NULL));
    mat4 t;
    glm_translate_make(t, (vec3){3, 0, 0});
    glm_scale(t, (vec3){2, 1, 1});
    mesh_transform(&b, t);
    check_unit_normals(&b, "transformed box");
    cr_assert(mesh_append(&a, &b));
    cr_expect_eq(a.vertex_count, 48);
    cr_expect_eq(a.indices[36], 24u, "appended indices are offset");
    check_bounds(&a, (vec3){-0.5f, -0.5f, -0.5f}, (vec3){4, 0.5f, 0.5f}, "appended");
    mesh_free(&a);
    mesh_free(&b);
}

Test(mesh, bad_alloc_is_refused) {
    mesh_cpu_t m;
    cr_expect(!mesh_alloc(&m, 0, 3));
    cr_expect(!mesh_alloc(&m, 3, 4));
    mesh_free(&m); /* zeroed: a no-op */
}

Test(mesh, flip_turns_a_box_into_a_room) {
    mesh_cpu_t m;
    cr_assert(mesh_box(&m, &(mesh_box_desc_t){.size = {2, 2, 2}}));
    mesh_flip(&m);
    check_winding(&m, "flipped box", false);
    for (int t = 0; t < m.index_count; t += 3) {
        vec3 e1, e2, n, centroid = {0};
        glm_vec3_sub(m.positions[m.indices[t + 1]], m.positions[m.indices[t]], e1);
        glm_vec3_sub(m.positions[m.indices[t + 2]], m.positions[m.indices[t]], e2);
        glm_vec3_cross(e1, e2, n);
        for (int k = 0; k < 3; k++) glm_vec3_add(centroid, m.positions[m.indices[t + k]], centroid);
        cr_assert(glm_vec3_dot(n, centroid) < 0.0f, "a room's faces point inwards");
    }
    mesh_free(&m);
}

/* A mesh with a non-finite vertex is refused by the scene (with its name),
 * and the scene's bounds stay those of the other objects. */
Test(mesh, scene_refuses_non_finite_vertices) {
    scene_t scene = {.cpu_only = true};
    mesh_cpu_t m;
    mat4 t;
    glm_mat4_identity(t);
    mesh_box(&m, &(mesh_box_desc_t){.size = {1.0f, 1.0f, 1.0f}});
    cr_assert(scene_add(&scene, "box", &m, t, (vec3){1, 1, 1}, true));
    mesh_box(&m, &(mesh_box_desc_t){.size = {1.0f, 1.0f, 1.0f}});
    m.positions[3][1] = INFINITY;
    log_set_quiet(true);
    cr_expect(scene_add(&scene, "broken model", &m, t, (vec3){1, 1, 1}, true) == NULL);
    cr_expect(strstr(log_last_error(), "broken model") && strstr(log_last_error(), "not finite"), "%s",
              log_last_error());
    mesh_bounds_t b = scene_bounds(&scene, true);
    cr_expect(scene.count == 1 && fabsf(b.max[1] - 0.5f) < 1e-6f && fabsf(b.min[1] + 0.5f) < 1e-6f, "bounds (%g .. %g)",
              b.min[1], b.max[1]);
    /* A model matrix that sends a point to infinity does not take the bounds either. */
    mesh_box(&m, &(mesh_box_desc_t){.size = {1.0f, 1.0f, 1.0f}});
    mat4 huge;
    glm_scale_make(huge, (vec3){1.0f, 1e38f, 1.0f});
    glm_translate(huge, (vec3){0.0f, 10.0f, 0.0f});
    cr_assert(scene_add(&scene, "far", &m, huge, (vec3){1, 1, 1}, true));
    b = scene_bounds(&scene, true);
    cr_expect(isfinite(b.max[1]) && isfinite(b.min[1]), "bounds (%g .. %g)", b.min[1], b.max[1]);
    scene_destroy(&scene);
}

/* scene_set_mesh replaces an object's mesh and keeps the others. */
Test(mesh, scene_replaces_a_mesh) {
    scene_t scene = {.cpu_only = true};
    mesh_cpu_t m;
    mat4 t;
    glm_mat4_identity(t);
    mesh_box(&m, &(mesh_box_desc_t){.size = {1.0f, 1.0f, 1.0f}});
    cr_assert(scene_add(&scene, "box", &m, t, (vec3){1, 1, 1}, true));
    mesh_sphere(&m, &(mesh_sphere_desc_t){.radius = 2.0f, .slices = 8, .stacks = 4});
    int vertices = m.vertex_count;
    cr_assert(scene_set_mesh(&scene, &scene.objects[0], &m));
    cr_expect(m.positions == NULL && m.vertex_count == 0, "the mesh passed in is taken over");
    cr_expect(scene.count == 1 && scene.objects[0].mesh.vertex_count == vertices);
    mesh_bounds_t b = scene_bounds(&scene, true);
    cr_expect(fabsf(b.max[1] - 2.0f) < 1e-5f, "the new mesh's bounds (top %g)", b.max[1]);
    /* A mesh scene_add would refuse is refused here too, the old one kept. */
    mesh_box(&m, &(mesh_box_desc_t){.size = {1.0f, 1.0f, 1.0f}});
    m.normals[2][0] = NAN;
    log_set_quiet(true);
    cr_expect(!scene_set_mesh(&scene, &scene.objects[0], &m));
    cr_expect(strstr(log_last_error(), "not finite"), "%s", log_last_error());
    cr_expect(scene.objects[0].mesh.vertex_count == vertices);
    scene_destroy(&scene);
}

/* mesh_fit_centred: the box's centre at the origin, its largest side the size asked for. */
Test(mesh, fit_centred) {
    mesh_cpu_t m;
    mesh_box(&m, &(mesh_box_desc_t){.size = {4.0f, 1.0f, 2.0f}});
    mat4 t;
    glm_translate_make(t, (vec3){3.0f, -2.0f, 5.0f});
    mesh_transform(&m, t);
    mesh_fit_centred(&m, 1.0f);
    mesh_bounds_t b = mesh_bounds(&m);
    for (int k = 0; k < 3; k++) cr_expect(fabsf(b.min[k] + b.max[k]) < 1e-5f, "axis %d not centred", k);
    cr_expect(fabsf(b.max[0] - b.min[0] - 1.0f) < 1e-5f && fabsf(b.max[1] - b.min[1] - 0.25f) < 1e-5f,
              "extent %g x %g: the largest side 1, the others in proportion", b.max[0] - b.min[0], b.max[1] - b.min[1]);
    mesh_free(&m);
}
