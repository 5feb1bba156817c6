/* test_gltf — mesh_load_gltf: the cube in data/ (.gltf with an embedded
 * buffer, and the same as .glb), transforms and computed normals on small
 * models written on the fly, and failures that must name the file. */
#define _XOPEN_SOURCE 700 /* mkdtemp, nftw */

#include <criterion/criterion.h>

#include <ftw.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "shadelab/log.h"
#include "tmpdir.h"
#include "shadelab/mesh.h"

#ifndef SHADELAB_TEST_DATA_DIR
#error "define SHADELAB_TEST_DATA_DIR as the path of tests/framework/data"
#endif

static void setup(void) {
    tmpdir_create("shadelab_test_gltf");
    log_set_quiet(true);
    log_clear_error();
}

static void teardown(void) { tmpdir_remove(); }

TestSuite(gltf, .init = setup, .fini = teardown);

static void write_text(const char *path, const char *text) {
    FILE *f = fopen(path, "wb");
    cr_assert_not_null(f, "cannot create %s", path);
    fputs(text, f);
    fclose(f);
}

/* One triangle (0,0,0) (1,0,0) (0,1,0) facing +z, with +z normals in a second
 * accessor; node_extra adds transform fields to the node. */
static const char *write_triangle(const char *name, const char *node_extra, const char *attributes, int mode,
                                  int position_count) {
    char json[2048];
    snprintf(json, sizeof json,
             "{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":[0]}],"
             "\"nodes\":[{\"mesh\":0%s}],"
             "\"meshes\":[{\"primitives\":[{\"attributes\":{%s},\"mode\":%d}]}],"
             "\"buffers\":[{\"byteLength\":72,\"uri\":\"data:application/octet-stream;base64,"
             "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAAAAAAAAAAAAIA/"
             "AAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/\"}],"
             "\"bufferViews\":[{\"buffer\":0,\"byteOffset\":0,\"byteLength\":36},"
             "{\"buffer\":0,\"byteOffset\":36,\"byteLength\":36}],"
             "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":%d,"
             "\"type\":\"VEC3\"},{\"bufferView\":1,\"componentType\":5126,\"count\":3,"
             "\"type\":\"VEC3\"}]}\n",
             node_extra, attributes, mode, position_count);
    const char *path = tmp_path(name);
    write_text(path, json);
    return path;
}

static void bounds(const mesh_cpu_t *m, vec3 lo, vec3 hi) {
    for (int k = 0; k < 3; ++k) lo[k] = INFINITY, hi[k] = -INFINITY;
    for (int i = 0; i < m->vertex_count; ++i)
        for (int k = 0; k < 3; ++k) lo[k] = fminf(lo[k], m->positions[i][k]), hi[k] = fmaxf(hi[k], m->positions[i][k]);
}

/* Every triangle is CCW seen from outside: its geometric normal agrees with
 * the vertex normals of its corners. */
static void assert_winding_matches_normals(const mesh_cpu_t *m) {
    for (int t = 0; t < m->index_count; t += 3) {
        const uint32_t *i = &m->indices[t];
        vec3 e1, e2, g;
        glm_vec3_sub(m->positions[i[1]], m->positions[i[0]], e1);
        glm_vec3_sub(m->positions[i[2]], m->positions[i[0]], e2);
        glm_vec3_cross(e1, e2, g);
        for (int k = 0; k < 3; ++k) {
            cr_assert_float_eq(glm_vec3_norm(m->normals[i[k]]), 1.0f, 1e-5f);
            cr_assert_gt(glm_vec3_dot(g, m->normals[i[k]]), 0.0f, "triangle %d is wound CW", t / 3);
        }
    }
}

static void check_cube(const char *file) {
    char path[512];
    snprintf(path, sizeof path, "%s/%s", SHADELAB_TEST_DATA_DIR, file);
    mesh_cpu_t m;
    cr_assert(mesh_load_gltf(&m, path), "%s", log_last_error());
    cr_assert_eq(m.vertex_count, 24);
    cr_assert_eq(m.index_count, 36);
    /* Node "root" translates by (2,0,0) and its child "cube" by (0,1,0). */
    vec3 lo, hi;
    bounds(&m, lo, hi);
    const float want_lo[3] = {1.5f, 0.5f, -0.5f}, want_hi[3] = {2.5f, 1.5f, 0.5f};
    for (int k = 0; k < 3; ++k) {
        cr_assert_float_eq(lo[k], want_lo[k], 1e-6f, "min[%d] = %g", k, lo[k]);
        cr_assert_float_eq(hi[k], want_hi[k], 1e-6f, "max[%d] = %g", k, hi[k]);
    }
    for (int i = 0; i < m.vertex_count; ++i)
        cr_assert(m.uvs[i][0] >= 0.0f && m.uvs[i][0] <= 1.0f && m.uvs[i][1] >= 0.0f && m.uvs[i][1] <= 1.0f);
    assert_winding_matches_normals(&m);
    mesh_free(&m);
}

Test(gltf, cube_gltf_with_embedded_buffer) { check_cube("cube.gltf"); }

Test(gltf, cube_glb) { check_cube("cube.glb"); }

Test(gltf, missing_normals_are_computed_after_rotation) {
    /* 90 degrees about +x takes the +z face normal to -y. */
    const char *path = write_triangle("rot.gltf", ",\"rotation\":[0.70710678,0,0,0.70710678]", "\"POSITION\":0", 4, 3);
    mesh_cpu_t m;
    cr_assert(mesh_load_gltf(&m, path), "%s", log_last_error());
    cr_assert_eq(m.vertex_count, 3);
    cr_assert_eq(m.index_count, 3);
    for (int i = 0; i < 3; ++i) {
        cr_assert_float_eq(m.normals[i][0], 0.0f, 1e-5f);
        cr_assert_float_eq(m.normals[i][1], -1.0f, 1e-5f);
        cr_assert_float_eq(m.normals[i][2], 0.0f, 1e-5f);
        cr_assert_eq(m.uvs[i][0], 0.0f);
        cr_assert_eq(m.uvs[i][1], 0.0f);
    }
    cr_assert_float_eq(m.positions[2][2], 1.0f, 1e-5f); /* (0,1,0) -> (0,0,1) */
    mesh_free(&m);
}

Test(gltf, mirroring_keeps_faces_ccw_outside) {
    const char *path = write_triangle("mirror.gltf", ",\"scale\":[-1,1,1]", "\"POSITION\":0,\"NORMAL\":1", 4, 3);
    mesh_cpu_t m;
    cr_assert(mesh_load_gltf(&m, path), "%s", log_last_error());
    cr_assert_float_eq(m.positions[1][0], -1.0f, 1e-6f);
    cr_assert_float_eq(m.normals[0][2], 1.0f, 1e-6f);
    assert_winding_matches_normals(&m);
    mesh_free(&m);
}

Test(gltf, node_matrix_moves_points_and_shears_normals_by_inverse_transpose) {
    /* Column-major: x += z (a shear that leaves the z = 0 triangle in place),
     * then z += 3. The true normal stays +z; transforming it by the matrix
     * itself would tilt it to (1,0,1)/sqrt(2). */
    const char *path = write_triangle("matrix.gltf", ",\"matrix\":[1,0,0,0, 0,1,0,0, 1,0,1,0, 0,0,3,1]",
                                      "\"POSITION\":0,\"NORMAL\":1", 4, 3);
    mesh_cpu_t m;
    cr_assert(mesh_load_gltf(&m, path), "%s", log_last_error());
    cr_assert_float_eq(m.positions[1][0], 1.0f, 1e-6f);
    cr_assert_float_eq(m.positions[1][2], 3.0f, 1e-6f);
    cr_assert_float_eq(m.normals[0][0], 0.0f, 1e-6f);
    cr_assert_float_eq(m.normals[0][2], 1.0f, 1e-6f);
    mesh_free(&m);
}

static void assert_load_fails(const char *path, const char *what) {
    mesh_cpu_t m;
    memset(&m, 0xab, sizeof m); /* garbage in: must come back zeroed */
    log_clear_error();
    cr_assert_not(mesh_load_gltf(&m, path));
    cr_assert_null(m.positions);
    cr_assert_null(m.indices);
    cr_assert_eq(m.vertex_count, 0);
    cr_assert_eq(m.index_count, 0);
    cr_assert_not_null(strstr(log_last_error(), path), "message lacks the path: %s", log_last_error());
    cr_assert_not_null(strstr(log_last_error(), what), "message lacks \"%s\": %s", what, log_last_error());
}

Test(gltf, missing_file_fails) { assert_load_fails(tmp_path("nope.gltf"), "no such file"); }

Test(gltf, corrupt_files_fail) {
    write_text(tmp_path("bad.gltf"), "{ this is not json");
    assert_load_fails(tmp_path("bad.gltf"), "parse error");
    write_text(tmp_path("bad.glb"), "plain text renamed to .glb\n");
    assert_load_fails(tmp_path("bad.glb"), "parse error");
}

Test(gltf, accessor_out_of_range_fails) {
    /* 100 positions claimed, 3 stored. */
    const char *path = write_triangle("oob.gltf", "", "\"POSITION\":0", 4, 100);
    assert_load_fails(path, "out of range");
}

Test(gltf, non_finite_values_are_refused_naming_the_accessor) {
    assert_load_fails(SHADELAB_TEST_DATA_DIR "/infinite_positions.gltf", "accessor 0");
    cr_expect(strstr(log_last_error(), "POSITION") && strstr(log_last_error(), "not a finite") &&
                  strstr(log_last_error(), "element 1"),
              "%s", log_last_error());
    assert_load_fails(SHADELAB_TEST_DATA_DIR "/nan_normals.gltf", "accessor 1");
    cr_expect(strstr(log_last_error(), "NORMAL"), "%s", log_last_error());
}

Test(gltf, no_triangles_fails) {
    const char *path = write_triangle("points.gltf", "", "\"POSITION\":0", 0 /* POINTS */, 3);
    assert_load_fails(path, "no triangle primitives");
}
