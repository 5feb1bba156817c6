#include "probe.h"

#include <stdio.h>
#include <string.h>

#include <criterion/criterion.h>

#include "oracle.h"
#include "shadelab/gl.h"
#include "shadelab/mesh.h"

void probe_open(probe_t *p, const lab_def_t *lab, const char *frag) {
    probe_open_in(p, test_open(lab, 64, 64, NULL, NULL), lab, frag, PROBE_CASES);
    p->own_app = true;
}

void probe_open_in(probe_t *p, app_t *app, const lab_def_t *lab, const char *frag, int width) {
    memset(p, 0, sizeof *p);
    p->app = app;
    p->width = width;
    char tests[512], variant[512], lab_dir[512], common[512];
    snprintf(tests, sizeof tests, "%s/tests/%s/shaders", lab->world->root_dir, lab->world->name);
    snprintf(variant, sizeof variant, "%s/shaders", lab->variant_dir);
    snprintf(lab_dir, sizeof lab_dir, "%s/shaders", lab->world->lab_dir);
    snprintf(common, sizeof common, "%s/common/shaders", lab->world->root_dir);
    shd_desc_t d = {.vs = "fullscreen.vert", .fs = frag, .dirs = {tests, variant, lab_dir, common}};
    cr_assert(shd_create(&p->prog, &d), "your shader does not compile:\n%s", p->prog.error);
    cr_assert(width > 0 && width <= PROBE_MAX);
    cr_assert(
        tex_create(&p->target, &(tex_desc_t){.width = width, .height = 1, .format = GL_RGBA32F, .nearest = true}));
    cr_assert(fbo_create(&p->fbo, &(fbo_desc_t){.color = &p->target}));
}

void probe_use(probe_t *p) { shd_use(&p->prog); }

void probe_run(probe_t *p, int n, vec4 *out) {
    fbo_bind(&p->fbo);
    glDisable(GL_DEPTH_TEST);
    shd_use(&p->prog);
    mesh_draw_fullscreen();
    img_t img = {0};
    cr_assert(tex_read(&p->target, 0, &img));
    for (int i = 0; i < n && i < p->width; i++) memcpy(out[i], img_px(&img, i, 0), sizeof(vec4));
    img_free(&img);
}

void probe_close(probe_t *p) {
    shd_destroy(&p->prog);
    fbo_destroy(&p->fbo);
    tex_destroy(&p->target);
    if (p->own_app) app_close(p->app);
}
