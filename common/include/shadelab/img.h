/* img — images on the CPU, read and written through OpenImageIO.
 *
 * An img_t is always float, row 0 at the top, channels interleaved. PNG is
 * written as 8-bit sRGB-encoded values as they are (no conversion: the values
 * are already display values), EXR/HDR as linear float. Alpha is kept as
 * stored (straight): nothing is premultiplied on read or write. Reading,
 * writing and comparing use the image module (image.cpp, a shared module
 * next to the build's libraries), loaded on the first call that needs it:
 * programs that never touch an image file do not load OpenImageIO. */
#ifndef SHADELAB_IMG_H
#define SHADELAB_IMG_H

#include <stdbool.h>
#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct img_t {
    int width, height, channels; /* channels: 1..4 */
    float *data;                 /* width * height * channels floats, row 0 = top */
} img_t;

/* Allocates a zero-filled image. Returns false (and logs) on bad sizes. */
bool img_alloc(img_t *img, int width, int height, int channels);
void img_free(img_t *img); /* safe on a zeroed img_t */
/* A box filter: *out (allocated here) is in averaged over factor x factor
 * blocks, (width / factor) x (height / factor), the same channels; rows or
 * columns left over are dropped. False (logged) when nothing is left. */
bool img_box_downsample(const img_t *in, int factor, img_t *out);

static inline float *img_px(const img_t *img, int x, int y) {
    return img->data + ((size_t)y * (size_t)img->width + (size_t)x) * (size_t)img->channels;
}

/* Reads PNG/JPEG/EXR/HDR/... into float. A missing or unreadable file logs
 * "path: cannot read image: <reason>" and returns false, leaving img zeroed. */
bool img_read(img_t *img, const char *path);

/* Writes by extension: .png (8-bit, values clamped to [0,1], NaN -> 0), .exr
 * (32-bit float, exact), .hdr (RGBE: RGB only, grey replicated, alpha dropped
 * with a warning). Creates no directories. Returns false and logs on failure. */
bool img_write(const img_t *img, const char *path);

/* Comparison of two images of the same size and channel count. */
typedef struct img_compare_t {
    bool ok;              /* false when sizes/channels differ (then nothing else is set) */
    double mean_error;    /* mean over all pixels of the max abs channel difference */
    double max_error;     /* largest per-pixel error */
    double p_error;       /* the error at the given percentile (e.g. 99th) */
    double fraction_over; /* fraction of pixels whose error exceeds `threshold` */
} img_compare_t;

/* Compares with OpenImageIO's ImageBufAlgo::compare for the max and a
 * per-pixel pass for the mean (OIIO's own mean averages over channels, not
 * the per-pixel max documented above), the percentile and the fraction.
 * threshold: per-pixel error counted as "different"; percentile in [0,100],
 * nearest rank (0 = smallest error, 100 = max_error). A NaN against a number
 * counts as an infinite error, so NaN renders never pass. */
img_compare_t img_compare(const img_t *a, const img_t *b, double threshold, double percentile);

/* out = max abs channel difference per pixel, scaled by `gain` and shown as a
 * heat map in RGB: 0 black, 1/3 red, 2/3 yellow, >= 1 white. Returns false on
 * mismatched sizes. out is allocated (its old contents are not freed). */
bool img_diff(const img_t *a, const img_t *b, float gain, img_t *out);

/* Where the image module is loaded from: $SHADELAB_IMAGE_PLUGIN, or the
 * build's own libshadelab_image.so. */
const char *img_module_path(void);

#ifdef __cplusplus
}
#endif
#endif
