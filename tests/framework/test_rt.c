/* Ray casting: hits, misses and distances against a known box, the
 * unprojection used by the oracles, and the shadow mask of a known scene. */
#include <math.h>

#include <criterion/criterion.h>

#include "shadelab/rt.h"

static mesh_cpu_t box_at(vec3 centre) {
    mesh_cpu_t m;
    cr_assert(mesh_box(&m, NULL));
    mat4 t;
    glm_translate_make(t, centre);
    mesh_transform(&m, t);
    return m;
}

Test(rt, hits_misses_and_distance) {
    mesh_cpu_t m = box_at((vec3){0, 2, 0}); /* unit box, y from 1.5 to 2.5 */
    rt_scene_t *rt = rt_create(&m);
    cr_assert(rt);
    cr_expect(rt_occluded(rt, (vec3){0, 0, 0}, (vec3){0, 1, 0}, 0.0f, INFINITY), "straight up hits the box");
    cr_expect(!rt_occluded(rt, (vec3){2, 0, 0}, (vec3){0, 1, 0}, 0.0f, INFINITY), "beside it misses");
    cr_expect(!rt_occluded(rt, (vec3){0, 0, 0}, (vec3){0, 1, 0}, 0.0f, 1.0f), "tfar stops short of it");
    int tri = -1;
    float t = rt_intersect(rt, (vec3){0, 0, 0}, (vec3){0, 1, 0}, 0.0f, INFINITY, &tri);
    cr_expect_float_eq(t, 1.5f, 1e-5f, "first hit at the bottom face, got %f", t);
    cr_expect(tri >= 0 && tri < 12);
    cr_expect(isinf(rt_intersect(rt, (vec3){0, 0, 0}, (vec3){0, -1, 0}, 0.0f, INFINITY, NULL)));
    rt_destroy(rt);
    mesh_free(&m);
}

Test(rt, unproject_inverts_the_projection) {
    mat4 view, proj, vp, inv;
    glm_lookat((vec3){3, 4, 5}, (vec3){0, 0, 0}, (vec3){0, 1, 0}, view);
    glm_perspective(glm_rad(50.0f), 2.0f, 0.1f, 50.0f, proj);
    glm_mat4_mul(proj, view, vp);
    glm_mat4_inv(vp, inv);
    vec3 p = {0.4f, -0.2f, 0.7f};
    vec4 c;
    glm_mat4_mulv(vp, (vec4){p[0], p[1], p[2], 1}, c);
    const int w = 200, h = 100;
    /* The pixel whose centre the point projects to, and its window depth. */
    float sx = (c[0] / c[3] * 0.5f + 0.5f) * w - 0.5f, sy = (0.5f - c[1] / c[3] * 0.5f) * h - 0.5f;
    float depth = c[2] / c[3] * 0.5f + 0.5f;
    vec3 back;
    rt_unproject(inv, (int)roundf(sx), (int)roundf(sy), depth, w, h, back);
    cr_expect(glm_vec3_distance(back, p) < 0.05f, "unprojected (%f %f %f), expected (%f %f %f)", back[0], back[1],
              back[2], p[0], p[1], p[2]);
}

Test(rt, shadow_mask_of_a_box_over_the_ground) {
    /* Ground plane y = 0 and a box over the origin; the light straight above.
     * An orthographic camera looks straight down at the ground. */
    mesh_cpu_t world, box = box_at((vec3){0, 2, 0});
    cr_assert(mesh_plane(&world, &(mesh_plane_desc_t){.size = {8, 8}}));
    cr_assert(mesh_append(&world, &box));
    mat4 view, proj, vp, inv;
    glm_lookat((vec3){0, 10, 0}, (vec3){0, 0, 0}, (vec3){0, 0, -1}, view);
    glm_ortho(-4, 4, -4, 4, 1, 20, proj);
    glm_mat4_mul(proj, view, vp);
    glm_mat4_inv(vp, inv);
    /* Every pixel sees the ground at distance 10: window depth (10-1)/19. */
    img_t depth = {0}, mask = {0};
    img_alloc(&depth, 16, 16, 1);
    for (int i = 0; i < 256; i++) depth.data[i] = 9.0f / 19.0f;
    depth.data[0] = 1.0f; /* a background pixel */
    rt_scene_t *rt = rt_create(&world);
    cr_assert(rt);
    cr_assert(rt_shadow_mask(rt, &depth, inv, true, (vec3){0, 1, 0}, &mask));
    cr_expect_float_eq(*img_px(&mask, 0, 0), -1.0f, 0.0f, "depth 1 is background");
    cr_expect_float_eq(*img_px(&mask, 8, 8), 0.0f, 0.0f, "under the box: shadow");
    cr_expect_float_eq(*img_px(&mask, 7, 7), 0.0f, 0.0f, "under the box: shadow");
    cr_expect_float_eq(*img_px(&mask, 1, 8), 1.0f, 0.0f, "beside the box: lit");
    cr_expect_float_eq(*img_px(&mask, 14, 3), 1.0f, 0.0f, "beside the box: lit");
    /* A point light beside the box: the shadow moves away from it. */
    cr_assert(rt_shadow_mask(rt, &depth, inv, false, (vec3){-2, 4, 0}, &mask));
    int shadowed_right = 0, shadowed_left = 0;
    for (int y = 0; y < 16; y++)
        for (int x = 0; x < 16; x++) {
            if (*img_px(&mask, x, y) != 0.0f) continue;
            if (x >= 8)
                shadowed_right++;
            else
                shadowed_left++;
        }
    cr_expect(shadowed_right > shadowed_left, "a light on the -x side throws the shadow towards +x");
    rt_destroy(rt);
    img_free(&depth);
    img_free(&mask);
    mesh_free(&world);
    mesh_free(&box);
}

/* rt_trace on a scene: the object hit and its colour, the position rebuilt
 * from the barycentrics, and the normal interpolated from the vertices. */
Test(rt, trace_names_object_position_and_normal) {
    scene_t scene = {.cpu_only = true};
    mesh_cpu_t box, sphere;
    cr_assert(mesh_box(&box, NULL) && mesh_sphere(&sphere, &(mesh_sphere_desc_t){.radius = 1.0f}));
    mat4 at_box, at_sphere;
    glm_translate_make(at_box, (vec3){0, 0, -5});
    glm_translate_make(at_sphere, (vec3){3, 0, 0});
    cr_assert(scene_add(&scene, "box", &box, at_box, (vec3){0.2f, 0.4f, 0.6f}, true));
    cr_assert(scene_add(&scene, "sphere", &sphere, at_sphere, (vec3){0.9f, 0.1f, 0.1f}, false));
    rt_scene_t *rt = rt_create_scene(&scene, false);
    cr_assert(rt);
    rt_hit_t hit;
    cr_assert(rt_trace(rt, (vec3){0, 0, 0}, (vec3){0, 0, -1}, 0.0f, INFINITY, &hit), "the box is straight ahead");
    cr_expect_eq(hit.object, 0);
    cr_expect_float_eq(hit.t, 4.5f, 1e-5f);
    cr_expect(glm_vec3_eqv_eps(hit.albedo, (vec3){0.2f, 0.4f, 0.6f}));
    cr_expect(glm_vec3_eqv_eps(hit.normal, (vec3){0, 0, 1}) && glm_vec3_eqv_eps(hit.face_normal, (vec3){0, 0, 1}),
              "the box's front face looks at the ray's origin");
    cr_expect(fabsf(hit.position[2] + 4.5f) < 1e-5f);
    /* Off the sphere's vertices: the interpolated normal is unit, close to
     * the true sphere normal, and not the flat face's. */
    vec3 dir = {1.0f, 0.23f, 0.11f};
    glm_vec3_normalize(dir);
    cr_assert(rt_trace(rt, (vec3){0, 0, 0}, dir, 0.0f, INFINITY, &hit), "the sphere is to the right");
    cr_expect_eq(hit.object, 1);
    cr_expect(glm_vec3_eqv_eps(hit.albedo, (vec3){0.9f, 0.1f, 0.1f}));
    vec3 along, truth;
    glm_vec3_scale(dir, hit.t, along);
    cr_expect(glm_vec3_distance(along, hit.position) < 1e-4f, "position = origin + t dir");
    glm_vec3_sub(hit.position, (vec3){3, 0, 0}, truth);
    glm_vec3_normalize(truth);
    cr_expect_float_eq(glm_vec3_norm(hit.normal), 1.0f, 1e-5f);
    cr_expect(glm_vec3_dot(hit.normal, truth) > 0.999f, "interpolated normal near the sphere's");
    cr_expect(!rt_trace(rt, (vec3){0, 0, 0}, (vec3){0, 1, 0}, 0.0f, INFINITY, &hit));
    cr_expect(isinf(hit.t) && hit.object == -1 && hit.triangle == -1, "a miss says so");
    /* Hidden objects are not there. */
    rt_destroy(rt);
    scene.objects[0].hidden = true;
    rt = rt_create_scene(&scene, false);
    cr_assert(rt_trace(rt, (vec3){0, 0, 0}, dir, 0.0f, INFINITY, &hit));
    cr_expect_eq(hit.object, 1, "object indices stay the scene's when one is hidden");
    cr_expect(!rt_trace(rt, (vec3){0, 0, 0}, (vec3){0, 0, -1}, 0.0f, INFINITY, &hit), "the hidden box is skipped");
    rt_destroy(rt);
    scene_destroy(&scene);
}
