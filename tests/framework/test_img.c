/* test_img — img.h: file round trips, comparison metrics, and failures that
 * must be reported (never crash) with the offending path in the message. */
#define _XOPEN_SOURCE 700 /* mkdtemp, nftw */

#include <criterion/criterion.h>

#include <ftw.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "shadelab/img.h"
#include "shadelab/log.h"
#include "tmpdir.h"

enum { W = 16, H = 8 };

static void setup(void) {
    tmpdir_create("shadelab_test_img");
    log_set_quiet(true);
    log_clear_error();
}

static void teardown(void) { tmpdir_remove(); }

TestSuite(img, .init = setup, .fini = teardown);

/* RGBA gradient in [lo, hi]: every pixel differs, alpha is not 1 so that any
 * premultiplication on the way through the file would show. */
static void gradient(img_t *img, float lo, float hi) {
    cr_assert(img_alloc(img, W, H, 4));
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            float *p = img_px(img, x, y);
            float u = (float)x / (W - 1), v = (float)y / (H - 1);
            p[0] = lo + (hi - lo) * u;
            p[1] = lo + (hi - lo) * v;
            p[2] = lo + (hi - lo) * (1.0f - u * v);
            p[3] = 0.25f + 0.75f * u;
        }
}

static void write_file(const char *path, const void *bytes, size_t n) {
    FILE *f = fopen(path, "wb");
    cr_assert_not_null(f, "cannot create %s", path);
    cr_assert_eq(fwrite(bytes, 1, n, f), n);
    fclose(f);
}

static float max_abs_diff(const img_t *a, const img_t *b) {
    float m = 0.0f;
    size_t n = (size_t)a->width * (size_t)a->height * (size_t)a->channels;
    for (size_t i = 0; i < n; ++i) m = fmaxf(m, fabsf(a->data[i] - b->data[i]));
    return m;
}

Test(img, png_round_trip_is_8bit_exact) {
    img_t a = {0}, b = {0};
    gradient(&a, 0.0f, 1.0f);
    cr_assert(img_write(&a, tmp_path("g.png")), "%s", log_last_error());
    cr_assert(img_read(&b, tmp_path("g.png")), "%s", log_last_error());
    cr_assert_eq(b.width, W);
    cr_assert_eq(b.height, H);
    cr_assert_eq(b.channels, 4);
    /* Top row first: pixel (0,0) has v = 0, the last row v = 1. */
    cr_assert_float_eq(img_px(&b, 0, 0)[1], 0.0f, 1e-6f);
    cr_assert_float_eq(img_px(&b, 0, H - 1)[1], 1.0f, 1e-6f);
    cr_assert_leq(max_abs_diff(&a, &b), 1.0f / 255.0f + 1e-6f);
    img_free(&a);
    img_free(&b);
}

Test(img, png_clamps_out_of_range_values) {
    img_t a = {0}, b = {0};
    cr_assert(img_alloc(&a, 2, 1, 1));
    a.data[0] = -0.5f;
    a.data[1] = 3.0f;
    cr_assert(img_write(&a, tmp_path("c.png")), "%s", log_last_error());
    cr_assert(img_read(&b, tmp_path("c.png")), "%s", log_last_error());
    cr_assert_eq(b.channels, 1);
    cr_assert_float_eq(b.data[0], 0.0f, 1e-6f);
    cr_assert_float_eq(b.data[1], 1.0f, 1e-6f);
    img_free(&a);
    img_free(&b);
}

Test(img, exr_round_trip_is_exact) {
    img_t a = {0}, b = {0};
    gradient(&a, -1.0f, 8.0f); /* HDR values must survive unclamped */
    cr_assert(img_write(&a, tmp_path("g.exr")), "%s", log_last_error());
    cr_assert(img_read(&b, tmp_path("g.exr")), "%s", log_last_error());
    cr_assert_eq(b.width, W);
    cr_assert_eq(b.height, H);
    cr_assert_eq(b.channels, 4);
    cr_assert_eq(memcmp(a.data, b.data, sizeof(float) * W * H * 4), 0);
    img_free(&a);
    img_free(&b);
}

Test(img, compare_identical_is_zero) {
    img_t a = {0};
    gradient(&a, 0.0f, 1.0f);
    img_compare_t r = img_compare(&a, &a, 0.0, 99.0);
    cr_assert(r.ok);
    cr_assert_eq(r.mean_error, 0.0);
    cr_assert_eq(r.max_error, 0.0);
    cr_assert_eq(r.p_error, 0.0);
    cr_assert_eq(r.fraction_over, 0.0);
    img_free(&a);
}

Test(img, compare_detects_changed_pixels) {
    img_t a = {0}, b = {0};
    gradient(&a, 0.0f, 1.0f);
    gradient(&b, 0.0f, 1.0f);
    for (int i = 0; i < 10; ++i) /* 10 of 128 pixels, one channel each */
        img_px(&b, i, 3)[i % 4] += 0.5f;
    img_compare_t r = img_compare(&a, &b, 0.1, 99.0);
    cr_assert(r.ok);
    cr_assert_float_eq(r.fraction_over, 10.0 / (W * H), 1e-9);
    cr_assert_float_eq(r.max_error, 0.5, 1e-6);
    cr_assert_float_eq(r.mean_error, 10 * 0.5 / (W * H), 1e-6);
    cr_assert_float_eq(r.p_error, 0.5, 1e-6); /* 99th percentile lands in the changed tail */
    r = img_compare(&a, &b, 0.1, 50.0);
    cr_assert_eq(r.p_error, 0.0);
    r = img_compare(&a, &b, 0.6, 99.0);
    cr_assert_eq(r.fraction_over, 0.0);
    img_free(&a);
    img_free(&b);
}

Test(img, compare_rejects_size_mismatch) {
    img_t a = {0}, b = {0};
    cr_assert(img_alloc(&a, 4, 4, 3));
    cr_assert(img_alloc(&b, 4, 4, 4));
    cr_assert_not(img_compare(&a, &b, 0.0, 99.0).ok);
    img_free(&a);
    img_free(&b);
}

Test(img, diff_is_a_heat_map) {
    img_t a = {0}, b = {0}, d = {0};
    cr_assert(img_alloc(&a, 3, 1, 4));
    cr_assert(img_alloc(&b, 3, 1, 4));
    img_px(&b, 1, 0)[2] = 0.1f;         /* 0.1 * gain 10 = 1: saturated, white */
    img_px(&b, 2, 0)[3] = -0.1f / 3.0f; /* t = 1/3: pure red */
    cr_assert(img_diff(&a, &b, 10.0f, &d));
    cr_assert_eq(d.channels, 3);
    cr_assert_eq(d.width, 3);
    for (int k = 0; k < 3; ++k) {
        cr_assert_float_eq(img_px(&d, 0, 0)[k], 0.0f, 1e-6f);
        cr_assert_float_eq(img_px(&d, 1, 0)[k], 1.0f, 1e-5f);
    }
    cr_assert_float_eq(img_px(&d, 2, 0)[0], 1.0f, 1e-5f);
    cr_assert_float_eq(img_px(&d, 2, 0)[1], 0.0f, 1e-5f);
    cr_assert_float_eq(img_px(&d, 2, 0)[2], 0.0f, 1e-5f);
    img_free(&d);
    img_free(&b);
    cr_assert(img_alloc(&b, 2, 1, 4));
    cr_assert_not(img_diff(&a, &b, 1.0f, &d));
    cr_assert_null(d.data);
    img_free(&a);
    img_free(&b);
}

static void assert_read_fails(const char *path) {
    img_t b = {0};
    log_clear_error();
    cr_assert_not(img_read(&b, path));
    cr_assert_null(b.data);
    cr_assert_eq(b.width, 0);
    cr_assert_neq(log_last_error()[0], '\0');
    cr_assert_not_null(strstr(log_last_error(), path), "message lacks the path: %s", log_last_error());
}

Test(img, missing_file_fails_with_message) {
    assert_read_fails(tmp_path("does_not_exist.png"));
    cr_assert_not_null(strstr(log_last_error(), "cannot read image"));
}

Test(img, corrupt_exr_fails_with_message) {
    const char text[] = "this is not an OpenEXR file\n";
    write_file(tmp_path("text.exr"), text, sizeof text - 1);
    assert_read_fails(tmp_path("text.exr"));
}

Test(img, truncated_png_fails_with_message) {
    img_t a = {0};
    gradient(&a, 0.0f, 1.0f);
    char path[256];
    snprintf(path, sizeof path, "%s", tmp_path("t.png"));
    cr_assert(img_write(&a, path), "%s", log_last_error());
    img_free(&a);
    FILE *f = fopen(path, "rb");
    cr_assert_not_null(f);
    unsigned char buf[4096];
    size_t n = fread(buf, 1, sizeof buf, f);
    fclose(f);
    cr_assert_gt(n, 100u);
    write_file(path, buf, n / 2); /* header intact, pixel data cut off */
    assert_read_fails(path);
}

Test(img, write_failures_are_reported) {
    img_t a = {0};
    cr_assert(img_alloc(&a, 2, 2, 3));
    const char *nodir = "/tmp/shadelab_no_such_dir_for_tests/x.png";
    cr_assert_not(img_write(&a, nodir));
    cr_assert_not_null(strstr(log_last_error(), nodir), "%s", log_last_error());
    log_clear_error();
    cr_assert_not(img_write(&a, tmp_path("x.bmpx")));
    cr_assert_not_null(strstr(log_last_error(), "x.bmpx"), "%s", log_last_error());
    img_free(&a);
}

/* The box filter: each output the mean of its block, channels kept, the
 * rows and columns left over dropped; nothing left is refused. */
Test(img, box_downsample_averages_blocks) {
    img_t in, out;
    cr_assert(img_alloc(&in, 7, 4, 2));
    for (int y = 0; y < 4; y++)
        for (int x = 0; x < 7; x++) img_px(&in, x, y)[0] = (float)(x + 10 * y), img_px(&in, x, y)[1] = 1.0f;
    cr_assert(img_box_downsample(&in, 3, &out));
    cr_expect(out.width == 2 && out.height == 1 && out.channels == 2, "%dx%dx%d", out.width, out.height, out.channels);
    /* block (0, 0): x 0..2, y 0..2: mean x 1, mean y 1 -> 11; block (1, 0): 4 + 10 = 14 */
    cr_expect_float_eq(img_px(&out, 0, 0)[0], 11.0f, 1e-5f);
    cr_expect_float_eq(img_px(&out, 1, 0)[0], 14.0f, 1e-5f);
    cr_expect_float_eq(img_px(&out, 1, 0)[1], 1.0f, 1e-6f);
    img_free(&out);
    cr_expect(!img_box_downsample(&in, 5, &out), "a 7x4 image has no 5x5 block");
    cr_expect(!img_box_downsample(&in, 0, &out));
    img_free(&in);
}
