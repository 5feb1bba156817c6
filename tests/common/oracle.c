#include "oracle.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <criterion/criterion.h>

#include "shadelab/dbg.h"
#include "shadelab/log.h"
#include "shadelab/rt.h"

#include "judge.h"

bool oracle_shadow_mask(const app_t *app, const img_t *depth, oracle_light_t light, img_t *out) {
    mesh_cpu_t world;
    if (!scene_world_mesh(app_scene(app), false, &world)) return false;
    rt_scene_t *rt = rt_create(&world);
    mesh_free(&world);
    bool ok = rt && rt_shadow_mask(rt, depth, app_camera(app)->inv_view_proj, light.directional, light.dir_or_pos, out);
    rt_destroy(rt);
    return ok;
}

bool oracle_facing_mask(const app_t *app, const img_t *depth, oracle_light_t light, img_t *out) {
    mesh_cpu_t world;
    if (!scene_world_mesh(app_scene(app), false, &world)) return false;
    rt_scene_t *rt = rt_create(&world);
    if (!rt || !img_alloc(out, depth->width, depth->height, 1)) {
        rt_destroy(rt);
        mesh_free(&world);
        return false;
    }
    const app_camera_t *cam = app_camera(app);
    for (int y = 0; y < depth->height; y++)
        for (int x = 0; x < depth->width; x++) {
            float *o = img_px(out, x, y);
            *o = -1.0f;
            if (*img_px(depth, x, y) >= 1.0f) continue;
            vec3 p, dir, to_light;
            rt_unproject(cam->inv_view_proj, x, y, *img_px(depth, x, y), depth->width, depth->height, p);
            glm_vec3_sub(p, (float *)cam->eye, dir);
            glm_vec3_normalize(dir);
            int tri = -1;
            float t = rt_intersect(rt, cam->eye, dir, 0.0f, INFINITY, &tri);
            if (!isfinite(t) || tri < 0) continue;
            const uint32_t *idx = world.indices + 3 * tri;
            vec3 e1, e2, n, hit;
            glm_vec3_sub(world.positions[idx[1]], world.positions[idx[0]], e1);
            glm_vec3_sub(world.positions[idx[2]], world.positions[idx[0]], e2);
            glm_vec3_cross(e1, e2, n);
            glm_vec3_scale(dir, t, hit);
            glm_vec3_add(hit, (float *)cam->eye, hit);
            if (light.directional)
                glm_vec3_copy(light.dir_or_pos, to_light);
            else
                glm_vec3_sub(light.dir_or_pos, hit, to_light);
            *o = glm_vec3_dot(n, to_light) > 0.0f ? 1.0f : 0.0f;
        }
    rt_destroy(rt);
    mesh_free(&world);
    return true;
}

/* Light-facing caster triangles on the segment from p towards the light. */
static int count_entries(rt_scene_t *casters, const mesh_cpu_t *m, const vec3 p, oracle_light_t light) {
    vec3 dir;
    float tfar = INFINITY;
    if (light.directional) {
        glm_vec3_normalize_to(light.dir_or_pos, dir);
    } else {
        glm_vec3_sub(light.dir_or_pos, (float *)p, dir);
        tfar = glm_vec3_norm(dir);
        glm_vec3_normalize(dir);
    }
    int count = 0;
    float t = 2e-4f;
    for (int guard = 0; guard < 256; guard++) {
        int tri = -1;
        float hit = rt_intersect(casters, p, dir, t, tfar, &tri);
        if (!isfinite(hit) || tri < 0) break;
        const uint32_t *idx = m->indices + 3 * tri;
        vec3 e1, e2, n, to_light;
        glm_vec3_sub(m->positions[idx[1]], m->positions[idx[0]], e1);
        glm_vec3_sub(m->positions[idx[2]], m->positions[idx[0]], e2);
        glm_vec3_cross(e1, e2, n);
        if (light.directional)
            glm_vec3_copy(light.dir_or_pos, to_light);
        else
            glm_vec3_sub(light.dir_or_pos, m->positions[idx[0]], to_light);
        count += glm_vec3_dot(n, to_light) > 0.0f;
        t = hit + 2e-4f;
    }
    return count;
}

struct oracle_counter_t {
    mesh_cpu_t casters;
    rt_scene_t *rt;
};

oracle_counter_t *oracle_counter_create(const app_t *app, int only) {
    oracle_counter_t *c = calloc(1, sizeof *c);
    const scene_t *scene = app_scene(app);
    if (c && only < 0 && !scene_world_mesh(scene, true, &c->casters)) memset(&c->casters, 0, sizeof c->casters);
    for (int i = 0, k = 0; c && only >= 0 && i < scene->count; i++) {
        const scene_object_t *o = &scene->objects[i];
        if (!o->caster || o->hidden) continue;
        if (k == only) {
            mesh_cpu_t m = {0};
            mesh_append(&m, &o->mesh);
            mesh_transform(&m, o->model);
            mesh_append(&c->casters, &m);
            mesh_free(&m);
        }
        k++;
    }
    if (c && c->casters.index_count) c->rt = rt_create(&c->casters);
    return c;
}

int oracle_counter_at(oracle_counter_t *c, oracle_light_t light, const vec3 p) {
    return c && c->rt ? count_entries(c->rt, &c->casters, p, light) : 0;
}

void oracle_counter_destroy(oracle_counter_t *c) {
    if (!c) return;
    rt_destroy(c->rt);
    mesh_free(&c->casters);
    free(c);
}

bool oracle_volume_counts(const app_t *app, oracle_light_t light, int width, int height, img_t *out, int *eye_count) {
    mesh_cpu_t all;
    if (!scene_world_mesh(app_scene(app), false, &all)) return false;
    rt_scene_t *rt_all = rt_create(&all);
    oracle_counter_t *counter = oracle_counter_create(app, -1);
    bool ok = rt_all && counter && counter->rt && img_alloc(out, width, height, 1);
    const app_camera_t *cam = app_camera(app);
    for (int y = 0; ok && y < height; y++)
        for (int x = 0; x < width; x++) {
            vec3 near, dir, p;
            rt_unproject(cam->inv_view_proj, x, y, 0.0f, width, height, near);
            glm_vec3_sub(near, (float *)cam->eye, dir);
            glm_vec3_normalize(dir);
            float t = rt_intersect(rt_all, cam->eye, dir, 0.0f, INFINITY, NULL);
            float *o = img_px(out, x, y);
            *o = -1.0f;
            if (!isfinite(t)) continue;
            glm_vec3_scale(dir, t, p);
            glm_vec3_add(p, (float *)cam->eye, p);
            *o = (float)oracle_counter_at(counter, light, p);
        }
    if (ok && eye_count) *eye_count = oracle_counter_at(counter, light, cam->eye);
    oracle_counter_destroy(counter);
    rt_destroy(rt_all);
    mesh_free(&all);
    return ok;
}

bool oracle_visible_points(const app_t *app, int width, int height, img_t *out) {
    mesh_cpu_t all;
    if (!scene_world_mesh(app_scene(app), false, &all)) return false;
    rt_scene_t *rt = rt_create(&all);
    bool ok = rt && img_alloc(out, width, height, 3);
    const app_camera_t *cam = app_camera(app);
    for (int y = 0; ok && y < height; y++)
        for (int x = 0; x < width; x++) {
            vec3 near, dir;
            rt_unproject(cam->inv_view_proj, x, y, 0.0f, width, height, near);
            glm_vec3_sub(near, (float *)cam->eye, dir);
            glm_vec3_normalize(dir);
            float t = rt_intersect(rt, cam->eye, dir, 0.0f, INFINITY, NULL);
            float *o = img_px(out, x, y);
            for (int k = 0; k < 3; k++) o[k] = isfinite(t) ? cam->eye[k] + t * dir[k] : NAN;
        }
    rt_destroy(rt);
    mesh_free(&all);
    return ok;
}

void oracle_edge_band(const img_t *truth, int r, img_t *band) {
    img_alloc(band, truth->width, truth->height, 1);
    for (int y = 0; y < truth->height; y++)
        for (int x = 0; x < truth->width; x++) {
            float v = *img_px(truth, x, y);
            bool edge = false;
            for (int dy = -r; dy <= r && !edge; dy++)
                for (int dx = -r; dx <= r && !edge; dx++) {
                    int nx = x + dx, ny = y + dy;
                    if (nx < 0 || ny < 0 || nx >= truth->width || ny >= truth->height) continue;
                    if (*img_px(truth, nx, ny) != v) edge = true;
                }
            *img_px(band, x, y) = edge ? 1.0f : 0.0f;
        }
}

static const char *report_dir(void) {
    const char *d = getenv("SHADELAB_REPORT_DIR");
    return d && *d ? d : NULL;
}

void report_image(const char *name, const char *suffix, const img_t *img) {
    const char *dir = report_dir();
    if (!dir) return;
    mkdir(dir, 0755);
    char path[1024];
    snprintf(path, sizeof path, "%s/%s_%s.png", dir, name, suffix);
    img_write(img, path);
}

const char *report_path(const char *name, const char *suffix) {
    static char paths[4][1024];
    static int next;
    char *out = paths[next++ % 4];
    /* The grader copies the images to --out and says where (SHADELAB_REPORT_SHOWN_DIR). */
    const char *shown = getenv("SHADELAB_REPORT_SHOWN_DIR"), *dir = shown && *shown ? shown : report_dir();
    snprintf(out, sizeof paths[0], "%s/%s_%s.png", dir ? dir : "$SHADELAB_REPORT_DIR", name, suffix);
    return out;
}

/* A legend of n coloured entries written along the bottom of a report
 * image, on a darkened strip so that it reads on any picture. */
static void legend(img_t *img, int n, const char *const *texts, const float (*colors)[3]) {
    int h = 12;
    for (int y = img->height - h > 0 ? img->height - h : 0; y < img->height; y++)
        for (int x = 0; x < img->width; x++)
            for (int c = 0; c < img->channels && c < 3; c++) img_px(img, x, y)[c] *= 0.3f;
    int x = 3;
    for (int i = 0; i < n; i++) {
        dbg_img_text(img, x, img->height - h + 2, 1, colors[i], texts[i]);
        x += 6 * (int)strlen(texts[i]) + 12; /* stb_easy_font: about 6 pixels a character */
    }
}

/* Truth/actual as pictures: lit white, shadow black, background blue; and a
 * difference image with wrong shadow red, wrong light green, band grey. */
static void write_mask_report(const char *name, const img_t *truth, const img_t *band, const img_t *actual) {
    img_t e = {0}, a = {0}, d = {0};
    int w = truth->width, h = truth->height;
    img_alloc(&e, w, h, 3);
    img_alloc(&a, w, h, 3);
    img_alloc(&d, w, h, 3);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            float t = *img_px(truth, x, y), v = img_px(actual, x, y)[0];
            float *pe = img_px(&e, x, y), *pa = img_px(&a, x, y), *pd = img_px(&d, x, y);
            bool bg = t < 0.0f;
            for (int c = 0; c < 3; c++) {
                /* Background in the lab's slate blue, distinct from shadow. */
                const float slate[3] = {0.16f, 0.18f, 0.26f};
                pe[c] = bg ? slate[c] : t;
                pa[c] = bg ? slate[c] : (v > 0.5f ? 1.0f : 0.0f);
                pd[c] = 0.0f;
            }
            if (bg) continue;
            bool lit = v > 0.5f;
            if (*img_px(band, x, y) > 0.0f)
                pd[0] = pd[1] = pd[2] = 0.25f;
            else if (lit && t == 0.0f)
                pd[1] = 1.0f;
            else if (!lit && t == 1.0f)
                pd[0] = 1.0f;
            else
                pd[0] = pd[1] = pd[2] = t * 0.5f;
        }
    legend(&d, 3, (const char *const[]){"shadowed, should be lit", "lit, should be shadowed", "edge (not judged)"},
           (const float[][3]){{1, 0, 0}, {0, 1, 0}, {0.6f, 0.6f, 0.6f}});
    report_image(name, "expected", &e);
    report_image(name, "actual", &a);
    report_image(name, "difference", &d);
    img_free(&e);
    img_free(&a);
    img_free(&d);
}

mask_stats_t oracle_compare_mask(const img_t *truth, const img_t *band, const img_t *actual, double required,
                                 const char *name) {
    mask_stats_t s = {0};
    for (int y = 0; y < truth->height; y++)
        for (int x = 0; x < truth->width; x++) {
            float t = *img_px(truth, x, y);
            if (t < 0.0f || *img_px(band, x, y) > 0.0f) continue;
            bool lit = img_px(actual, x, y)[0] > 0.5f;
            s.compared++;
            if (t <= 0.5f) s.shadowed++;
            if (lit == (t > 0.5f))
                s.agree++;
            else if (lit)
                s.wrongly_lit++;
            else
                s.wrongly_shadowed++;
        }
    s.agreement = s.compared ? (double)s.agree / s.compared : 0.0;
    s.shadowed_found = s.shadowed ? (double)(s.shadowed - s.wrongly_lit) / s.shadowed : 1.0;
    if (s.agreement < required || s.shadowed_found < ORACLE_SHADOWS_FOUND) write_mask_report(name, truth, band, actual);
    return s;
}

bool oracle_found_shadows(const mask_stats_t *s, double min_shadowed, double found) {
    return s->compared > 0 && s->shadowed >= min_shadowed * s->compared && s->shadowed_found >= found;
}

mask_stats_t oracle_check_volume_mask(app_t *app, oracle_light_t light, int band, double required, const char *name) {
    mask_stats_t none = {0};
    img_t actual = {0}, counts = {0}, truth = {0}, edges = {0};
    int w, h;
    app_size(app, &w, &h);
    judge_render(app, "shadow_mask", &actual, NULL, NULL);
    if (!oracle_volume_counts(app, light, w, h, &counts, NULL) || !img_alloc(&truth, w, h, 1)) return none;
    for (int i = 0; i < w * h; i++) truth.data[i] = counts.data[i] < 0 ? -1.0f : counts.data[i] == 0 ? 1.0f : 0.0f;
    oracle_edge_band(&truth, band, &edges);
    mask_stats_t s = oracle_compare_mask(&truth, &edges, &actual, required, name);
    img_free(&actual), img_free(&counts), img_free(&truth), img_free(&edges);
    return s;
}

mask_stats_t oracle_check_mask_image(app_t *app, const img_t *mask, oracle_light_t light, int band_px, double required,
                                     const char *name) {
    img_t depth = {0}, truth = {0}, band = {0};
    /* The scene's depth as the judge draws it. */
    judge_depth(app, &depth);
    cr_assert(oracle_shadow_mask(app, &depth, light, &truth), "the ray-cast ground truth could not be computed");
    oracle_edge_band(&truth, band_px, &band);
    mask_stats_t s = oracle_compare_mask(&truth, &band, mask, required, name);
    img_free(&depth), img_free(&truth), img_free(&band);
    return s;
}

mask_stats_t oracle_check_mask(app_t *app, oracle_light_t light, int band_px, double required, const char *name) {
    img_t mask = {0};
    judge_render(app, "shadow_mask", &mask, NULL, NULL);
    mask_stats_t s = oracle_check_mask_image(app, &mask, light, band_px, required, name);
    img_free(&mask);
    return s;
}

double oracle_golden(const char *golden_dir, const char *golden_name, const char *name, const img_t *actual,
                     double threshold, char *msg, int size) {
    char path[1024];
    snprintf(path, sizeof path, "%s/%s.png", golden_dir, golden_name);
    const char *update = getenv("SHADELAB_UPDATE_GOLDEN");
    if (update && !strcmp(update, "1")) {
        mkdir(golden_dir, 0755);
        img_t rgb = {0};
        img_alloc(&rgb, actual->width, actual->height, 3);
        for (int i = 0; i < actual->width * actual->height; i++)
            for (int c = 0; c < 3; c++) rgb.data[i * 3 + c] = actual->data[i * actual->channels + c];
        img_write(&rgb, path);
        img_free(&rgb);
        snprintf(msg, (size_t)size, "wrote %s", path);
        return 0.0;
    }
    img_t golden = {0};
    if (!img_read(&golden, path)) {
        snprintf(msg, (size_t)size, "no reference image %s: regenerate with ./lab golden", path);
        return 1.0;
    }
    /* Compare RGB only (the goldens are stored as RGB). */
    img_t rgb = {0};
    img_alloc(&rgb, actual->width, actual->height, 3);
    for (int i = 0; i < actual->width * actual->height; i++)
        for (int c = 0; c < 3; c++) rgb.data[i * 3 + c] = actual->data[i * actual->channels + c];
    img_t g3 = {0};
    img_alloc(&g3, golden.width, golden.height, 3);
    for (int i = 0; i < golden.width * golden.height; i++)
        for (int c = 0; c < 3; c++)
            g3.data[i * 3 + c] = golden.data[i * golden.channels + (c < golden.channels ? c : 0)];
    img_compare_t cmp = img_compare(&g3, &rgb, threshold, 99.0);
    double fraction = cmp.ok ? cmp.fraction_over : 1.0;
    if (!cmp.ok)
        snprintf(msg, (size_t)size, "the image is %dx%d but the reference %s is %dx%d", actual->width, actual->height,
                 path, golden.width, golden.height);
    else
        snprintf(msg, (size_t)size,
                 "%.2f%% of pixels differ from the reference by more than %.3f (99th percentile error %.3f)",
                 100.0 * fraction, threshold, cmp.p_error);
    if (fraction > 0.0) {
        img_t diff = {0};
        report_image(name, "expected", &g3);
        report_image(name, "actual", &rgb);
        if (cmp.ok && img_diff(&g3, &rgb, 4.0f, &diff)) {
            legend(&diff, 4, (const char *const[]){"error x 4:", "1/12", "1/6", "1/4 or more"},
                   (const float[][3]){{0.8f, 0.8f, 0.8f}, {1, 0, 0}, {1, 1, 0}, {1, 1, 1}});
            report_image(name, "difference", &diff);
        }
        img_free(&diff);
    }
    img_free(&golden);
    img_free(&g3);
    img_free(&rgb);
    return fraction;
}
