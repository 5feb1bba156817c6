/* Textures, framebuffers and the debug viewer, on a headless context:
 * cube faces are addressed as GL orders them, depth reads back, and the
 * viewer's depth linearisation and colour maps match their definitions. */
#include <math.h>
#include <stdio.h>

#include <criterion/criterion.h>

#include "shadelab/ctx.h"
#include "shadelab/dbg.h"
#include "shadelab/gl.h"
#include "shadelab/log.h"
#include "shadelab/shadow.h"
#include "shadelab/tex.h"

static ctx_t *ctx;
static void setup(void) {
    ctx = ctx_create(&(ctx_desc_t){.backend = CTX_HEADLESS, .width = 16, .height = 16});
    cr_assert(ctx, "%s", log_last_error());
}
static void teardown(void) { ctx_destroy(ctx); }
TestSuite(tex, .init = setup, .fini = teardown);

Test(tex, cube_faces_render_and_read_back) {
    tex_t cube, depth;
    cr_assert(tex_create(&cube, &(tex_desc_t){.kind = TEX_CUBE, .width = 8, .format = GL_RGBA32F}));
    cr_assert(tex_create(&depth, &(tex_desc_t){.kind = TEX_DEPTH, .width = 8, .height = 8}));
    fbo_t fbo;
    cr_assert(fbo_create(&fbo, &(fbo_desc_t){.color = &cube, .depth = &depth, .face = 0}));
    for (int f = 0; f < 6; f++) {
        cr_assert(fbo_attach(&fbo, &(fbo_desc_t){.color = &cube, .depth = &depth, .face = f}));
        fbo_bind(&fbo);
        glClearColor((float)f / 10.0f, 0.0f, 0.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
    }
    for (int f = 0; f < 6; f++) {
        img_t img = {0};
        cr_assert(tex_read(&cube, f, &img));
        cr_expect_float_eq(img_px(&img, 3, 3)[0], (float)f / 10.0f, 1e-6f, "face %d holds another face's contents", f);
        img_free(&img);
    }
    fbo_destroy(&fbo);
    tex_destroy(&cube);
    tex_destroy(&depth);
    tex_destroy(&cube); /* destroying a zero handle is a no-op */
}

Test(tex, depth_reads_back_cleared_value) {
    tex_t depth;
    cr_assert(tex_create(&depth, &(tex_desc_t){.kind = TEX_DEPTH, .width = 4, .height = 4, .compare = true}));
    fbo_t fbo;
    cr_assert(fbo_create(&fbo, &(fbo_desc_t){.depth = &depth}));
    fbo_bind(&fbo);
    glClearDepth(0.25);
    glClear(GL_DEPTH_BUFFER_BIT);
    img_t img = {0};
    cr_assert(tex_read(&depth, 0, &img));
    cr_expect_eq(img.channels, 1);
    cr_expect_float_eq(img_px(&img, 1, 2)[0], 0.25f, 1e-6f);
    GLint mode = 0;
    tex_bind(&depth, 0);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, &mode);
    cr_expect_eq(mode, GL_COMPARE_REF_TO_TEXTURE, "compare = true sets the comparison mode");
    img_free(&img);
    fbo_destroy(&fbo);
    tex_destroy(&depth);
}

/* A depth array: each layer is a target of its own, reads back alone, and
 * the viewer shows the layer asked for; shadow_array_t's maps are its
 * layers. */
Test(tex, depth_array_layers_are_separate_targets) {
    shadow_array_t a = {0};
    cr_assert(shadow_array_resize(&a, 3, 8, 0), "%s", log_last_error());
    cr_expect_eq(a.depth.target, (unsigned)GL_TEXTURE_2D_ARRAY);
    cr_expect_eq(a.depth.layers, 3);
    for (int i = 0; i < 3; i++) {
        cr_expect_eq(a.maps[i].layer, i);
        cr_expect_eq(a.maps[i].depth.id, a.depth.id, "map %d does not share the array", i);
        fbo_bind(&a.maps[i].fbo);
        glClearDepth(0.2 + 0.3 * i);
        glClear(GL_DEPTH_BUFFER_BIT);
    }
    glClearDepth(1.0);
    char dir[512];
    snprintf(dir, sizeof dir, "%s/common/shaders", SHADELAB_ROOT_DIR);
    dbg_t *dbg = dbg_create(dir);
    cr_assert(dbg);
    for (int i = 0; i < 3; i++) {
        img_t img = {0};
        cr_assert(tex_read(&a.depth, i, &img));
        cr_expect_float_eq(img_px(&img, 5, 2)[0], 0.2f + 0.3f * (float)i, 1e-6f, "layer %d reads %f", i,
                           img_px(&img, 5, 2)[0]);
        img_free(&img);
        ctx_bind_target(ctx);
        dbg_begin(dbg, 16, 16);
        a.maps[i].orthographic = true; /* the viewer shows the stored depth itself, ^0.6 */
        shadow_map_show(&a.maps[i], dbg, (dbg_rect_t){0});
        cr_assert(ctx_read_rgba(ctx, &img));
        float want = powf(0.2f + 0.3f * (float)i, 0.6f);
        cr_expect_float_eq(img_px(&img, 8, 8)[0], want, 2.0f / 255.0f, "layer %d is shown as %f, not %f", i,
                           img_px(&img, 8, 8)[0], want);
        img_free(&img);
    }
    img_t img = {0};
    log_clear_error();
    cr_expect(!tex_read(&a.depth, 3, &img), "a layer past the last is refused");
    cr_expect(log_last_error()[0] != '\0');
    cr_expect(!shadow_array_resize(&(shadow_array_t){0}, SHADOW_ARRAY_MAX + 1, 8, 0));
    dbg_destroy(dbg);
    shadow_array_destroy(&a);
    cr_expect_eq(a.depth.id, 0u);
    shadow_array_destroy(&a); /* twice is harmless */
}

Test(tex, bad_sizes_are_refused) {
    tex_t t;
    log_clear_error();
    cr_expect(!tex_create(&t, &(tex_desc_t){.width = 0, .height = 4}));
    cr_expect(log_last_error()[0] != '\0');
}

/* The viewer's DEPTH mode shows (z_eye - n) / (f - n) with a display
 * exponent of 0.6, for a perspective depth buffer value d. */
Test(tex, depth_view_linearises) {
    const float n = 0.5f, f = 20.0f, d = 0.9f;
    tex_t depth;
    cr_assert(tex_create(&depth, &(tex_desc_t){.kind = TEX_DEPTH, .width = 4, .height = 4}));
    fbo_t fbo;
    cr_assert(fbo_create(&fbo, &(fbo_desc_t){.depth = &depth}));
    fbo_bind(&fbo);
    glClearDepth(d);
    glClear(GL_DEPTH_BUFFER_BIT);
    char dir[512];
    snprintf(dir, sizeof dir, "%s/common/shaders", SHADELAB_ROOT_DIR);
    dbg_t *dbg = dbg_create(dir);
    cr_assert(dbg);
    ctx_bind_target(ctx);
    dbg_begin(dbg, 16, 16);
    dbg_draw_texture(dbg, &depth, &(dbg_tex_view_t){.mode = DBG_TEX_DEPTH, .znear = n, .zfar = f});
    img_t img = {0};
    cr_assert(ctx_read_rgba(ctx, &img));
    float z = 2.0f * n * f / (f + n - (2.0f * d - 1.0f) * (f - n));
    float want = powf((z - n) / (f - n), 0.6f);
    cr_expect_float_eq(img_px(&img, 8, 8)[0], want, 2.0f / 255.0f, "viewer shows %f, definition gives %f",
                       img_px(&img, 8, 8)[0], want);
    img_free(&img);
    dbg_destroy(dbg);
    fbo_destroy(&fbo);
    tex_destroy(&depth);
}

/* dbg_show_reference: the reference as it is, or its difference from the
 * frame (the largest channel's) through the heat map; a frame of another
 * size is refused. */
Test(tex, dbg_reference_and_its_error) {
    char dir[512];
    snprintf(dir, sizeof dir, "%s/common/shaders", SHADELAB_ROOT_DIR);
    dbg_t *dbg = dbg_create(dir);
    cr_assert(dbg);
    img_t ref = {0}, frame = {0}, small = {0}, shown = {0};
    cr_assert(img_alloc(&ref, 4, 4, 3) && img_alloc(&frame, 4, 4, 4) && img_alloc(&small, 2, 2, 4));
    for (int i = 0; i < 16; i++) ref.data[3 * i + 1] = 0.5f, frame.data[4 * i + 1] = 0.5f + (i == 5 ? 0.2f : 0.0f);
    tex_t tex = {0};
    ctx_bind_target(ctx);
    dbg_begin(dbg, 16, 16);
    cr_assert(dbg_show_reference(dbg, &tex, &ref, NULL, 0.25f, (dbg_rect_t){0, 0, 16, 16}));
    cr_assert(ctx_read_rgba(ctx, &shown));
    cr_expect_float_eq(img_px(&shown, 8, 8)[1], 0.5f, 2.0f / 255.0f, "the reference shown as it is");
    img_free(&shown);
    cr_assert(dbg_show_reference(dbg, &tex, &ref, &frame, 0.25f, (dbg_rect_t){0, 0, 16, 16}));
    cr_expect_float_eq(ref.data[3 * 5], 0.2f, 1e-6f, "the error of the pixel that differs");
    cr_expect_float_eq(ref.data[3 * 6], 0.0f, 1e-6f, "no error where they agree");
    log_set_quiet(true);
    cr_expect(!dbg_show_reference(dbg, &tex, &ref, &small, 0.25f, (dbg_rect_t){0, 0, 16, 16}));
    img_free(&ref), img_free(&frame), img_free(&small);
    tex_destroy(&tex);
    dbg_destroy(dbg);
}

Test(dbg, colour_maps) {
    float lo[3], hi[3], mid[3];
    dbg_cmap(DBG_CMAP_HEAT, 0.0f, lo);
    dbg_cmap(DBG_CMAP_HEAT, 1.0f, hi);
    cr_expect(lo[0] + lo[1] + lo[2] < 0.05f, "heat starts black");
    cr_expect(hi[0] > 0.9f && hi[1] > 0.9f, "heat ends pale yellow");
    /* Lightness grows along the heat map (readable in grey). */
    float prev = -1.0f;
    for (int i = 0; i <= 20; i++) {
        float c[3];
        dbg_cmap(DBG_CMAP_HEAT, (float)i / 20.0f, c);
        float y = 0.2126f * c[0] + 0.7152f * c[1] + 0.0722f * c[2];
        cr_expect(y >= prev, "heat map lightness decreases at %d", i);
        prev = y;
    }
    dbg_cmap(DBG_CMAP_DIVERGING, 0.5f, mid);
    cr_expect(fabsf(mid[0] - mid[2]) < 0.01f, "diverging is neutral in the middle");
    dbg_cmap(DBG_CMAP_DIVERGING, 0.0f, lo);
    dbg_cmap(DBG_CMAP_DIVERGING, 1.0f, hi);
    cr_expect(lo[2] > lo[0] && hi[0] > hi[2], "blue below, red above");
}

Test(dbg, contact_sheet_tiles_and_labels) {
    img_t imgs[3] = {0};
    for (int i = 0; i < 3; i++) {
        img_alloc(&imgs[i], 20, 10, 3);
        for (int p = 0; p < 20 * 10 * 3; p++) imgs[i].data[p] = (float)(i + 1) / 4.0f;
    }
    const char *labels[] = {"a", "b", "c"};
    img_t sheet = {0};
    cr_assert(dbg_contact_sheet(imgs, labels, 3, 2, &sheet));
    cr_expect(sheet.width > 40 && sheet.height > 20, "two columns, two rows");
    /* The second image starts one cell (20 + 8 px padding) right of the first. */
    cr_expect_float_eq(img_px(&sheet, 8 + 28 + 5, 8 + 24 + 5)[0], 0.5f, 1e-6f);
    cr_expect_float_eq(img_px(&sheet, 8 + 5, 8 + (10 + 24 + 8) + 24 + 5)[0], 0.75f, 1e-6f);
    /* The label row is not empty. */
    bool text = false;
    for (int x = 8; x < 28; x++)
        for (int y = 8; y < 8 + 24; y++) text |= img_px(&sheet, x, y)[0] > 0.9f;
    cr_expect(text, "labels are drawn");
    for (int i = 0; i < 3; i++) img_free(&imgs[i]);
    img_free(&sheet);
    cr_expect(!dbg_contact_sheet(imgs, labels, 0, 2, &sheet));
}

/* The help overlay's text block: a lab's worth of long lines fits an
 * 800 x 450 window (wrapped, in columns), no row is wider than its column,
 * and a word longer than a column is broken rather than spilling over. */
Test(dbg, text_block_wraps_and_fits_small_windows) {
    enum { N = 30 }; /* as many lines as the largest lab's help: 7 views, 14 parameters, the keys */
    static char text[N][200];
    const char *lines[N];
    for (int i = 0; i < N; i++) {
        if (i % 9 == 0)
            snprintf(text[i], sizeof text[i], "%s", i ? "" : "Lab 99 - A lab with many parameters");
        else
            snprintf(text[i], sizeof text[i],
                     " parameter_%d [K]: what this parameter does, in a sentence long enough to need wrapping at "
                     "small sizes (%d to %d)",
                     i, i, 10 * i);
        lines[i] = text[i];
    }
    static const int sizes[3][2] = {{800, 450}, {1100, 620}, {1920, 1080}};
    for (int s = 0; s < 3; s++) {
        dbg_rect_t r = {12, 12, sizes[s][0] - 24, sizes[s][1] - 24};
        dbg_text_layout_t l = dbg_text_block_layout(lines, N, r, 1.3f);
        cr_expect(l.fits, "%dx%d: %d rows do not fit %d columns of %d rows", sizes[s][0], sizes[s][1], l.rows,
                  l.columns, l.rows_per_column);
        cr_expect(l.widest <= l.column_width, "%dx%d: a row %d px wide in a %d px column", sizes[s][0], sizes[s][1],
                  l.widest, l.column_width);
        cr_expect(l.scale >= 0.75f && l.scale <= 1.3f);
        if (s == 2) cr_expect(l.scale == 1.3f, "a large window keeps the largest scale (got %g)", l.scale);
    }
    const char *word[] = {"Supercalifragilisticexpialidocious_and_then_some_more_letters_without_any_space"};
    dbg_text_layout_t l = dbg_text_block_layout(word, 1, (dbg_rect_t){0, 0, 120, 200}, 1.0f);
    cr_expect(l.fits && l.widest <= l.column_width && l.rows > 1,
              "a word wider than the column is broken: %d rows, widest %d of %d", l.rows, l.widest, l.column_width);
}
