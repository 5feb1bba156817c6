/* Lab 10 — Refraction: glass by environment look-ups
 *
 * What it shows: light that meets glass splits in two. Snell's law bends the
 * part that goes in, the Fresnel equations say how much is reflected
 * instead, and past the critical angle nothing gets out (total internal
 * reflection). The glass looks both directions up in the surroundings (the
 * environment, the ground and a test chart, as a cube map seen from the
 * glass): at one interface, or at two, where the ray leaves through the
 * back surface found in the back faces' depth and normals (image space).
 * Dispersion gives each colour its own index. A CPU ray tracer through the
 * real mesh, with every internal reflection, is the reference the error
 * view measures the two approximations against.
 *
 * Student code: student.c (Snell's law, the Fresnel equations and Schlick,
 * one crossing, the dispersion indices: the ray-traced reference, the paths
 * of the vectors view and the Fresnel plot run on them) and
 * shaders/refract.glsl (the same rules, and the shading with one interface,
 * two, and per channel).
 *
 * Controls: 1-9 views, O object, M material, X dispersion, F Fresnel mode,
 * I one or two interfaces, G ground and chart, N channel, E environment,
 * C next camera, mouse orbits, H help. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lab.h"
#include "shadelab/gl.h"
#include "shadelab/log.h"
#include "shadelab/rt.h"

#define ENV_FACE      256 /* the environment's own cube */
#define SURROUND_FACE 512 /* the surroundings seen from the glass */

typedef struct back_target_t {
    tex_t normal, depth;
    fbo_t fbo;
} back_target_t;

static void back_target_destroy(back_target_t *b) {
    fbo_destroy(&b->fbo);
    tex_destroy(&b->normal);
    tex_destroy(&b->depth);
}

static struct {
    scene_t scene;
    shd_t scene_prog, back_prog, surround_prog;
    /* glass.frag per combination (glass_shader()): the shading with one or
     * two interfaces, with or without dispersion, and the debug outputs
     * with one or two. */
    app_variants_t glass_progs;
    env_sky_t sky;
    env_image_t env;
    tex_t env_cube, surround;
    int env_shown, glass_object;
    /* What the surroundings were captured with: captured again when one changes. */
    int captured_env;
    bool captured, captured_chart;
    vec3 captured_at;
    img_t surround_faces[6]; /* their faces for the CPU traces, read when first needed */
    bool faces_read;
    /* The back faces, at the size of the target they were drawn for: two
     * kept, as the vectors view draws at the window's size and at its
     * grid's in one frame. */
    back_target_t back[2];
    int back_last; /* the one drawn last */
    tex_t shown;   /* the reference and error views' image */
} state;

/* ---- the environment, the glass and its surroundings -------------------------------- */

static bool load_env(app_t *app) {
    state.env_shown = par_i(app_params(app), "env"); /* tried once, whether or not it loads */
    return env_lab_cube(app, "env", 4096, ENV_FACE, &state.env, &state.env_cube);
}

/* A new glass mesh when the object changed. */
static bool update_glass(app_t *app) {
    int object = par_i(app_params(app), "object");
    if (object == state.glass_object) return true;
    state.glass_object = object;
    mesh_cpu_t m;
    return lab10_glass_mesh(app, &m) && scene_set_mesh(&state.scene, &state.scene.objects[LAB10_GLASS], &m);
}

/* The surroundings seen from the glass's centre (surround.frag), captured
 * again when the environment, the chart or the capture point changed. */
static bool capture_surroundings(app_t *app) {
    vec3 at;
    lab10_capture_point(app, at);
    bool chart = par_b(app_params(app), "chart");
    if (state.captured && state.captured_env == state.env_shown && state.captured_chart == chart &&
        glm_vec3_eqv(at, state.captured_at))
        return true;
    if (!state.surround.id) {
        if (!tex_create(&state.surround, &(tex_desc_t){.kind = TEX_CUBE, .width = SURROUND_FACE, .format = GL_RGBA16F}))
            return false;
        glBindTexture(GL_TEXTURE_CUBE_MAP, state.surround.id);
        glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
        glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
    }
    const shd_t *s = &state.surround_prog;
    shd_use(s);
    tex_bind(&state.env_cube, 0);
    shd_set_int(s, "u_sky", 0);
    shd_set_vec3(s, "u_centre", at);
    shd_set_int(s, "u_chart", chart);
    state.captured = env_render_faces(&state.surround, s);
    state.captured_env = state.env_shown, state.captured_chart = chart;
    glm_vec3_copy(at, state.captured_at);
    state.faces_read = false;
    app_bind_target(app);
    return state.captured;
}

/* The surroundings' faces on the CPU, for the traces. */
static bool read_faces(void) {
    for (int f = 0; f < 6 && !state.faces_read; f++) {
        img_free(&state.surround_faces[f]);
        if (!tex_read(&state.surround, f, &state.surround_faces[f])) return false;
    }
    state.faces_read = true;
    return true;
}

void lab10_ior_rgb(app_t *app, vec3 out) {
    float ior, abbe;
    lab10_material(app, &ior, &abbe);
    if (par_b(app_params(app), "dispersion"))
        dispersion_indices(ior, abbe, out);
    else
        glm_vec3_fill(out, ior);
}

/* Whether the glass is drawn with two interfaces: the water's surface has
 * only one. */
static bool two_interfaces(app_t *app) {
    par_set_t *p = app_params(app);
    return par_i(p, "interfaces") == INTERFACES_TWO && par_i(p, "object") != OBJECT_WATER;
}

/* The absorption per unit length: red most, so that thick glass turns blue-green. */
static void absorption(app_t *app, vec3 sigma) {
    float k = par_f(app_params(app), "absorption");
    glm_vec3_copy((vec3){k, 0.35f * k, 0.12f * k}, sigma);
}

/* ---- passes ------------------------------------------------------------------------ */

static void glass_uniforms(const shd_t *s, const scene_object_t *o, const float *view_proj) {
    mat4 nm;
    glm_mat4_inv((vec4 *)o->model, nm);
    glm_mat4_transpose(nm);
    shd_set_mat4(s, "u_model", (const float *)o->model);
    shd_set_mat4(s, "u_normal_matrix", (const float *)nm);
    shd_set_mat4(s, "u_view_proj", view_proj);
}

/* The glass's back faces (the front ones culled), nearest first: their
 * normals and depth at w x h, through the camera, into the kept target of
 * that size (NULL when none can be made). The bound framebuffer and
 * viewport are kept. */
static const back_target_t *draw_back_faces(const app_camera_t *cam, int w, int h) {
    GLint framebuffer = 0, viewport[4]; /* before fbo_create, which binds its own */
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &framebuffer);
    glGetIntegerv(GL_VIEWPORT, viewport);
    int k = 0;
    while (k < 2 && !(state.back[k].fbo.id && state.back[k].normal.width == w && state.back[k].normal.height == h)) k++;
    if (k == 2) { /* none of this size: replace the one not drawn last */
        back_target_t *b = &state.back[k = 1 - state.back_last];
        back_target_destroy(b);
        bool made =
            tex_create(&b->normal, &(tex_desc_t){.width = w, .height = h, .format = GL_RGBA32F, .nearest = true}) &&
            tex_create(&b->depth, &(tex_desc_t){.kind = TEX_DEPTH, .width = w, .height = h, .nearest = true}) &&
            fbo_create(&b->fbo, &(fbo_desc_t){.color = &b->normal, .depth = &b->depth});
        if (!made) { /* none of them half made, so that the next call tries afresh */
            back_target_destroy(b);
            glBindFramebuffer(GL_FRAMEBUFFER, (GLuint)framebuffer);
            glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
            return NULL;
        }
    }
    state.back_last = k;
    const back_target_t *b = &state.back[k];
    fbo_bind(&b->fbo);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_FRONT);
    shd_use(&state.back_prog);
    glass_uniforms(&state.back_prog, &state.scene.objects[LAB10_GLASS], (const float *)cam->view_proj);
    mesh_draw(&state.scene.objects[LAB10_GLASS].gpu);
    glCullFace(GL_BACK);
    glDisable(GL_CULL_FACE);
    glBindFramebuffer(GL_FRAMEBUFFER, (GLuint)framebuffer);
    glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    return b;
}

/* The glass program for the debug outputs or the shading, with one or two
 * interfaces, with or without dispersion (the shading only). All of them
 * include your refract.glsl: init compiles one, so that an error in it
 * stops the lab at once. NULL when it does not compile. */
static const shd_t *glass_shader(app_t *app, bool debug, bool two, bool dispersion) {
    return app_variant(app, &state.glass_progs,
                       "#define GLASS_DEBUG %d\n#define GLASS_TWO %d\n#define GLASS_DISPERSION %d\n", debug, two,
                       !debug && dispersion);
}

bool lab10_draw_glass(app_t *app, const lab10_glass_draw_t *d) {
    par_set_t *p = app_params(app);
    const scene_object_t *o = &state.scene.objects[LAB10_GLASS];
    bool two = two_interfaces(app);
    GLint viewport[4];
    glGetIntegerv(GL_VIEWPORT, viewport);
    static const back_target_t none = {0};
    const back_target_t *back = two ? draw_back_faces(d->camera, viewport[2], viewport[3]) : &none;
    if (!back) {
        log_error("the glass's back faces could not be drawn: one interface instead");
        two = false, back = &none;
    }
    const shd_t *s = glass_shader(app, d->output > OUTPUT_RADIANCE, two, par_b(p, "dispersion") || d->ior_rgb);
    if (!s) return false;
    float ior, abbe;
    vec3 rgb, sigma, size;
    lab10_material(app, &ior, &abbe);
    lab10_ior_rgb(app, rgb);
    if (d->ior_rgb) glm_vec3_copy((float *)d->ior_rgb, rgb);
    absorption(app, sigma);
    mesh_bounds_t b = mesh_bounds(&o->mesh);
    glm_vec3_sub(b.max, b.min, size);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    shd_use(s);
    tex_bind(d->cube ? d->cube : &state.surround, 0);
    tex_bind(&back->normal, 1);
    tex_bind(&back->depth, 2);
    shd_set_int(s, "u_env", 0);
    shd_set_int(s, "u_back_normal", 1);
    shd_set_int(s, "u_back_depth", 2);
    glass_uniforms(s, o, (const float *)d->camera->view_proj);
    shd_set_vec3(s, "u_eye", d->camera->eye);
    shd_set_float(s, "u_reach", glm_vec3_norm(size));
    shd_set_float(s, "u_ior", ior);
    shd_set_vec3(s, "u_ior_rgb", rgb);
    shd_set_int(s, "u_fresnel", par_i(p, "fresnel"));
    shd_set_vec3(s, "u_sigma", sigma);
    shd_set_int(s, "u_channel", par_i(p, "channel"));
    shd_set_int(s, "u_output", d->output);
    shd_set_float(s, "u_gain", par_f(p, "gain"));
    env_display_uniforms(s, par_f(p, "exposure"), ENV_TONEMAP_FILMIC);
    mesh_draw(&o->gpu);
    glDisable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    for (int unit = 2; unit >= 0; unit--) {
        glActiveTexture(GL_TEXTURE0 + (GLenum)unit);
        glBindTexture(unit ? GL_TEXTURE_2D : GL_TEXTURE_CUBE_MAP, 0);
    }
    return true;
}

/* The ground and the chart, when shown. */
static void draw_surroundings(app_t *app, const float *view_proj) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    shd_use(&state.scene_prog);
    shd_set_mat4(&state.scene_prog, "u_view_proj", view_proj);
    env_display_uniforms(&state.scene_prog, par_f(app_params(app), "exposure"), ENV_TONEMAP_FILMIC);
    scene_object_t *glass = &state.scene.objects[LAB10_GLASS];
    glass->hidden = true;
    scene_draw(&state.scene, &state.scene_prog, false);
    glass->hidden = false;
}

static void draw_sky(app_t *app, const float *inv_view_proj) {
    env_sky_draw(&state.sky, &(env_sky_draw_t){.cube = &state.env_cube,
                                               .inv_view_proj = inv_view_proj,
                                               .exposure = par_f(app_params(app), "exposure"),
                                               .tonemap = ENV_TONEMAP_FILMIC});
}

/* The frame through camera c: the surroundings, the glass writing
 * `output` (-1: none), the sky. */
static void draw_scene(app_t *app, const app_camera_t *c, int output) {
    glClearColor(0.05f, 0.05f, 0.07f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    draw_surroundings(app, (const float *)c->view_proj);
    if (output >= 0) lab10_draw_glass(app, &(lab10_glass_draw_t){.camera = c, .output = output});
    draw_sky(app, (const float *)c->inv_view_proj);
}

/* ---- off-screen frames ------------------------------------------------------------- */

typedef struct offscreen_t {
    app_t *app;
    const app_camera_t *camera;
    bool whole;
    int output;
} offscreen_t;

static void draw_offscreen(void *user) {
    const offscreen_t *o = user;
    if (o->whole)
        draw_scene(o->app, o->camera, o->output);
    else
        lab10_draw_glass(o->app, &(lab10_glass_draw_t){.camera = o->camera, .output = o->output});
}

/* The frame (whole: surroundings, glass writing `output` or none when -1,
 * sky; else the glass alone on a zero background) at w x h, read back. */
static bool render_offscreen(app_t *app, const app_camera_t *c, int w, int h, bool whole, int output, img_t *out) {
    offscreen_t o = {app, c, whole, output};
    bool ok = fbo_draw_to_image(w, h, draw_offscreen, &o, out);
    app_bind_target(app);
    return ok;
}

/* ---- CPU traces through the real glass, by your C -------------------------------- */

/* The glass in world space, for Embree. */
static rt_scene_t *glass_rt(void) {
    const scene_object_t *o = &state.scene.objects[LAB10_GLASS];
    mesh_cpu_t m = {0};
    if (!mesh_alloc(&m, o->mesh.vertex_count, o->mesh.index_count)) return NULL;
    memcpy(m.positions, o->mesh.positions, sizeof(vec3) * (size_t)m.vertex_count);
    memcpy(m.normals, o->mesh.normals, sizeof(vec3) * (size_t)m.vertex_count);
    memcpy(m.indices, o->mesh.indices, sizeof(uint32_t) * (size_t)m.index_count);
    mesh_transform(&m, o->model);
    rt_scene_t *rt = rt_create(&m);
    mesh_free(&m);
    return rt;
}

typedef struct tracer_t {
    rt_scene_t *rt;
    float ior;
    int fresnel, depth;
    vec3 sigma;
} tracer_t;

/* A point just off the surface on the side direction d goes to. */
static void leave_surface(const rt_hit_t *h, const vec3 d, vec3 out) {
    glm_vec3_copy((float *)h->position, out);
    glm_vec3_muladds((float *)h->face_normal, glm_vec3_dot((float *)h->face_normal, (float *)d) >= 0 ? 1e-4f : -1e-4f,
                     out);
}

/* Channel k of the radiance arriving at o from along -d: every crossing by
 * your cross_surface(), both branches followed while they carry more than
 * 1/500 of the light, at most `depth` crossings deep (then nothing). */
static float trace(const tracer_t *t, const vec3 o, const vec3 d, int k, int depth, float weight) {
    rt_hit_t h;
    if (!rt_trace(t->rt, o, d, 0.0f, INFINITY, &h)) {
        vec3 c;
        env_faces_lookup(state.surround_faces, d, c);
        return c[k];
    }
    if (depth >= t->depth) return 0.0f;
    crossing_t c;
    cross_surface(d, h.normal, t->ior, t->fresnel, &c);
    /* Leaving: the segment that ends here ran inside the glass. */
    float carried = c.entering ? 1.0f : expf(-t->sigma[k] * h.t);
    float sum = 0.0f;
    vec3 from;
    if (c.reflectance * weight > 2e-3f) {
        leave_surface(&h, c.reflected, from);
        sum += c.reflectance * trace(t, from, c.reflected, k, depth + 1, weight * c.reflectance);
    }
    if (!c.tir && c.transmittance * weight > 2e-3f) {
        leave_surface(&h, c.refracted, from);
        sum += c.transmittance * trace(t, from, c.refracted, k, depth + 1, weight * c.transmittance);
    }
    return carried * sum;
}

/* The reference frame at w x h as display colours (RGB): the glass traced,
 * the rest as the frame without the glass shows it. */
static bool reference_frame(app_t *app, const app_camera_t *c, int w, int h, img_t *out) {
    par_set_t *p = app_params(app);
    img_t rest = {0};
    if (!read_faces() || !render_offscreen(app, c, w, h, true, -1, &rest)) return false;
    tracer_t t = {glass_rt(), 0.0f, par_i(p, "fresnel"), par_i(p, "depth"), {0}};
    rt_scene_t *whole = rt_create_scene(&state.scene, false); /* what the eye sees first: the glass or not */
    if (!t.rt || !whole || !img_alloc(out, w, h, 3)) {
        rt_destroy(t.rt);
        rt_destroy(whole);
        img_free(&rest);
        return false;
    }
    vec3 rgb;
    lab10_ior_rgb(app, rgb);
    absorption(app, t.sigma);
    bool dispersion = par_b(p, "dispersion");
    int channel = par_i(p, "channel");
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            float *px = img_px(out, x, y);
            vec3 far, d, radiance;
            rt_unproject(c->inv_view_proj, x, y, 1.0f, w, h, far);
            glm_vec3_sub(far, (float *)c->eye, d);
            glm_vec3_normalize(d);
            rt_hit_t first;
            if (!rt_trace(whole, c->eye, d, 0.0f, INFINITY, &first) || first.object != LAB10_GLASS) {
                glm_vec3_copy(img_px(&rest, x, y), px);
                continue;
            }
            for (int k = 0; k < 3; k++) {
                t.ior = rgb[dispersion ? k : 1];
                radiance[k] = trace(&t, c->eye, d, k, 0, 1.0f);
            }
            env_display(radiance, par_f(p, "exposure"), ENV_TONEMAP_FILMIC, px);
            if (channel > 0) glm_vec3_fill(px, px[channel - 1]);
        }
    rt_destroy(t.rt);
    rt_destroy(whole);
    img_free(&rest);
    return true;
}

/* The reference view, or the error view: the frame against the
 * reference, at half the size (the CPU traces every pixel each frame). */
static void draw_reference(app_t *app, bool error, int w, int h) {
    const app_camera_t *c = app_camera(app);
    int rw = w / 2 > 1 ? w / 2 : 1, rh = h / 2 > 1 ? h / 2 : 1;
    img_t ref = {0}, frame = {0};
    bool ok = reference_frame(app, c, rw, rh, &ref);
    if (ok && error) ok = render_offscreen(app, c, rw, rh, true, OUTPUT_DISPLAY, &frame);
    if (ok)
        ok = dbg_show_reference(app_dbg(app), &state.shown, &ref, error ? &frame : NULL,
                                0.25f / par_f(app_params(app), "gain"), (dbg_rect_t){0, 0, w, h});
    if (!ok) log_error("the reference could not be traced");
    img_free(&ref);
    img_free(&frame);
}

/* ---- the vectors view -------------------------------------------------------------- */

/* The path of the eye's ray through pixel (x, y) of a w x h grid by your C:
 * at each crossing the refracted ray, or the reflected one at total
 * internal reflection, up to 6 crossings; the last ray drawn 0.5 long. */
static void draw_c_path(dbg_t *dbg, rt_scene_t *rt, const app_camera_t *c, float ior, int fresnel, int x, int y, int w,
                        int h) {
    vec3 o, d, far;
    rt_unproject(c->inv_view_proj, x, y, 1.0f, w, h, far);
    glm_vec3_copy((float *)c->eye, o);
    glm_vec3_sub(far, o, d);
    glm_vec3_normalize(d);
    const vec3 grey = {0.55f, 0.55f, 0.6f};
    for (int n = 0; n < 6; n++) {
        rt_hit_t hit;
        if (!rt_trace(rt, o, d, 0.0f, INFINITY, &hit)) {
            if (n > 0) {
                vec3 tip;
                glm_vec3_copy(o, tip);
                glm_vec3_muladds(d, 0.5f, tip);
                dbg_line(dbg, o, tip, grey);
            }
            return;
        }
        if (n > 0) dbg_line(dbg, o, hit.position, grey);
        crossing_t cr;
        cross_surface(d, hit.normal, ior, fresnel, &cr);
        glm_vec3_copy(cr.tir ? cr.reflected : cr.refracted, d);
        if (!(glm_vec3_norm2(d) > 0.5f)) return; /* a crossing that gave no direction */
        leave_surface(&hit, d, o);
    }
}

/* The eye's camera cropped to the glass's rectangle on the screen, so that
 * a small off-screen grid covers the glass alone. */
static void crop_to_glass(const app_camera_t *eye, app_camera_t *crop) {
    mesh_bounds_t b = scene_object_bounds(&state.scene.objects[LAB10_GLASS]);
    float lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
    bool behind = false; /* a corner behind the eye: the whole screen */
    for (int k = 0; k < 8 && !behind; k++) {
        vec4 p = {k & 1 ? b.max[0] : b.min[0], k & 2 ? b.max[1] : b.min[1], k & 4 ? b.max[2] : b.min[2], 1}, q;
        glm_mat4_mulv((vec4 *)eye->view_proj, p, q);
        behind = !(q[3] > 0);
        for (int a = 0; a < 2 && !behind; a++) lo[a] = fminf(lo[a], q[a] / q[3]), hi[a] = fmaxf(hi[a], q[a] / q[3]);
    }
    for (int a = 0; a < 2; a++) {
        lo[a] = behind ? -1.0f : fmaxf(lo[a], -1.0f);
        hi[a] = behind ? 1.0f : fminf(hi[a], 1.0f);
    }
    mat4 zoom = GLM_MAT4_IDENTITY_INIT;
    for (int a = 0; a < 2; a++) {
        float half = fmaxf(0.5f * (hi[a] - lo[a]), 1e-3f);
        zoom[a][a] = 1.0f / half;
        zoom[3][a] = -0.5f * (hi[a] + lo[a]) / half;
    }
    *crop = *eye;
    glm_mat4_mul(zoom, (vec4 *)eye->view_proj, crop->view_proj);
    glm_mat4_inv(crop->view_proj, crop->inv_view_proj);
}

/* From an observer beside the eye: at a grid of the glass's pixels, the
 * normal, the ray inside and out of it by your GLSL; and the same paths
 * traced through the mesh by your C. */
static void draw_vectors(app_t *app, int w, int h) {
    app_camera_t eye, seen;
    crop_to_glass(app_camera(app), &eye);
    app_observer(app, 70.0f, 15.0f, 1.0f, &seen);
    draw_scene(app, &seen, OUTPUT_DISPLAY);
    enum { POS, NORMAL, EXIT, DIR, TIR, FRONT, GRIDS, SIZE = 160, STEP = 16 };
    static const int outputs[GRIDS] = {OUTPUT_POSITION,       OUTPUT_NORMAL, OUTPUT_EXIT_POINT,
                                       OUTPUT_EXIT_DIRECTION, OUTPUT_TIR,    OUTPUT_REFRACTION};
    img_t grid[GRIDS] = {{0}};
    bool ok = true;
    for (int k = 0; k < GRIDS && ok; k++) ok = render_offscreen(app, &eye, SIZE, SIZE, false, outputs[k], &grid[k]);
    dbg_t *dbg = app_dbg(app);
    static const vec3 white = {1, 1, 1}, cyan = {0.3f, 0.95f, 1.0f}, magenta = {1.0f, 0.35f, 0.9f},
                      red = {1.0f, 0.2f, 0.15f};
    rt_scene_t *rt = ok ? glass_rt() : NULL;
    float ior, abbe;
    lab10_material(app, &ior, &abbe);
    for (int y = STEP / 2; ok && y < SIZE; y += STEP)
        for (int x = STEP / 2; x < SIZE; x += STEP) {
            int i = y * SIZE + x;
            if (grid[POS].data[4 * i + 3] < 0.5f) continue; /* not the glass */
            /* Your C's path first: your GLSL's lines cover it where the two agree. */
            if (rt) draw_c_path(dbg, rt, &eye, ior, par_i(app_params(app), "fresnel"), x, y, SIZE, SIZE);
            const float *p = &grid[POS].data[4 * i], *tir = &grid[TIR].data[4 * i];
            vec3 tip;
            glm_vec3_copy((float *)p, tip);
            glm_vec3_muladds(&grid[NORMAL].data[4 * i], 0.15f, tip);
            dbg_line(dbg, p, tip, white);
            const float *from = p, *dir = &grid[DIR].data[4 * i];
            if (tir[2] > 0.5f) { /* a back surface: the ray inside, then out */
                dbg_line(dbg, p, &grid[EXIT].data[4 * i], cyan);
                from = &grid[EXIT].data[4 * i];
            } else if (tir[0] < 0.5f)
                dir = &grid[FRONT].data[4 * i];
            glm_vec3_copy((float *)from, tip);
            glm_vec3_muladds((float *)dir, 0.6f, tip);
            dbg_line(dbg, from, tip, tir[0] > 0.5f || tir[1] > 0.5f ? red : magenta);
        }
    rt_destroy(rt);
    dbg_frustum(dbg, app_camera(app)->inv_view_proj, (vec3){1.0f, 0.85f, 0.2f});
    dbg_flush_lines(dbg, seen.view_proj, false);
    for (int k = 0; k < GRIDS; k++) img_free(&grid[k]);
    static const char *const keys[4] = {"white: the normals", "cyan: the ray inside the glass",
                                        "magenta: the ray out of it (red: after a total reflection)",
                                        "grey: the same paths by your C (cross_surface)"};
    const float *key_colors[4] = {white, cyan, magenta, (vec3){0.55f, 0.55f, 0.6f}};
    for (int k = 0; k < 4; k++) dbg_text(dbg, 12, h - 26 - 20 * k, 1.3f, key_colors[k], keys[k]);
    (void)w;
}

/* ---- the Fresnel plot -------------------------------------------------------------- */

/* R against the angle of incidence by your C, entering (air to glass) and
 * leaving (glass to air): exact R, R_s and R_p, and Schlick; Brewster's
 * angle entering and the critical angle leaving marked. In the top right
 * corner, a third of the view wide. */
static void draw_fresnel_plot(app_t *app, int w, int h) {
    dbg_t *dbg = app_dbg(app);
    float ior, abbe;
    lab10_material(app, &ior, &abbe);
    const float pw = fminf(300.0f, 0.32f * (float)w), ph = 0.55f * pw, x0 = (float)w - pw - 20.0f, y0 = 44.0f;
    dbg_fill(dbg, (dbg_rect_t){(int)x0 - 10, (int)y0 - 30, (int)pw + 20, (int)ph + 78},
             (vec4){0.0f, 0.0f, 0.0f, 0.75f});
    mat4 ortho; /* pixels, y down */
    glm_ortho(0.0f, (float)w, (float)h, 0.0f, -1.0f, 1.0f, ortho);
    const vec3 axis = {0.6f, 0.6f, 0.6f}, mark = {0.5f, 0.5f, 0.55f};
    dbg_line(dbg, (vec3){x0, y0 + ph, 0}, (vec3){x0 + pw, y0 + ph, 0}, axis);
    dbg_line(dbg, (vec3){x0, y0, 0}, (vec3){x0, y0 + ph, 0}, axis);
    float brewster = glm_deg(atanf(ior)), critical = glm_deg(asinf(1.0f / ior));
    for (int k = 0; k < 2; k++) {
        float x = x0 + pw * (k ? critical : brewster) / 90.0f;
        dbg_line(dbg, (vec3){x, y0, 0}, (vec3){x, y0 + ph, 0}, mark);
    }
    static const vec3 colors[5] = {
        {1.0f, 0.65f, 0.2f}, {0.9f, 0.9f, 0.5f}, {0.7f, 0.4f, 0.1f}, {0.3f, 0.9f, 1.0f}, {1.0f, 0.3f, 0.35f}};
    for (int curve = 0; curve < 5; curve++) {
        vec3 prev = {0};
        for (int s = 0; s <= 180; s++) {
            float a = glm_rad(0.5f * (float)s), cos_i = s == 180 ? 0.0f : cosf(a), rs, rp, r;
            if (curve == 3)
                r = fresnel_schlick(cos_i, 1.0f, ior);
            else if (curve == 4)
                r = fresnel_exact(cos_i, ior, 1.0f, NULL, NULL);
            else {
                float exact = fresnel_exact(cos_i, 1.0f, ior, &rs, &rp);
                r = curve == 0 ? exact : curve == 1 ? rs : rp;
            }
            r = fminf(fmaxf(isfinite(r) ? r : 0.0f, 0.0f), 1.0f);
            vec3 q = {x0 + pw * (float)s / 180.0f, y0 + ph * (1.0f - r), 0.0f};
            if (s > 0) dbg_line(dbg, prev, q, colors[curve]);
            glm_vec3_copy(q, prev);
        }
    }
    dbg_flush_lines(dbg, ortho, false);
    char label[96];
    snprintf(label, sizeof label, "R vs angle 0..90, n = %.3f", ior);
    dbg_text(dbg, (int)x0, (int)y0 - 22, 1.0f, (vec3){1, 1, 1}, label);
    snprintf(label, sizeof label, "grey: Brewster %.1f, critical %.1f", brewster, critical);
    dbg_text(dbg, (int)x0, (int)(y0 + ph + 26), 1.0f, mark, label);
    static const char *const names[5] = {"in: R", "R_s", "R_p", "Schlick", "out: R"};
    for (int curve = 0; curve < 5; curve++)
        dbg_text(dbg, (int)(x0 + (float)curve * pw / 5.0f), (int)(y0 + ph + 8), 1.0f, colors[curve], names[curve]);
}

/* ---- lab --------------------------------------------------------------------------- */

enum {
    VIEW_FINAL,
    VIEW_REFRACTION,
    VIEW_VECTORS,
    VIEW_TIR,
    VIEW_FRESNEL,
    VIEW_SCHLICK_ERROR,
    VIEW_DEVIATION,
    VIEW_REFERENCE,
    VIEW_ERROR
};

static bool init(app_t *app) {
    memset(&state, 0, sizeof state);
    state.glass_progs.vs = "world.vert";
    state.glass_progs.fs = "glass.frag";
    if (!app_build_scene(app, &state.scene)) return false;
    state.glass_object = par_i(app_params(app), "object");
    par_set_t *p = app_params(app);
    bool ok = app_shader(app, &state.scene_prog, "world.vert", "scene.frag", NULL) &&
              glass_shader(app, false, two_interfaces(app), par_b(p, "dispersion")) &&
              app_shader(app, &state.back_prog, "world.vert", "back.frag", NULL) &&
              app_shader(app, &state.surround_prog, "fullscreen.vert", "surround.frag", NULL) &&
              app_shader(app, &state.sky.prog, "env_sky.vert", "env_sky.frag", NULL);
    return ok && load_env(app); /* the surroundings are captured by the first frame */
}

/* The legend of the view shown. */
static void draw_legend(app_t *app, int view, int w, int h) {
    dbg_t *dbg = app_dbg(app);
    float gain = par_f(app_params(app), "gain");
    dbg_rect_t bar = {w - 280, h - 50, 240, 14};
    if (view == VIEW_REFRACTION)
        dbg_text(dbg, 12, h - 28, 1.5f, (vec3){1, 1, 1},
                 "t * 0.5 + 0.5: +x red, +y green, +z blue; black: total reflection");
    if (view == VIEW_FRESNEL) {
        dbg_legend(dbg, (dbg_rect_t){12, h - 50, 240, 14}, DBG_CMAP_HEAT, 0.0f, 1.0f, "reflectance R");
        draw_fresnel_plot(app, w, h);
    }
    if (view == VIEW_SCHLICK_ERROR)
        dbg_legend(dbg, bar, DBG_CMAP_DIVERGING, -0.1f / gain, 0.1f / gain, "Schlick - exact");
    if (view == VIEW_DEVIATION) dbg_legend(dbg, bar, DBG_CMAP_HEAT, 0.0f, 60.0f / gain, "deviation, degrees");
    if (view == VIEW_TIR) {
        static const struct {
            float rgb[3];
            const char *text;
        } keys[3] = {{{0.9f, 0.1f, 0.1f}, "total reflection at the first surface"},
                     {{1.0f, 0.85f, 0.1f}, "at the back surface"},
                     {{0.12f, 0.16f, 0.22f}, "light gets through"}};
        for (int k = 0; k < 3; k++) {
            int y = h - 30 - 22 * k;
            dbg_fill(dbg, (dbg_rect_t){12, y, 14, 14}, (vec4){keys[k].rgb[0], keys[k].rgb[1], keys[k].rgb[2], 1.0f});
            dbg_text(dbg, 34, y, 1.4f, (vec3){1, 1, 1}, keys[k].text);
        }
    }
}

static void frame(app_t *app) {
    par_set_t *p = app_params(app);
    if (!app_env_path(app) && par_i(p, "env") != state.env_shown && !load_env(app))
        log_error("the environment could not be loaded; the last one stays");
    if (!update_glass(app)) log_error("the glass could not be built; the last one stays");
    if (!capture_surroundings(app)) log_error("the surroundings could not be captured");
    app_bind_target(app);
    int w, h;
    app_size(app, &w, &h);
    const app_camera_t *c = app_camera(app);
    if (app_baseline_begin(app)) { /* what the ratios of --bench refer to: the scene without the glass */
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        draw_surroundings(app, (const float *)c->view_proj);
        app_baseline_end(app);
    }
    int view = app_view(app);
    static const int outputs[] = {OUTPUT_DISPLAY,      OUTPUT_REFRACTION_COLOR, OUTPUT_DISPLAY,       OUTPUT_TIR_COLOR,
                                  OUTPUT_FRESNEL_HEAT, OUTPUT_SCHLICK_ERROR,    OUTPUT_DEVIATION_HEAT};
    if (view == VIEW_REFERENCE || view == VIEW_ERROR || view == VIEW_VECTORS) {
        app_pass_begin(app, view == VIEW_VECTORS ? "vectors" : "ray-traced reference (CPU)");
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        if (view == VIEW_VECTORS)
            draw_vectors(app, w, h);
        else
            draw_reference(app, view == VIEW_ERROR, w, h);
    } else { /* draw_scene's three parts, each timed by --bench */
        app_pass_begin(app, "ground and chart");
        glClearColor(0.05f, 0.05f, 0.07f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        draw_surroundings(app, (const float *)c->view_proj);
        app_pass_end(app);
        app_pass_begin(app,
                       two_interfaces(app) ? "glass, two interfaces (back faces, then front)" : "glass, one interface");
        lab10_draw_glass(app, &(lab10_glass_draw_t){.camera = c, .output = outputs[view]});
        app_pass_end(app);
        app_pass_begin(app, "sky box and labels");
        draw_sky(app, (const float *)c->inv_view_proj);
    }
    draw_legend(app, view, w, h);
    app_pass_end(app);
}

static void cleanup(app_t *app) {
    (void)app;
    scene_destroy(&state.scene);
    shd_destroy(&state.scene_prog);
    app_variants_destroy(&state.glass_progs);
    shd_destroy(&state.back_prog);
    shd_destroy(&state.surround_prog);
    env_sky_destroy(&state.sky);
    tex_destroy(&state.env_cube);
    tex_destroy(&state.surround);
    for (int k = 0; k < 2; k++) back_target_destroy(&state.back[k]);
    tex_destroy(&state.shown);
    env_free(&state.env);
    for (int f = 0; f < 6; f++) img_free(&state.surround_faces[f]);
}

LAB_MAIN(.init = init, .frame = frame, .cleanup = cleanup);
