/* env — loading, checking and showing environment maps (env.h). The
 * mappings between layouts are lab 08's answers and live apart, in
 * env_reference.c. */
#include "shadelab/env.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "shadelab/app.h"
#include "shadelab/gl.h"
#include "shadelab/log.h"
#include "shadelab/mesh.h"

/* ---- layouts -------------------------------------------------------------------- */

static const char *const layout_names[ENV_LAYOUT_COUNT] = {"auto", "latlong", "ball", "angular", "cross_h", "cross_v"};

const char *const env_shipped[ENV_SHIPPED_COUNT] = {"courtyard", "sunrise", "interior", "studio", "night"};

const char *env_layout_name(env_layout_t layout) {
    return layout >= 0 && layout < ENV_LAYOUT_COUNT ? layout_names[layout] : "?";
}

bool env_layout_parse(const char *name, env_layout_t *layout) {
    for (int i = 0; i < ENV_LAYOUT_COUNT; i++)
        if (name && !strcmp(name, layout_names[i])) {
            *layout = (env_layout_t)i;
            return true;
        }
    return false;
}

/* Whether width x height has the shape of layout. */
static bool shape_fits(env_layout_t layout, int w, int h) {
    switch (layout) {
    case ENV_LATLONG: return w == 2 * h;
    case ENV_BALL:
    case ENV_ANGULAR: return w == h;
    case ENV_CROSS_H: return w % 4 == 0 && 3 * w == 4 * h;
    case ENV_CROSS_V: return h % 4 == 0 && 3 * h == 4 * w;
    default: return false;
    }
}

static const char *const accepted =
    "2:1 (lat-long), square (mirror ball, or angular with --env-layout angular), 4:3 (horizontal cube cross) or "
    "3:4 (vertical cube cross)";

bool env_layout_infer(int w, int h, env_layout_t requested, env_layout_t *layout, char *why, size_t size) {
    if (w <= 0 || h <= 0) {
        snprintf(why, size, "the image is empty (%dx%d)", w, h);
        return false;
    }
    if (requested != ENV_AUTO) {
        if (shape_fits(requested, w, h)) {
            *layout = requested;
            return true;
        }
        snprintf(why, size,
                 "a %dx%d image is not a %s map; the layouts' shapes are %s: leave out --env-layout, or "
                 "name the layout the image has",
                 w, h, env_layout_name(requested), accepted);
        return false;
    }
    static const env_layout_t order[] = {ENV_LATLONG, ENV_BALL, ENV_CROSS_H, ENV_CROSS_V};
    for (size_t i = 0; i < sizeof order / sizeof order[0]; i++)
        if (shape_fits(order[i], w, h)) {
            *layout = order[i];
            return true;
        }
    snprintf(why, size, "a %dx%d image has no environment map's shape: it must be %s (crop or resample it)", w, h,
             accepted);
    return false;
}

/* ---- loading ------------------------------------------------------------------------ */

/* Halves an image (2x2 box filter; an odd last row or column is dropped). */
static bool halve(img_t *img) {
    img_t out;
    if (!img_box_downsample(img, 2, &out)) return false;
    img_free(img);
    *img = out;
    return true;
}

bool env_from_image(env_image_t *env, const img_t *src, env_layout_t layout, const char *what, int max_size) {
    memset(env, 0, sizeof *env);
    char why[256];
    if (!env_layout_infer(src->width, src->height, layout, &env->layout, why, sizeof why)) {
        log_error("%s: %s", what, why);
        return false;
    }
    /* RGB: grey (and grey + alpha) replicated, alpha dropped. */
    if (!img_alloc(&env->img, src->width, src->height, 3)) return false;
    size_t n = (size_t)src->width * (size_t)src->height;
    long nonfinite = 0;
    for (size_t i = 0; i < n; i++) {
        const float *p = src->data + i * (size_t)src->channels;
        float *q = env->img.data + 3 * i;
        bool negative = false;
        int sources = src->channels >= 3 ? 3 : 1; /* grey (and grey + alpha): channel 0 for all three */
        for (int c = 0; c < sources; c++) nonfinite += !isfinite(p[c]);
        for (int c = 0; c < 3; c++) {
            float v = p[sources == 3 ? c : 0];
            if (!isfinite(v)) v = 0;
            if (v < 0) negative = true, v = 0;
            q[c] = v;
        }
        env->negatives += negative;
    }
    if (nonfinite) {
        log_error("%s: %ld texel channel%s NaN or infinite: an environment's radiance must be finite (repair the file, "
                  "e.g. clamp it in an image editor, or choose another map)",
                  what, nonfinite, nonfinite == 1 ? " is" : "s are");
        env_free(env);
        return false;
    }
    if (env->negatives)
        log_info("%s: %d texel%s with negative values clamped to 0 (radiance is never negative; HDR files often "
                 "hold a few from their processing)",
                 what, env->negatives, env->negatives == 1 ? "" : "s");
    int limit = max_size > 0 ? max_size : 8192, w0 = env->img.width, h0 = env->img.height;
    bool cross = env->layout == ENV_CROSS_H || env->layout == ENV_CROSS_V;
    while (env->img.width > limit || env->img.height > limit) {
        /* The halves must keep the layout's shape, and a cross's cells whole. */
        int w = env->img.width, h = env->img.height, cell = cross ? w / (env->layout == ENV_CROSS_V ? 3 : 4) : 2;
        if (w % 2 || h % 2 || cell % 2 || !halve(&env->img)) {
            log_error("%s: %dx%d is larger than %d, the most kept, and cannot be halved to fit%s: resample it to a "
                      "smaller size first",
                      what, w, h, limit, cross ? " (its faces are an odd size)" : " (a side is odd)");
            env_free(env);
            return false;
        }
        env->halvings++;
    }
    if (env->halvings)
        log_info("%s: %dx%d is larger than %d, the most kept: halved to %dx%d", what, w0, h0, limit, env->img.width,
                 env->img.height);
    return true;
}

bool env_load(env_image_t *env, const env_desc_t *d) {
    memset(env, 0, sizeof *env);
    if (!d->path) {
        log_error("env_load: no file given");
        return false;
    }
    img_t img = {0};
    if (!img_read(&img, d->path)) {
        /* img_read said why; this says what to do. */
        log_error("%s: no environment map read (an OpenEXR or Radiance HDR file is expected): check the path, or "
                  "use one of the shipped maps in assets/env/",
                  d->path);
        return false;
    }
    bool ok = env_from_image(env, &img, d->layout, d->path, d->max_size);
    img_free(&img);
    return ok;
}

void env_free(env_image_t *env) {
    img_free(&env->img);
    memset(env, 0, sizeof *env);
}

void env_bilinear(const img_t *img, float x, float y, int x0, int y0, int x1, int y1, bool wrap, vec3 out) {
    x -= 0.5f, y -= 0.5f;
    float fx = floorf(x), fy = floorf(y), tx = x - fx, ty = y - fy;
    int w = x1 - x0;
    glm_vec3_zero(out);
    for (int j = 0; j < 2; j++)
        for (int i = 0; i < 2; i++) {
            int px = (int)fx + i, py = (int)fy + j;
            if (wrap)
                px = x0 + (((px - x0) % w) + w) % w;
            else
                px = px < x0 ? x0 : px >= x1 ? x1 - 1 : px;
            py = py < y0 ? y0 : py >= y1 ? y1 - 1 : py;
            float wgt = (i ? tx : 1.0f - tx) * (j ? ty : 1.0f - ty);
            const float *p = img_px(img, px, py);
            for (int c = 0; c < 3; c++) out[c] += wgt * p[c];
        }
}

/* ---- display ---------------------------------------------------------------------- */

static float tonemap1(float c, env_tonemap_t t) {
    switch (t) {
    case ENV_TONEMAP_REINHARD: return c / (1.0f + c);
    case ENV_TONEMAP_FILMIC: {
        /* A rational fit of the ACES filmic curve (Narkowicz 2015). */
        float v = c * (2.51f * c + 0.03f) / (c * (2.43f * c + 0.59f) + 0.14f);
        return v < 0 ? 0 : v > 1 ? 1 : v;
    }
    default: return c < 0 ? 0 : c > 1 ? 1 : c;
    }
}

void env_display(const vec3 radiance, float exposure, env_tonemap_t tonemap, vec3 out) {
    float scale = exp2f(exposure);
    if (tonemap == ENV_TONEMAP_NONE) {
        for (int c = 0; c < 3; c++) out[c] = fmaxf(radiance[c] * scale, 0.0f);
        return;
    }
    for (int c = 0; c < 3; c++) out[c] = powf(tonemap1(fmaxf(radiance[c] * scale, 0.0f), tonemap), 1.0f / 2.2f);
}

void env_display_uniforms(const shd_t *shd, float exposure, env_tonemap_t tonemap) {
    shd_set_float(shd, "u_exposure", exposure);
    shd_set_int(shd, "u_tonemap", (int)tonemap);
}

/* ---- cube maps -------------------------------------------------------------------- */

/* The six faces of one level, checked to be n x n. */
static bool faces_fit(const img_t faces[6], int level, int n) {
    for (int f = 0; f < 6; f++)
        if (faces[f].width != n || faces[f].height != n || n < 1 || !faces[f].data) {
            log_error("env_cube_upload: level %d's face %d is %dx%d; all six must be square and %d x %d", level, f,
                      faces[f].width, faces[f].height, n, n);
            return false;
        }
    return true;
}

/* Uploads the levels given, then (generate) the rest of the mip chain or
 * (else) limits the chain to them. */
static bool upload_levels(tex_t *cube, const img_t (*levels)[6], int count, bool generate) {
    memset(cube, 0, sizeof *cube);
    int n = levels[0][0].width;
    for (int k = 0; k < count; k++)
        if (!faces_fit(levels[k], k, n >> k > 0 ? n >> k : 1)) return false;
    float *rows = malloc(sizeof(float) * 3 * (size_t)n * (size_t)n);
    if (!rows) return false;
    cube->target = GL_TEXTURE_CUBE_MAP;
    cube->width = cube->height = n;
    cube->format = GL_RGBA32F; /* colour-renderable, unlike GL_RGB32F */
    GLint bound = 0, alignment = 4;
    glGetIntegerv(GL_TEXTURE_BINDING_CUBE_MAP, &bound);
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &alignment);
    glGenTextures(1, &cube->id);
    glBindTexture(GL_TEXTURE_CUBE_MAP, cube->id);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    for (int k = 0; k < count; k++) {
        int m = levels[k][0].width;
        for (int f = 0; f < 6; f++) {
            /* img_t rows go from t = 1 down; GL's first row is t = 0. */
            const img_t *im = &levels[k][f];
            for (int y = 0; y < m; y++)
                for (int x = 0; x < m; x++)
                    for (int c = 0; c < 3; c++)
                        rows[((size_t)(m - 1 - y) * (size_t)m + (size_t)x) * 3 + (size_t)c] =
                            img_px(im, x, y)[c < im->channels ? c : 0];
            glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + (GLenum)f, k, GL_RGBA32F, m, m, 0, GL_RGB, GL_FLOAT, rows);
        }
    }
    free(rows);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    if (generate)
        glGenerateMipmap(GL_TEXTURE_CUBE_MAP);
    else
        glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAX_LEVEL, count - 1);
    glBindTexture(GL_TEXTURE_CUBE_MAP, (GLuint)bound);
    glPixelStorei(GL_UNPACK_ALIGNMENT, alignment);
    if (!gl_check("uploading a cube map")) {
        tex_destroy(cube);
        return false;
    }
    return true;
}

bool env_cube_upload(tex_t *cube, const img_t faces[6]) {
    return upload_levels(cube, (const img_t(*)[6])faces, 1, true);
}

bool env_cube_upload_levels(tex_t *cube, const img_t (*levels)[6], int count) {
    if (count < 1) {
        log_error("env_cube_upload_levels: no levels to upload");
        memset(cube, 0, sizeof *cube);
        return false;
    }
    return upload_levels(cube, levels, count, false);
}

bool env_texture(tex_t *tex, const env_image_t *env) {
    if (!tex_create(
            tex,
            &(tex_desc_t){.width = env->img.width, .height = env->img.height, .format = GL_RGB32F, .image = &env->img}))
        return false;
    /* A lat-long map wraps around in u, not in v. */
    if (env->layout == ENV_LATLONG) {
        GLint bound = 0;
        glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
        glBindTexture(GL_TEXTURE_2D, tex->id);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
        glBindTexture(GL_TEXTURE_2D, (GLuint)bound);
    }
    return true;
}

bool env_convert_cube(const tex_t *source, env_layout_t layout, const shd_t *prog, int size, tex_t *cube) {
    if (!tex_create(cube, &(tex_desc_t){.kind = TEX_CUBE, .width = size, .format = GL_RGBA32F})) return false;
    GLint bound = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_CUBE_MAP, &bound);
    glBindTexture(GL_TEXTURE_CUBE_MAP, cube->id);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glBindTexture(GL_TEXTURE_CUBE_MAP, (GLuint)bound);
    shd_use(prog);
    tex_bind(source, 0);
    shd_set_int(prog, "u_source", 0);
    shd_set_int(prog, "u_layout", (int)layout);
    bool ok = env_render_faces(cube, prog);
    if (!ok) tex_destroy(cube);
    return ok;
}

bool env_render_faces(tex_t *cube, const shd_t *prog) {
    fbo_t fbo = {0};
    GLint viewport[4], framebuffer = 0, bound = 0;
    glGetIntegerv(GL_VIEWPORT, viewport);
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &framebuffer);
    glGetIntegerv(GL_TEXTURE_BINDING_CUBE_MAP, &bound);
    static const GLenum tests[] = {GL_DEPTH_TEST, GL_BLEND, GL_CULL_FACE, GL_SCISSOR_TEST, GL_STENCIL_TEST};
    GLboolean was[sizeof tests / sizeof tests[0]];
    for (size_t i = 0; i < sizeof tests / sizeof tests[0]; i++) {
        was[i] = glIsEnabled(tests[i]);
        glDisable(tests[i]);
    }
    bool ok = true;
    for (int f = 0; f < 6 && ok; f++) {
        ok = f == 0 ? fbo_create(&fbo, &(fbo_desc_t){.color = cube, .face = 0})
                    : fbo_attach(&fbo, &(fbo_desc_t){.color = cube, .face = f});
        if (!ok) break;
        fbo_bind(&fbo);
        shd_use(prog);
        shd_set_int(prog, "u_face", f);
        mesh_draw_fullscreen();
    }
    fbo_destroy(&fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, (GLuint)framebuffer);
    glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    for (size_t i = 0; i < sizeof tests / sizeof tests[0]; i++)
        if (was[i]) glEnable(tests[i]);
    if (ok) {
        glBindTexture(GL_TEXTURE_CUBE_MAP, cube->id);
        glGenerateMipmap(GL_TEXTURE_CUBE_MAP);
    }
    glBindTexture(GL_TEXTURE_CUBE_MAP, (GLuint)bound);
    return ok && gl_check("rendering the faces of a cube map");
}

/* ---- the sky box -------------------------------------------------------------------- */

bool env_sky_create(env_sky_t *sky, const char *const dirs[SHD_MAX_DIRS]) {
    memset(sky, 0, sizeof *sky);
    shd_desc_t d = {.vs = "env_sky.vert", .fs = "env_sky.frag"};
    for (int i = 0; i < SHD_MAX_DIRS && dirs[i]; i++) d.dirs[i] = dirs[i];
    if (!shd_create(&sky->prog, &d)) {
        log_error("the sky box's shader: %s", sky->prog.error);
        return false;
    }
    return true;
}

void env_sky_draw(const env_sky_t *sky, const env_sky_draw_t *d) {
    GLint func = GL_LESS, active = GL_TEXTURE0, bound = 0;
    GLboolean test = glIsEnabled(GL_DEPTH_TEST), seamless = glIsEnabled(GL_TEXTURE_CUBE_MAP_SEAMLESS), mask = GL_TRUE;
    glGetIntegerv(GL_DEPTH_FUNC, &func);
    glGetBooleanv(GL_DEPTH_WRITEMASK, &mask);
    glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
    glActiveTexture(GL_TEXTURE0 + (GLenum)d->unit);
    glGetIntegerv(GL_TEXTURE_BINDING_CUBE_MAP, &bound);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);
    if (d->seams)
        glDisable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    else
        glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    shd_use(&sky->prog);
    tex_bind(d->cube, d->unit);
    shd_set_int(&sky->prog, "u_env", d->unit);
    shd_set_mat4(&sky->prog, "u_inv_view_proj", d->inv_view_proj);
    shd_set_float(&sky->prog, "u_lod", d->lod);
    env_display_uniforms(&sky->prog, d->exposure, d->tonemap);
    mesh_draw_fullscreen();
    glBindTexture(GL_TEXTURE_CUBE_MAP, (GLuint)bound);
    glActiveTexture((GLenum)active);
    glDepthMask(mask);
    glDepthFunc(func);
    if (!test) glDisable(GL_DEPTH_TEST);
    if (seamless)
        glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    else
        glDisable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
}

void env_sky_destroy(env_sky_t *sky) { shd_destroy(&sky->prog); }

bool env_load_for_lab(const app_t *app, const char *param, int max_size, env_image_t *env) {
    const char *path = app_env_path(app);
    env_layout_t layout = ENV_AUTO;
    if (app_env_layout(app)) env_layout_parse(app_env_layout(app), &layout); /* checked by app_open */
    char shipped[1024];
    if (!path) {
        int which = par_i(app_params((app_t *)app), param);
        snprintf(shipped, sizeof shipped, "%s/assets/env/%s.exr", app_world(app)->root_dir,
                 env_shipped[which >= 0 && which < ENV_SHIPPED_COUNT ? which : 0]);
        path = shipped;
    }
    return env_load(env, &(env_desc_t){.path = path, .layout = layout, .max_size = max_size});
}
