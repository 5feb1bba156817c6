/* img_plugin.h — between img.c and the image module (image.cpp, built as a
 * shared module and loaded with dlopen on the first image read, write or
 * comparison). Internal to the framework. */
#ifndef SHADELAB_IMG_PLUGIN_H
#define SHADELAB_IMG_PLUGIN_H

#include <stdarg.h>

#include "shadelab/img.h"
#include "shadelab/log.h"

#ifdef __cplusplus
extern "C" {
#endif

#define IMG_PLUGIN_VERSION 1

/* What the host lends the module: its log and its allocator. */
typedef struct img_host_t {
    void (*vlog)(log_level_t level, const char *file, int line, const char *fmt, va_list ap);
    bool (*alloc)(img_t *img, int width, int height, int channels);
    void (*free)(img_t *img);
} img_host_t;

/* What the module does: img.h's functions of the same names. */
typedef struct img_plugin_t {
    int version; /* IMG_PLUGIN_VERSION */
    bool (*read)(img_t *img, const char *path);
    bool (*write)(const img_t *img, const char *path);
    img_compare_t (*compare)(const img_t *a, const img_t *b, double threshold, double percentile);
} img_plugin_t;

/* The module's one exported symbol. */
typedef const img_plugin_t *(*img_plugin_entry_t)(const img_host_t *host);
#define IMG_PLUGIN_ENTRY "shadelab_image_plugin"

#ifdef __cplusplus
}
#endif
#endif
