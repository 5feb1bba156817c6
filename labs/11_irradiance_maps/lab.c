/* Lab 11 — Irradiance environment maps.
 *
 * What it shows: diffuse objects lit by a whole environment, three ways —
 * the brute-force irradiance map (every texel's light summed for every
 * normal, as HDRShop does), nine spherical-harmonic coefficients through
 * Ramamoorthi & Hanrahan's quadratic form, and any number of bands — and
 * glossy objects looking up a prefiltered chain of Phong lobes by their
 * reflection vector. The debug views unfold the cubes, the difference
 * between the methods, the coefficients and the basis, and the slide's
 * directional light against the environment.
 *
 * Controls: 1-9 views; M method; O object; F finish; L lighting; E
 * environment; W windowing; the panel has the rest (bands, the brute
 * force's sizes, roughness, spin, threads). Maps are rebuilt when their
 * inputs change, with a progress bar.
 *
 * Student code: student.c (the texels, brute force, projection, quadratic
 * form, Phong prefilter) and shaders/irradiance.glsl (the look-ups). */
#include "lab.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "shadelab/gl.h"
#include "shadelab/log.h"
#include "shadelab/task.h"

static const float PI = 3.14159265358979f;
#define SKY_SIZE 256 /* the sky box's faces; the lab's faces are averaged down from these */

enum {
    VIEW_FINAL,
    VIEW_MAPS,
    VIEW_DIFFERENCE,
    VIEW_COEFFICIENTS,
    VIEW_LIGHT_VS_ENV,
    VIEW_GLOSSY,
    VIEW_NORMALS,
    VIEW_IRRADIANCE,
    VIEW_OBJECT_ERROR
};

/* The views drawn from CPU images: their textures, rebuilt when their key
 * changes: 0 the environment, 1 the irradiance map, 2 the SH9
 * reconstruction, 3 their difference, 4..8 the glossy levels 1..5, 9 the
 * basis on discs. */
#define PANELS      10
#define PANEL_BASIS 9

/* objects.frag per method and kind (matte, glossy, the debug outputs). */
enum { KIND_MATTE, KIND_GLOSSY, KIND_DEBUG, KINDS };

static struct {
    scene_t scene;
    app_variants_t objects_progs; /* objects.frag per method and kind */
    env_sky_t sky;
    /* The environment, from its file: the sky's cube, and its faces at
     * LAB11_GLOSSY_SIZE with your texels and coefficients. */
    env_image_t env;
    tex_t env_cube;
    int env_shown;  /* the `env` item loaded; -1 before the first */
    int generation; /* counts the environments loaded */
    img_t faces[6];
    sh_rgb_t sh;
    vec3 light_dir, light_e; /* the directional light: from the brightest texel, and the map's E there */
    /* The brute-force map, made for (generation, input, map size). */
    int map_key[3];
    img_t irradiance[6];
    tex_t irradiance_cube;
    float irradiance_peak; /* the map's largest luminance */
    double map_seconds;
    /* The glossy chain, made for a generation. */
    int glossy_key;
    img_t glossy[LAB11_GLOSSY_LEVELS][6];
    tex_t glossy_cube;
    double glossy_seconds;
    double sh_mean, sh_worst; /* the SH reconstruction's error against the map, % of its peak */
    /* The CPU-drawn views. */
    tex_t panels[PANELS];
    char panel_key[160];
} state;

const img_t *lab11_env_faces(void) { return state.faces; }
const sh_rgb_t *lab11_env_sh(void) { return &state.sh; }

/* Text at a size that fits the window: `scale` at 1280 pixels wide. */
static void say(app_t *app, int x, int y, float scale, const vec3 color, const char *text) {
    int w, h;
    app_size(app, &w, &h);
    float fit = fminf(fmaxf((float)w / 1280.0f, 0.75f), 1.25f);
    dbg_text(app_dbg(app), x, y, scale * fit, color, text);
}

static float luminance(const float *c) { return 0.2126f * c[0] + 0.7152f * c[1] + 0.0722f * c[2]; }

static void free_faces(img_t faces[6]) {
    for (int f = 0; f < 6; f++) img_free(&faces[f]);
}

/* ---- the maps ------------------------------------------------------------------------ */

bool lab11_downsample(const img_t in[6], int size, img_t out[6]) {
    int n = in[0].width, k = size > 0 ? n / size : 0;
    if (k < 1 || k * size != n) {
        log_error("lab11_downsample: %d x %d faces cannot be averaged to %d x %d", n, n, size, size);
        return false;
    }
    for (int f = 0; f < 6; f++)
        if (!img_box_downsample(&in[f], k, &out[f])) return false;
    return true;
}

bool lab11_texels(const img_t faces[6], sh_texels_t *t) {
    int n = faces[0].width;
    if (!sh_texels_alloc(t, 6 * n * n)) {
        log_error("no memory for %d texels", 6 * n * n);
        return false;
    }
    cube_texels(faces, t);
    return true;
}

/* The unit direction through texel (x, y) of a size x size face (rows
 * from t = 1 down, as the face images are stored). */
static void texel_dir(int face, int size, int x, int y, vec3 d) {
    env_cube_dir(face, (vec2){((float)x + 0.5f) / (float)size, 1.0f - ((float)y + 0.5f) / (float)size}, d);
}

/* One job of the bakes: an output cube's texels, each filled by `fn`. */
typedef struct bake_t {
    const sh_texels_t *texels;
    img_t *out; /* six faces */
    int size;
    float exponent; /* the glossy levels */
    bool glossy;
} bake_t;

static void bake_rows(void *user, int begin, int end) {
    const bake_t *b = user;
    for (int i = begin; i < end; i++) { /* item i: row i % size of face i / size */
        int face = i / b->size, y = i % b->size;
        for (int x = 0; x < b->size; x++) {
            vec3 d;
            texel_dir(face, b->size, x, y, d);
            float *o = img_px(&b->out[face], x, y);
            if (b->glossy)
                phong_at(b->texels, d, b->exponent, o);
            else
                irradiance_at(b->texels, d, o);
        }
    }
}

static bool bake(app_t *app, const char *label, bake_t *b, int threads, bool quiet, double *seconds) {
    for (int f = 0; f < 6; f++)
        if (!img_alloc(&b->out[f], b->size, b->size, 3)) return false;
    return task_run(&(task_desc_t){.label = label,
                                   .count = 6 * b->size,
                                   .fn = bake_rows,
                                   .user = b,
                                   .threads = threads,
                                   .quiet = quiet,
                                   .progress = app && !quiet ? app_progress : NULL,
                                   .progress_user = app},
                    seconds, NULL);
}

bool lab11_irradiance_map(app_t *app, const sh_texels_t *t, int size, int threads, bool quiet, img_t out[6],
                          double *seconds) {
    bake_t b = {.texels = t, .out = out, .size = size};
    return bake(app, "irradiance map (brute force)", &b, threads, quiet, seconds);
}

bool lab11_glossy_chain(app_t *app, const img_t faces[6], int threads, bool quiet, img_t levels[LAB11_GLOSSY_LEVELS][6],
                        double *seconds) {
    double total = 0.0;
    bool ok = true;
    for (int f = 0; f < 6 && ok; f++) {
        ok = img_alloc(&levels[0][f], faces[f].width, faces[f].height, 3);
        if (ok)
            memcpy(levels[0][f].data, faces[f].data,
                   sizeof(float) * 3 * (size_t)faces[f].width * (size_t)faces[f].height);
    }
    for (int k = 1; k < LAB11_GLOSSY_LEVELS && ok; k++) {
        int size = LAB11_GLOSSY_SIZE >> k, input = 2 * size < 8 ? 8 : 2 * size;
        img_t small[6] = {{0}};
        sh_texels_t t = {0};
        ok = lab11_downsample(faces, input, small) && lab11_texels(small, &t);
        char label[64];
        snprintf(label, sizeof label, "glossy level %d of %d (Phong exponent %g)", k, LAB11_GLOSSY_LEVELS - 1,
                 lab11_glossy_exponent(k));
        bake_t b = {.texels = &t, .out = levels[k], .size = size, .exponent = lab11_glossy_exponent(k), .glossy = true};
        double s = 0.0;
        ok = ok && bake(app, label, &b, threads, quiet, &s);
        total += s;
        sh_texels_free(&t);
        free_faces(small);
    }
    if (seconds) *seconds = total;
    return ok;
}

/* The environment the parameters pick: the sky's cube, the faces the
 * lab's maps start from, your texels and coefficients of them, and the
 * directional light of the comparison. */
static bool load_env(app_t *app) {
    if (!env_lab_cube(app, "env", 4096, SKY_SIZE, &state.env, &state.env_cube)) return false;
    state.env_shown = par_i(app_params(app), "env"); /* the sky shows it now: not tried again every frame */
    img_t big[6] = {{0}}, faces[6] = {{0}};
    sh_texels_t t = {0};
    bool ok = env_to_cube(&state.env, SKY_SIZE, big) && lab11_downsample(big, LAB11_GLOSSY_SIZE, faces) &&
              lab11_texels(faces, &t);
    free_faces(big);
    if (!ok) {
        free_faces(faces);
        sh_texels_free(&t);
        return false;
    }
    free_faces(state.faces);
    memcpy(state.faces, faces, sizeof faces);
    project_sh(&t, SH_MAX_BANDS, &state.sh);
    sh_texels_free(&t);
    state.generation++;
    /* The light comes from the brightest of the environment's texels
     * averaged to 16 x 16 per face (the sun, where there is one). */
    img_t coarse[6] = {{0}};
    glm_vec3_copy((vec3){0, 1, 0}, state.light_dir);
    if (lab11_downsample(state.faces, 16, coarse)) {
        float best = -1.0f;
        for (int f = 0; f < 6; f++)
            for (int y = 0; y < 16; y++)
                for (int x = 0; x < 16; x++)
                    if (luminance(img_px(&coarse[f], x, y)) > best) {
                        best = luminance(img_px(&coarse[f], x, y));
                        texel_dir(f, 16, x, y, state.light_dir);
                    }
    }
    free_faces(coarse);
    return true;
}

/* The maps, made again when what they depend on changed. */
static bool update_maps(app_t *app) {
    par_set_t *p = app_params(app);
    int threads = par_i(p, "threads");
    int key[3] = {state.generation, lab11_input_size(app), lab11_map_size(app)};
    if (memcmp(key, state.map_key, sizeof key) != 0) {
        img_t small[6] = {{0}}, map[6] = {{0}};
        sh_texels_t t = {0};
        tex_t cube = {0};
        bool ok = lab11_downsample(state.faces, key[1], small) && lab11_texels(small, &t) &&
                  lab11_irradiance_map(app, &t, key[2], threads, false, map, &state.map_seconds) &&
                  env_cube_upload(&cube, map);
        free_faces(small);
        sh_texels_free(&t);
        memcpy(state.map_key, key, sizeof key); /* a failure is not tried again every frame */
        if (!ok) {
            free_faces(map);
            return false;
        }
        free_faces(state.irradiance);
        memcpy(state.irradiance, map, sizeof map);
        tex_destroy(&state.irradiance_cube);
        state.irradiance_cube = cube;
        state.irradiance_peak = 0.0f;
        for (int f = 0; f < 6; f++)
            for (int i = 0; i < key[2] * key[2]; i++)
                state.irradiance_peak = fmaxf(state.irradiance_peak, luminance(map[f].data + 3 * i));
        /* The light's strength: the irradiance where a surface faces it. */
        env_faces_lookup(state.irradiance, state.light_dir, state.light_e);
    }
    if (state.glossy_key != state.generation) {
        img_t levels[LAB11_GLOSSY_LEVELS][6];
        memset(levels, 0, sizeof levels);
        tex_t cube = {0};
        bool ok = lab11_glossy_chain(app, state.faces, threads, false, levels, &state.glossy_seconds) &&
                  env_cube_upload_levels(&cube, (const img_t(*)[6])levels, LAB11_GLOSSY_LEVELS);
        state.glossy_key = state.generation; /* a failure is not tried again every frame */
        if (!ok) {
            for (int k = 0; k < LAB11_GLOSSY_LEVELS; k++) free_faces(levels[k]);
            return false;
        }
        for (int k = 0; k < LAB11_GLOSSY_LEVELS; k++) free_faces(state.glossy[k]);
        memcpy(state.glossy, levels, sizeof levels);
        tex_destroy(&state.glossy_cube);
        state.glossy_cube = cube;
    }
    return true;
}

/* The irradiance's coefficients for the `sh` method: A_l L_lm by your
 * cosine_band(), `bands` of them, windowed when asked. */
static void bands_irradiance(app_t *app, const sh_rgb_t *l, sh_rgb_t *e) {
    par_set_t *p = app_params(app);
    *e = *l;
    e->bands = par_i(p, "bands");
    for (int b = 0; b < SH_MAX_BANDS; b++)
        for (int m = -b; m <= b; m++)
            for (int c = 0; c < 3; c++) e->c[SH_INDEX(b, m)][c] *= b < e->bands ? cosine_band(b) : 0.0f;
    if (par_b(p, "window")) sh_window_hann(e, e->bands + 1);
}

/* ---- the objects --------------------------------------------------------------------- */

/* objects.frag for a method and kind (init compiles the first, so that an
 * error in irradiance.glsl stops the lab at once); NULL when it does not
 * compile. */
static const shd_t *objects_program(app_t *app, int method, int kind) {
    return app_variant(app, &state.objects_progs, "#define LAB11_METHOD %d\n#define OBJ_KIND %d\n", method, kind);
}

/* Binds and sets up the program for one kind of object. */
static const shd_t *use_objects_program(app_t *app, const lab11_draw_t *d, int kind) {
    par_set_t *p = app_params(app);
    const shd_t *s = objects_program(app, par_i(p, "method"), kind);
    if (!s) return NULL;
    const sh_rgb_t *l = d->sh ? d->sh : &state.sh;
    sh_rgb_t e;
    bands_irradiance(app, l, &e);
    shd_use(s);
    shd_set_int(s, "u_irradiance", 0);
    shd_set_int(s, "u_glossy", 1);
    glUniform3fv(glGetUniformLocation(s->id, "u_sh"), 9, &l->c[0][0]);
    glUniform3fv(glGetUniformLocation(s->id, "u_sh_e"), 25, &e.c[0][0]);
    shd_set_int(s, "u_sh_count", e.bands * e.bands);
    shd_set_mat4(s, "u_view_proj", (const float *)d->camera->view_proj);
    shd_set_vec3(s, "u_eye", d->camera->eye);
    shd_set_float(s, "u_roughness", par_f(p, "roughness"));
    shd_set_int(s, "u_lighting", d->lighting >= 0 ? d->lighting : par_i(p, "lighting"));
    shd_set_vec3(s, "u_light_dir", state.light_dir);
    shd_set_vec3(s, "u_light_e", state.light_e);
    shd_set_int(s, "u_output", d->output);
    shd_set_float(s, "u_range", fmaxf(par_f(p, "range") * 0.01f * state.irradiance_peak, 1e-6f));
    env_display_uniforms(s, par_f(p, "exposure"), ENV_TONEMAP_FILMIC);
    return s;
}

void lab11_draw_objects(app_t *app, const lab11_draw_t *d) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    tex_bind(d->irradiance ? d->irradiance : &state.irradiance_cube, 0);
    tex_bind(d->glossy ? d->glossy : &state.glossy_cube, 1);
    /* The objects by kind: one program each. */
    for (int kind = 0; kind < KINDS; kind++) {
        const shd_t *s = NULL;
        for (int k = 0; k < state.scene.count; k++) {
            int wanted = d->output > OUTPUT_RADIANCE   ? KIND_DEBUG
                         : lab11_object_glossy(app, k) ? KIND_GLOSSY
                                                       : KIND_MATTE;
            if (wanted != kind) continue;
            if (!s && !(s = use_objects_program(app, d, kind))) break;
            scene_draw_object(&state.scene.objects[k], s);
        }
    }
    glDisable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    for (int unit = 1; unit >= 0; unit--) {
        glActiveTexture(GL_TEXTURE0 + (GLenum)unit);
        glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
    }
}

static void draw_sky(app_t *app, const float *inv_view_proj) {
    env_sky_draw(&state.sky, &(env_sky_draw_t){.cube = &state.env_cube,
                                               .inv_view_proj = inv_view_proj,
                                               .exposure = par_f(app_params(app), "exposure"),
                                               .tonemap = ENV_TONEMAP_FILMIC});
}

/* ---- the CPU-drawn views ------------------------------------------------------------- */

/* Six faces unfolded into a horizontal cross (4n x 3n), each texel put
 * where env_cross_uv says; `color` turns a texel's value into what is
 * shown. The cells outside the cross stay dark. */
static bool cross_image(const img_t faces[6], void (*color)(const float *in, float *out, const void *user),
                        const void *user, img_t *out) {
    int n = faces[0].width;
    if (!img_alloc(out, 4 * n, 3 * n, 3)) return false;
    for (int i = 0; i < 4 * n * 3 * n * 3; i++) out->data[i] = 0.08f;
    for (int f = 0; f < 6; f++)
        for (int y = 0; y < n; y++)
            for (int x = 0; x < n; x++) {
                vec2 uv;
                env_cross_uv(ENV_CROSS_H, f, (vec2){((float)x + 0.5f) / (float)n, 1.0f - ((float)y + 0.5f) / (float)n},
                             uv);
                int cx = (int)floorf(uv[0] * 4.0f * (float)n), cy = (int)floorf(uv[1] * 3.0f * (float)n);
                if (cx < 0 || cy < 0 || cx >= 4 * n || cy >= 3 * n) continue;
                color(img_px(&faces[f], x, y), img_px(out, cx, cy), user);
            }
    return true;
}

static void show_radiance(const float *in, float *out, const void *user) {
    env_display(in, *(const float *)user, ENV_TONEMAP_FILMIC, out);
}
/* Irradiance shown as the radiance of a white matte surface, E / pi. */
static void show_irradiance(const float *in, float *out, const void *user) {
    vec3 r = {in[0] / PI, in[1] / PI, in[2] / PI};
    env_display(r, *(const float *)user, ENV_TONEMAP_FILMIC, out);
}
/* A signed value (the luminance of `in`) in units of *user, as diverging heat. */
static void show_signed(const float *in, float *out, const void *user) {
    dbg_cmap(DBG_CMAP_DIVERGING, 0.5f + 0.5f * luminance(in) / *(const float *)user, out);
}

/* Uploads an image into panel k (a float texture, nearest). */
static bool upload_panel(int k, const img_t *img) {
    tex_destroy(&state.panels[k]);
    return tex_create(&state.panels[k], &(tex_desc_t){.kind = TEX_2D,
                                                      .width = img->width,
                                                      .height = img->height,
                                                      .format = GL_RGB32F,
                                                      .nearest = true,
                                                      .image = img});
}

static void draw_panel(app_t *app, int k, dbg_rect_t r) {
    dbg_draw_texture(app_dbg(app), &state.panels[k], &(dbg_tex_view_t){.mode = DBG_TEX_COLOR, .rect = r});
}

/* The name of the SH reconstruction the views compare: SH9, or the `sh`
 * method's bands. */
static void sh_name(app_t *app, char *out, size_t size) {
    par_set_t *p = app_params(app);
    if (par_i(p, "method") == METHOD_SH)
        snprintf(out, size, "SH, %d bands%s", par_i(p, "bands"), par_b(p, "window") ? ", windowed" : "");
    else
        snprintf(out, size, "SH9");
}

/* The SH reconstruction of the irradiance at the map's texels: your
 * irradiance_sh9(), or with the `sh` method the bands through your
 * cosine_band(); and its error against the map (luminance, in % of the
 * map's peak: the mean weighted by solid angle, and the largest). */
static bool sh_faces(app_t *app, img_t out[6]) {
    int n = state.irradiance[0].width;
    bool bands = par_i(app_params(app), "method") == METHOD_SH;
    sh_rgb_t e;
    bands_irradiance(app, &state.sh, &e);
    double sum = 0.0, weight = 0.0, worst = 0.0;
    for (int f = 0; f < 6; f++) {
        if (!img_alloc(&out[f], n, n, 3)) return false;
        for (int y = 0; y < n; y++)
            for (int x = 0; x < n; x++) {
                vec3 d;
                float *o = img_px(&out[f], x, y);
                texel_dir(f, n, x, y, d);
                if (bands)
                    sh_eval(&e, d, o);
                else
                    irradiance_sh9(&state.sh, d, o);
                double err = fabs(luminance(o) - luminance(img_px(&state.irradiance[f], x, y))),
                       dw = env_texel_solid_angle(n, x, y);
                sum += err * dw, weight += dw, worst = fmax(worst, err);
            }
    }
    double peak = state.irradiance_peak > 0 ? state.irradiance_peak : 1.0;
    state.sh_mean = 100.0 * sum / weight / peak, state.sh_worst = 100.0 * worst / peak;
    return true;
}

/* The maps, the difference and the glossy chain as crosses, in panels 0..8. */
static bool update_panels(app_t *app) {
    par_set_t *p = app_params(app);
    char key[160];
    float exposure = par_f(p, "exposure"), range = par_f(p, "range");
    char method[64];
    sh_name(app, method, sizeof method);
    snprintf(key, sizeof key, "%d %d %d %d %g %g %s", state.generation, state.map_key[1], state.map_key[2],
             state.glossy_key, exposure, range, method);
    if (!strcmp(key, state.panel_key)) return true;
    img_t sh9[6] = {{0}}, diff[6] = {{0}}, img = {0};
    bool ok = sh_faces(app, sh9);
    int n = state.irradiance[0].width;
    for (int f = 0; f < 6 && ok; f++) {
        ok = img_alloc(&diff[f], n, n, 3);
        for (int i = 0; ok && i < n * n * 3; i++) diff[f].data[i] = sh9[f].data[i] - state.irradiance[f].data[i];
    }
    float scale = fmaxf(range * 0.01f * state.irradiance_peak, 1e-9f);
    ok = ok && cross_image(state.faces, show_radiance, &exposure, &img) && upload_panel(0, &img);
    img_free(&img);
    ok = ok && cross_image(state.irradiance, show_irradiance, &exposure, &img) && upload_panel(1, &img);
    img_free(&img);
    ok = ok && cross_image(sh9, show_irradiance, &exposure, &img) && upload_panel(2, &img);
    img_free(&img);
    ok = ok && cross_image(diff, show_signed, &scale, &img) && upload_panel(3, &img);
    img_free(&img);
    for (int k = 1; k < LAB11_GLOSSY_LEVELS && ok; k++) {
        ok = cross_image(state.glossy[k], show_radiance, &exposure, &img) && upload_panel(3 + k, &img);
        img_free(&img);
    }
    free_faces(sh9);
    free_faces(diff);
    if (ok) snprintf(state.panel_key, sizeof state.panel_key, "%s", key);
    return ok;
}

/* A w x h rectangle of the given aspect, centred in the cell. */
static dbg_rect_t fit(dbg_rect_t cell, float aspect) {
    int w = cell.w, h = (int)((float)w / aspect);
    if (h > cell.h) h = cell.h, w = (int)((float)h * aspect);
    return (dbg_rect_t){cell.x + (cell.w - w) / 2, cell.y + (cell.h - h) / 2, w, h};
}

static void label(app_t *app, dbg_rect_t r, const char *text) { say(app, r.x, r.y - 22, 1.4f, (vec3){1, 1, 1}, text); }

static void draw_maps(app_t *app, int w, int h) {
    char method[64];
    sh_name(app, method, sizeof method);
    const char *const names[3] = {"environment", "irradiance, brute force", method};
    for (int k = 0; k < 3; k++) {
        dbg_rect_t r = fit((dbg_rect_t){12 + k * (w - 24) / 3, 60, (w - 24) / 3 - 12, h - 140}, 4.0f / 3.0f);
        draw_panel(app, k, r);
        label(app, r, names[k]);
    }
    char text[160];
    snprintf(text, sizeof text, "irradiance shown as E / pi; brute force: %d texels in, 6 x %d x %d out, %.2f s",
             6 * state.map_key[1] * state.map_key[1], state.map_key[2], state.map_key[2], state.map_seconds);
    say(app, 12, h - 40, 1.4f, (vec3){0.8f, 0.8f, 0.8f}, text);
}

static void draw_difference(app_t *app, int w, int h) {
    float range = par_f(app_params(app), "range");
    dbg_rect_t r = fit((dbg_rect_t){12, 60, w - 24, h - 150}, 4.0f / 3.0f);
    draw_panel(app, 3, r);
    char method[64], text[160];
    sh_name(app, method, sizeof method);
    snprintf(text, sizeof text, "%s - brute force (luminance)", method);
    label(app, r, text);
    snprintf(text, sizeof text, "mean |error| %.2f %%, max %.2f %% of the peak", state.sh_mean, state.sh_worst);
    say(app, 12, h - 40, 1.4f, (vec3){1, 1, 1}, text);
    dbg_legend(app_dbg(app), (dbg_rect_t){w - 300, h - 50, 260, 14}, DBG_CMAP_DIVERGING, -range, range,
               "SH - brute force, %");
}

static void draw_glossy(app_t *app, int w, int h) {
    int cols = 3, cw = (w - 24) / cols, ch = (h - 60) / 2;
    for (int k = 0; k < LAB11_GLOSSY_LEVELS; k++) {
        dbg_rect_t r = fit((dbg_rect_t){12 + (k % cols) * cw, 50 + (k / cols) * ch, cw - 16, ch - 40}, 4.0f / 3.0f);
        draw_panel(app, k == 0 ? 0 : 3 + k, r);
        char text[96];
        if (k == 0)
            snprintf(text, sizeof text, "0: environment (%d)", LAB11_GLOSSY_SIZE);
        else
            snprintf(text, sizeof text, "%d: s = %g (%d)", k, lab11_glossy_exponent(k), LAB11_GLOSSY_SIZE >> k);
        label(app, r, text);
    }
    char text[96];
    snprintf(
        text, sizeof text, "prefiltered in %.2f s; roughness %.2f reads level %.2f", state.glossy_seconds,
        par_f(app_params(app), "roughness"),
        (double)fminf(
            fmaxf(5.0f - 0.5f * log2f(fmaxf(2.0f / fmaxf(powf(par_f(app_params(app), "roughness"), 2.0f), 1e-8f) - 2.0f,
                                            1e-8f)),
                  0.0f),
            5.0f));
    say(app, 12, h - 28, 1.4f, (vec3){0.8f, 0.8f, 0.8f}, text);
}

/* The coefficients as bars (red, green, blue per coefficient), and the
 * nine basis functions on spheres seen from +z (warm: positive, blue:
 * negative). */
static void draw_coefficients(app_t *app, int w, int h) {
    dbg_t *dbg = app_dbg(app);
    static const char *const names[9] = {"L00", "L1-1", "L10", "L11", "L2-2", "L2-1", "L20", "L21", "L22"};
    static const float rgb[3][3] = {{0.9f, 0.25f, 0.2f}, {0.3f, 0.8f, 0.3f}, {0.3f, 0.45f, 0.95f}};
    float top = 0.0f;
    for (int k = 0; k < 9; k++)
        for (int c = 0; c < 3; c++) top = fmaxf(top, fabsf(state.sh.c[k][c]));
    top = top > 0 ? top : 1.0f;
    int x0 = 30, y0 = 80, pw = w / 2 - 60, ph = h - 180, zero = y0 + ph / 2;
    say(app, x0, 40, 1.5f, (vec3){1, 1, 1}, "L_lm: red, green, blue");
    dbg_fill(dbg, (dbg_rect_t){x0, zero, pw, 1}, (vec4){0.6f, 0.6f, 0.6f, 1});
    for (int k = 0; k < 9; k++) {
        int gx = x0 + k * pw / 9;
        for (int c = 0; c < 3; c++) {
            int bar = (int)(0.5f * (float)ph * state.sh.c[k][c] / top), bx = gx + 4 + c * (pw / 9 - 8) / 3;
            dbg_rect_t r = bar >= 0 ? (dbg_rect_t){bx, zero - bar, (pw / 9 - 8) / 3, bar}
                                    : (dbg_rect_t){bx, zero, (pw / 9 - 8) / 3, -bar};
            dbg_fill(dbg, r, (vec4){rgb[c][0], rgb[c][1], rgb[c][2], 1});
        }
        say(app, gx + 2, y0 + ph + 10, 1.25f, (vec3){1, 1, 1}, names[k]);
    }
    char text[64];
    snprintf(text, sizeof text, "bars to +-%.3g", (double)top);
    say(app, x0, y0 + ph + 36, 1.2f, (vec3){0.8f, 0.8f, 0.8f}, text);
    /* The basis on discs, band by band. */
    int cell = (h - 140) / 3 < (w / 2 - 100) / 5 ? (h - 140) / 3 : (w / 2 - 100) / 5;
    say(app, w / 2 + 20, 40, 1.5f, (vec3){1, 1, 1}, "basis Y_lm (orange +, blue -)");
    if (!state.panels[PANEL_BASIS].id) {
        enum { S = 64 };
        img_t disc = {0};
        if (!img_alloc(&disc, 5 * S, 3 * S, 3)) return;
        for (int i = 0; i < 5 * S * 3 * S * 3; i++) disc.data[i] = 0.08f;
        for (int l = 0; l < 3; l++)
            for (int m = -l; m <= l; m++)
                for (int y = 0; y < S; y++)
                    for (int x = 0; x < S; x++) {
                        /* A disc of 0.85 the cell, so that neighbours do not touch. */
                        float u = (2.0f * ((float)x + 0.5f) / S - 1.0f) / 0.85f,
                              v = (1.0f - 2.0f * ((float)y + 0.5f) / S) / 0.85f;
                        if (u * u + v * v > 1.0f) continue;
                        float ys[9];
                        sh_basis((vec3){u, v, sqrtf(1.0f - u * u - v * v)}, 3, ys);
                        /* Each function at full contrast: over its own largest value. */
                        static const float peak[9] = {0.282095f, 0.488603f, 0.488603f, 0.488603f, 0.546274f,
                                                      0.546274f, 0.630783f, 0.546274f, 0.546274f};
                        float value = ys[SH_INDEX(l, m)] / peak[SH_INDEX(l, m)],
                              *o = img_px(&disc, (m + 2) * S + x, l * S + y);
                        float a = fminf(fabsf(value), 1.0f);
                        o[0] = value > 0 ? a : 0.1f * a, o[1] = value > 0 ? 0.55f * a : 0.45f * a,
                        o[2] = value > 0 ? 0.1f * a : a;
                    }
        upload_panel(PANEL_BASIS, &disc);
        img_free(&disc);
    }
    draw_panel(app, PANEL_BASIS, (dbg_rect_t){w / 2 + 80, 70, 5 * cell, 3 * cell});
    for (int l = 0; l < 3; l++) {
        snprintf(text, sizeof text, "l = %d", l);
        say(app, w / 2 + 24, 70 + l * cell + cell / 2 - 8, 1.3f, (vec3){0.9f, 0.9f, 0.9f}, text);
    }
}

/* ---- frames -------------------------------------------------------------------------- */

static void draw_objects_view(app_t *app, const app_camera_t *c, int output, int lighting, bool sky) {
    lab11_draw_objects(app, &(lab11_draw_t){.camera = c, .output = output, .lighting = lighting});
    if (sky) draw_sky(app, (const float *)c->inv_view_proj);
}

/* The slide's two pictures: the left half under the directional light,
 * the right under the environment, each through a camera that keeps the
 * whole view's width. */
static void draw_light_vs_env(app_t *app, int w, int h) {
    const app_camera_t *c = app_camera(app);
    app_camera_t half = *c;
    cam_t *cam = app_cam(app);
    float fov = cam->fov_y > 0 ? cam->fov_y : 45.0f, aspect = 0.5f * (float)w / (float)(h > 0 ? h : 1);
    float wide = 2.0f * atanf(2.0f * tanf(glm_rad(fov) * 0.5f));
    glm_perspective(wide, aspect, c->znear, c->zfar, half.proj);
    glm_mat4_mul(half.proj, half.view, half.view_proj);
    glm_mat4_inv(half.view_proj, half.inv_view_proj);
    for (int side = 0; side < 2; side++) {
        glViewport(side * w / 2, 0, w / 2, h);
        draw_objects_view(app, &half, OUTPUT_DISPLAY, side == 0 ? LIGHTING_DIRECTIONAL : LIGHTING_ENVIRONMENT, side);
    }
    glViewport(0, 0, w, h);
    dbg_fill(app_dbg(app), (dbg_rect_t){w / 2 - 1, 0, 2, h}, (vec4){1, 1, 1, 1});
    say(app, 12, 12, 1.5f, (vec3){1, 1, 1}, "one directional light");
    say(app, w / 2 + 12, 12, 1.5f, (vec3){1, 1, 1}, "the environment");
}

static bool init(app_t *app) {
    memset(&state, 0, sizeof state);
    state.objects_progs.vs = "world.vert";
    state.objects_progs.fs = "objects.frag";
    state.env_shown = -1;
    if (!app_build_scene(app, &state.scene)) return false;
    return objects_program(app, par_i(app_params(app), "method"), KIND_MATTE) &&
           app_shader(app, &state.sky.prog, "env_sky.vert", "env_sky.frag", NULL) &&
           load_env(app); /* the maps are made by the first frame */
}

static void frame(app_t *app) {
    par_set_t *p = app_params(app);
    if (!app_env_path(app) && par_i(p, "env") != state.env_shown && !load_env(app))
        log_error("the environment could not be loaded; the last one stays");
    if (!update_maps(app)) log_error("the maps could not be made; the last ones stay");
    app_bind_target(app);
    int w, h;
    app_size(app, &w, &h);
    const app_camera_t *c = app_camera(app);
    if (app_baseline_begin(app)) { /* what the ratios of --bench refer to: the objects under one light */
        draw_objects_view(app, c, OUTPUT_DISPLAY, LIGHTING_DIRECTIONAL, false);
        app_baseline_end(app);
    }
    int view = app_view(app);
    glClearColor(0.05f, 0.05f, 0.07f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (view == VIEW_MAPS || view == VIEW_DIFFERENCE || view == VIEW_GLOSSY) {
        if (!update_panels(app)) log_error("the unfolded cubes could not be drawn");
        if (view == VIEW_MAPS) draw_maps(app, w, h);
        if (view == VIEW_DIFFERENCE) draw_difference(app, w, h);
        if (view == VIEW_GLOSSY) draw_glossy(app, w, h);
        return;
    }
    if (view == VIEW_COEFFICIENTS) {
        draw_coefficients(app, w, h);
        return;
    }
    if (view == VIEW_LIGHT_VS_ENV) {
        draw_light_vs_env(app, w, h);
        return;
    }
    static const int outputs[] = {[VIEW_FINAL] = OUTPUT_DISPLAY,
                                  [VIEW_NORMALS] = OUTPUT_NORMAL_COLOR,
                                  [VIEW_IRRADIANCE] = OUTPUT_IRRADIANCE_DISPLAY,
                                  [VIEW_OBJECT_ERROR] = OUTPUT_SH_ERROR};
    app_pass_begin(app, "objects");
    lab11_draw_objects(app, &(lab11_draw_t){.camera = c, .output = outputs[view], .lighting = -1});
    app_pass_end(app);
    if (view == VIEW_FINAL) {
        app_pass_begin(app, "sky box");
        draw_sky(app, (const float *)c->inv_view_proj);
        app_pass_end(app);
    }
    if (view == VIEW_OBJECT_ERROR) {
        float range = par_f(p, "range");
        dbg_legend(app_dbg(app), (dbg_rect_t){w - 300, h - 50, 260, 14}, DBG_CMAP_DIVERGING, -range, range,
                   "SH - map, % of the map's peak");
    }
    /* Which irradiance the objects show. */
    char text[128];
    if (par_i(p, "method") == METHOD_MAP)
        snprintf(text, sizeof text, "irradiance map (brute force)");
    else
        sh_name(app, text, sizeof text);
    if (view != VIEW_NORMALS) say(app, 12, h - 30, 1.4f, (vec3){1, 1, 1}, text);
}

/* ---- --report: the error of SH9 on each map, and what each method costs -------------- */

/* SH9's error against the brute force at the texels of a map of the given
 * size (solid-angle weighted mean, and max), in % of the brute force's
 * peak luminance; both from the lab's 64 x 64 faces through your code. */
static void sh9_error(app_t *app, int size, double *mean, double *worst) {
    sh_texels_t t = {0};
    img_t map[6] = {{0}};
    *mean = *worst = -1.0;
    if (lab11_texels(state.faces, &t) && lab11_irradiance_map(app, &t, size, 0, true, map, NULL)) {
        double sum = 0.0, weight = 0.0, peak = 0.0, top = 0.0;
        for (int f = 0; f < 6; f++)
            for (int y = 0; y < size; y++)
                for (int x = 0; x < size; x++) {
                    vec3 d, e9;
                    texel_dir(f, size, x, y, d);
                    irradiance_sh9(&state.sh, d, e9);
                    double e = luminance(img_px(&map[f], x, y)), err = fabs(luminance(e9) - e),
                           dw = env_texel_solid_angle(size, x, y);
                    sum += err * dw, weight += dw, top = fmax(top, err), peak = fmax(peak, e);
                }
        *mean = 100.0 * sum / weight / peak, *worst = 100.0 * top / peak;
    }
    sh_texels_free(&t);
    free_faces(map);
}

/* The faces averaged to `size` from the environment's 256 x 256 ones. */
static bool faces_at(int size, img_t out[6]) {
    img_t big[6] = {{0}};
    bool ok = env_to_cube(&state.env, SKY_SIZE, big) && lab11_downsample(big, size, out);
    free_faces(big);
    return ok;
}

/* Seconds for the brute-force map of `out` x `out` from `in` x `in` faces
 * on `threads` threads (the best of three), and for SH9 at equal output:
 * the projection of the same input and the evaluation at every output
 * texel. */
static void costs(app_t *app, int in, int out, int threads, double *brute, double *sh9) {
    img_t faces[6] = {{0}}, map[6] = {{0}};
    sh_texels_t t = {0};
    *brute = *sh9 = -1.0;
    if (!faces_at(in, faces) || !lab11_texels(faces, &t)) goto done;
    for (int run = 0; run < 3; run++) {
        double s = 0.0;
        free_faces(map);
        if (!lab11_irradiance_map(app, &t, out, threads, true, map, &s)) goto done;
        *brute = run == 0 || s < *brute ? s : *brute;
    }
    for (int run = 0; run < 3; run++) {
        double t0 = app_clock_seconds();
        sh_rgb_t l;
        project_sh(&t, 3, &l);
        float sink = 0.0f;
        for (int f = 0; f < 6; f++)
            for (int y = 0; y < out; y++)
                for (int x = 0; x < out; x++) {
                    vec3 d, e;
                    texel_dir(f, out, x, y, d);
                    irradiance_sh9(&l, d, e);
                    sink += e[1];
                }
        double s = app_clock_seconds() - t0 + (sink == -1.0f ? 1.0 : 0.0); /* keeps the loop */
        *sh9 = run == 0 || s < *sh9 ? s : *sh9;
    }
done:
    free_faces(faces);
    free_faces(map);
    sh_texels_free(&t);
}

/* The same sum as a plain scalar loop in double over interleaved texels:
 * what one texel pair costs without the vectorised layout. */
static double plain_loop_ns(void) {
    enum { IN = 6 * 32 * 32, OUT = 6 * 16 * 16 };
    double *tex = malloc(sizeof(double) * 6 * IN);
    if (!tex) return -1.0;
    for (int k = 0; k < IN; k++) {
        double d[3] = {sin(k * 0.37), cos(k * 0.11), sin(k * 0.53)}, l = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        for (int c = 0; c < 3; c++) tex[6 * k + c] = d[c] / l, tex[6 * k + 3 + c] = 1e-3 * (c + 1);
    }
    double t0 = app_clock_seconds(), sink = 0.0;
    for (int o = 0; o < OUT; o++) {
        double n[3] = {sin(o * 0.7), cos(o * 0.3), 0.5}, e[3] = {0, 0, 0};
        for (int k = 0; k < IN; k++) {
            double c = n[0] * tex[6 * k] + n[1] * tex[6 * k + 1] + n[2] * tex[6 * k + 2];
            if (c > 0)
                for (int ch = 0; ch < 3; ch++) e[ch] += c * tex[6 * k + 3 + ch];
        }
        sink += e[0] + e[1] + e[2];
    }
    double ns = (app_clock_seconds() - t0) * 1e9 / ((double)IN * OUT);
    free(tex);
    return sink == -1.0 ? 0.0 : ns;
}

static void report(app_t *app, FILE *out) {
    par_set_t *p = app_params(app);
    int env = par_find(p, "env");
    fprintf(out, "| environment | SH9 - brute force: mean | max |\n|---|---|---|\n");
    for (int m = 0; m < ENV_SHIPPED_COUNT && !app_env_path(app); m++) {
        float v[3] = {(float)m, 0, 0};
        par_set_value(p, env, v);
        if (!load_env(app)) continue;
        double mean, worst;
        sh9_error(app, 32, &mean, &worst);
        fprintf(out, "| %s | %.2f %% | %.2f %% |\n", p->defs[env].items[m], mean, worst);
    }
    fprintf(out, "\nPer cent of the brute force's peak (luminance), over the texels of a 6 x 32 x 32 map, the mean "
                 "weighted by solid angle; both from the same 6 x 64 x 64 faces.\n\n");
    fprintf(out, "| input -> map | threads | brute force | ns per texel pair | SH9 (project + evaluate) | ratio |\n");
    fprintf(out, "|---|---|---|---|---|---|\n");
    static const int sizes[5][2] = {{32, 32}, {64, 32}, {128, 32}, {64, 64}, {128, 64}};
    for (int k = 0; k < 5; k++)
        for (int threads = 1; threads <= 2; threads++) {
            if (k >= 2 && threads == 1) continue; /* the larger ones on two threads only */
            double brute, sh9;
            costs(app, sizes[k][0], sizes[k][1], threads, &brute, &sh9);
            double pairs = 36.0 * sizes[k][0] * sizes[k][0] * sizes[k][1] * sizes[k][1];
            fprintf(out, "| 6 x %d^2 -> 6 x %d^2 | %d | %.3f s | %.2f | %.2f ms | %.0f x |\n", sizes[k][0], sizes[k][1],
                    threads, brute, brute * 1e9 / pairs * threads, sh9 * 1e3, brute / sh9);
        }
    fprintf(out,
            "\nns per texel pair is per thread (time x threads / pairs). The same sum as a plain scalar loop "
            "in double over interleaved texels costs %.2f ns per pair here.\n",
            plain_loop_ns());
}

static void cleanup(app_t *app) {
    (void)app;
    scene_destroy(&state.scene);
    app_variants_destroy(&state.objects_progs);
    env_sky_destroy(&state.sky);
    env_free(&state.env);
    tex_destroy(&state.env_cube);
    tex_destroy(&state.irradiance_cube);
    tex_destroy(&state.glossy_cube);
    for (int k = 0; k < PANELS; k++) tex_destroy(&state.panels[k]);
    free_faces(state.faces);
    free_faces(state.irradiance);
    for (int k = 0; k < LAB11_GLOSSY_LEVELS; k++) free_faces(state.glossy[k]);
}

LAB_MAIN(.init = init, .frame = frame, .cleanup = cleanup, .report = report);
