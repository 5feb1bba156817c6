/* dbg — debug drawing: what a technique computes, made visible.
 *
 * - a texture viewer (colour, a channel, linearised depth, false-colour heat
 *   maps and diverging maps with a legend),
 * - lines in 3D (vectors, frusta, edges), batched and drawn in one call,
 * - text and colour legends drawn into the image itself, so headless PNGs
 *   carry their labels,
 * - labelled contact sheets of several images (on the CPU).
 *
 * Rectangles are in pixels of the bound target with the origin at the top
 * left; a zero rect means the whole target. Call dbg_begin() with the
 * target's size before drawing (the app does this for every frame). */
#ifndef SHADELAB_DBG_H
#define SHADELAB_DBG_H

#include <stdbool.h>

#include <cglm/cglm.h>

#include "shadelab/img.h"
#include "shadelab/tex.h"

#ifdef __cplusplus
extern "C" {
#endif

/* What a lab lists as its debug views (LAB_MAIN's .views). */
typedef struct dbg_view_def_t {
    const char *name; /* used by --view and in file names */
    const char *help; /* one line shown in the UI, --list and the README */
} dbg_view_def_t;

typedef struct dbg_rect_t {
    int x, y, w, h;
} dbg_rect_t;

typedef enum dbg_tex_mode_t {
    DBG_TEX_COLOR = 0, /* RGB as it is */
    DBG_TEX_CHANNEL,   /* one channel as grey */
    DBG_TEX_DEPTH,     /* a depth buffer, linearised with near/far (grey, near = dark) */
    DBG_TEX_HEAT,      /* one channel through the heat colour map, range min..max */
    DBG_TEX_DIVERGING, /* one channel through blue-white-red, range min..max (white at the middle) */
} dbg_tex_mode_t;

typedef struct dbg_tex_view_t {
    dbg_tex_mode_t mode;
    int channel;       /* CHANNEL/HEAT/DIVERGING: which channel (0 = r) */
    float min, max;    /* HEAT/DIVERGING range; both 0 = 0..1 */
    float znear, zfar; /* DEPTH: the projection's planes */
    bool orthographic; /* DEPTH: depth is already linear */
    int face;          /* cube maps: 0..5; array textures: the layer */
    dbg_rect_t rect;
} dbg_tex_view_t;

typedef enum dbg_cmap_t { DBG_CMAP_HEAT = 0, DBG_CMAP_DIVERGING } dbg_cmap_t;

typedef struct dbg_t dbg_t;

/* common_shader_dir: the directory of the framework's shaders. */
dbg_t *dbg_create(const char *common_shader_dir);
void dbg_destroy(dbg_t *dbg);

void dbg_begin(dbg_t *dbg, int target_width, int target_height);

void dbg_draw_texture(dbg_t *dbg, const tex_t *tex, const dbg_tex_view_t *view);

/* The labs' background: a gradient from the horizon to the zenith over the
 * whole target (depth test off; draw it before the scene). */
void dbg_draw_sky(dbg_t *dbg);

/* |a - b| per pixel (largest channel) times gain through the heat map;
 * the textures may differ in size (both are stretched over the rect). */
void dbg_draw_difference(dbg_t *dbg, const tex_t *a, const tex_t *b, float gain, dbg_rect_t rect);

/* Lines: queued in world space and drawn by dbg_flush_lines with a matrix. */
void dbg_line(dbg_t *dbg, const vec3 a, const vec3 b, const vec3 color);
/* The 12 edges of the frustum whose clip-space cube maps through inv_view_proj. */
void dbg_frustum(dbg_t *dbg, const mat4 inv_view_proj, const vec3 color);
void dbg_flush_lines(dbg_t *dbg, const mat4 view_proj, bool depth_test);

/* Text at a pixel position (top-left), scale 1 = 7 px high glyphs, on a dark
 * box so it reads over any image. */
void dbg_text(dbg_t *dbg, int x, int y, float scale, const vec3 color, const char *text);
/* Many lines of text in a rectangle (the help overlay): each line wrapped
 * at spaces to its column (continuations indented), in as many columns (up
 * to 4) as the height needs, at the largest scale up to max_scale (down to
 * 0.75) at which everything fits; on a dark panel. The layout alone (no GL,
 * for tests): what scale and columns were chosen, the rows per column, the
 * widest row in pixels against the column's width, and whether all fit. */
typedef struct dbg_text_layout_t {
    float scale;
    int columns, rows, rows_per_column;
    int widest, column_width; /* pixels */
    bool fits;
} dbg_text_layout_t;
dbg_text_layout_t dbg_text_block_layout(const char *const *lines, int count, dbg_rect_t rect, float max_scale);
void dbg_text_block(dbg_t *dbg, const char *const *lines, int count, dbg_rect_t rect, float max_scale,
                    const vec3 color);

/* A colour bar with its range printed at both ends and the middle. */
void dbg_legend(dbg_t *dbg, dbg_rect_t rect, dbg_cmap_t cmap, float min, float max, const char *label);
/* A reference image made on the CPU (RGB display values) over rect; or,
 * given the frame it is compared with (RGBA, the same size), their
 * difference (the largest channel's, written into the reference's first
 * channel) as heat from 0 to `top`, with a legend. *shown is the texture
 * made to hold it (kept by the caller, remade each call). */
bool dbg_show_reference(dbg_t *dbg, tex_t *shown, img_t *reference, const img_t *frame, float top, dbg_rect_t rect);
/* A filled rectangle (for swatches in legends), colour with alpha. */
void dbg_fill(dbg_t *dbg, dbg_rect_t rect, const vec4 color);

/* CPU colour maps (the GLSL versions in common/shaders/colormap.glsl match). */
void dbg_cmap(dbg_cmap_t cmap, float t, float rgb[3]);

/* Tiles images (any sizes, RGB or RGBA) into a sheet `cols` wide, each with
 * its label above it. The result is RGB. */
bool dbg_contact_sheet(const img_t *images, const char *const *labels, int count, int cols, img_t *out);

/* Draws text into a CPU image (RGB/RGBA) at pixel scale `scale`. */
void dbg_img_text(img_t *img, int x, int y, int scale, const float rgb[3], const char *text);

#ifdef __cplusplus
}
#endif
#endif
