/* img — images on the CPU. Allocation and the difference image are here;
 * reading, writing and comparison go through OpenImageIO in the image
 * module (image.cpp), loaded on first use: see img_plugin.h. */
#include "shadelab/img.h"

#include <dlfcn.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "img_plugin.h"
#include "shadelab/log.h"

#ifndef SHADELAB_IMAGE_PLUGIN_PATH
#define SHADELAB_IMAGE_PLUGIN_PATH "libshadelab_image.so"
#endif

bool img_alloc(img_t *img, int width, int height, int channels) {
    if (!img) {
        log_error("img_alloc: img is NULL (pass the address of an img_t)");
        return false;
    }
    memset(img, 0, sizeof *img);
    /* The size limit keeps width*height*channels*sizeof(float) far from overflow. */
    if (width <= 0 || height <= 0 || channels < 1 || channels > 4 || width > 65536 || height > 65536) {
        log_error("img_alloc: bad image size %dx%d with %d channels (need 1..65536 pixels "
                  "per side and 1..4 channels)",
                  width, height, channels);
        return false;
    }
    float *data = calloc((size_t)width * (size_t)height * (size_t)channels, sizeof(float));
    if (!data) {
        log_error("img_alloc: out of memory for a %dx%dx%d float image", width, height, channels);
        return false;
    }
    *img = (img_t){width, height, channels, data};
    return true;
}

void img_free(img_t *img) {
    if (!img) return;
    free(img->data);
    memset(img, 0, sizeof *img);
}

bool img_box_downsample(const img_t *in, int factor, img_t *out) {
    memset(out, 0, sizeof *out);
    int w = factor > 0 ? in->width / factor : 0, h = factor > 0 ? in->height / factor : 0, c = in->channels;
    if (w < 1 || h < 1) {
        log_error("img_box_downsample: a %dx%d image has no %dx%d block", in->width, in->height, factor, factor);
        return false;
    }
    if (!img_alloc(out, w, h, c)) return false;
    float scale = 1.0f / (float)(factor * factor);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            for (int k = 0; k < c; k++) {
                float sum = 0.0f; /* row by row, as a 2 x 2 halving adds its four */
                for (int j = 0; j < factor; j++)
                    for (int i = 0; i < factor; i++) sum += img_px(in, factor * x + i, factor * y + j)[k];
                img_px(out, x, y)[k] = scale * sum;
            }
    return true;
}

const char *img_module_path(void) {
    const char *env = getenv("SHADELAB_IMAGE_PLUGIN");
    return env && *env ? env : SHADELAB_IMAGE_PLUGIN_PATH;
}

/* The module, loaded once; NULL (logged each time) when it cannot be. */
static const img_plugin_t *module(const char *what) {
    static const img_plugin_t *loaded;
    static const img_host_t host = {log_vmsg, img_alloc, img_free};
    if (loaded) return loaded;
    const char *path = img_module_path();
    void *so = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    img_plugin_entry_t entry = so ? (img_plugin_entry_t)dlsym(so, IMG_PLUGIN_ENTRY) : NULL;
    const img_plugin_t *p = entry ? entry(&host) : NULL;
    if (!p || p->version != IMG_PLUGIN_VERSION) {
        log_error("%s: cannot load the image module %s: %s (rebuild the kit with ./lab build, or point "
                  "SHADELAB_IMAGE_PLUGIN at libshadelab_image.so)",
                  what, path,
                  so ? (p ? "it was built for another version of the kit" : "it has no entry point") : dlerror());
        if (so) dlclose(so);
        return NULL;
    }
    return loaded = p;
}

bool img_read(img_t *img, const char *path) {
    if (img) memset(img, 0, sizeof *img);
    const img_plugin_t *m = module("img_read");
    return m && m->read(img, path);
}

bool img_write(const img_t *img, const char *path) {
    const img_plugin_t *m = module("img_write");
    return m && m->write(img, path);
}

img_compare_t img_compare(const img_t *a, const img_t *b, double threshold, double percentile) {
    const img_plugin_t *m = module("img_compare");
    return m ? m->compare(a, b, threshold, percentile) : (img_compare_t){0};
}

static bool same_shape(const img_t *a, const img_t *b) {
    return a && b && a->data && b->data && a->width > 0 && a->height > 0 && a->width == b->width &&
           a->height == b->height && a->channels == b->channels;
}

bool img_diff(const img_t *a, const img_t *b, float gain, img_t *out) {
    if (!out) {
        log_error("img_diff: out is NULL (pass the address of an img_t)");
        return false;
    }
    memset(out, 0, sizeof *out);
    if (!same_shape(a, b)) {
        log_error("img_diff: images differ in size or channels (%dx%dx%d vs %dx%dx%d)", a ? a->width : 0,
                  a ? a->height : 0, a ? a->channels : 0, b ? b->width : 0, b ? b->height : 0, b ? b->channels : 0);
        return false;
    }
    if (!img_alloc(out, a->width, a->height, 3)) return false;
    size_t n = (size_t)a->width * (size_t)a->height, c = (size_t)a->channels;
    for (size_t i = 0; i < n; i++) {
        /* Per-pixel error = max abs channel difference; equal values (equal
         * infinities included) are 0 and a NaN against anything else is
         * infinitely wrong, as in img_compare. */
        double e = 0.0;
        for (size_t k = 0; k < c; k++) {
            float x = a->data[i * c + k], y = b->data[i * c + k];
            if (x == y) continue;
            double d = fabs((double)x - (double)y);
            e = isnan(d) ? INFINITY : fmax(e, d);
        }
        /* Heat ramp over t in [0,1]: black -> red -> yellow -> white, so
         * small errors stay dark and saturated ones stand out. */
        double t = e * (double)gain;
        t = isnan(t) ? 1.0 : fmin(1.0, fmax(0.0, t));
        float *px = out->data + i * 3;
        px[0] = (float)fmin(1.0, 3.0 * t);
        px[1] = (float)fmin(1.0, fmax(0.0, 3.0 * t - 1.0));
        px[2] = (float)fmax(0.0, 3.0 * t - 2.0);
    }
    return true;
}
