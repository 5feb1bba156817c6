#include "shadelab/dbg.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <stb_easy_font.h>

#include "shadelab/gl.h"
#include "shadelab/log.h"
#include "shadelab/mesh.h"
#include "shadelab/shd.h"

#define DBG_MAX_LINES 65536

typedef struct line_vertex_t {
    float pos[3], color[3];
} line_vertex_t;
typedef struct overlay_vertex_t {
    float pos[2], color[4];
} overlay_vertex_t;

struct dbg_t {
    shd_t tex_prog, line_prog, overlay_prog, diff_prog, sky_prog;
    GLuint line_vao, line_vbo, overlay_vao, overlay_vbo;
    line_vertex_t *lines;
    int line_count; /* vertices */
    int width, height;
};

static bool make_stream(GLuint *vao, GLuint *vbo, int floats_pos, int floats_color) {
    glGenVertexArrays(1, vao);
    glGenBuffers(1, vbo);
    glBindVertexArray(*vao);
    glBindBuffer(GL_ARRAY_BUFFER, *vbo);
    GLsizei stride = (GLsizei)((size_t)(floats_pos + floats_color) * sizeof(float));
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, floats_pos, GL_FLOAT, GL_FALSE, stride, (void *)0);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, floats_color, GL_FLOAT, GL_FALSE, stride, (void *)((size_t)floats_pos * sizeof(float)));
    glBindVertexArray(0);
    return true;
}

dbg_t *dbg_create(const char *dir) {
    dbg_t *d = calloc(1, sizeof *d);
    if (!d) return NULL;
    d->lines = malloc(sizeof(line_vertex_t) * DBG_MAX_LINES * 2);
    shd_desc_t tex = {.vs = "fullscreen.vert", .fs = "dbg_texture.frag", .dirs = {dir}};
    shd_desc_t line = {.vs = "dbg_lines.vert", .fs = "dbg_lines.frag", .dirs = {dir}};
    shd_desc_t overlay = {.vs = "dbg_overlay.vert", .fs = "dbg_overlay.frag", .dirs = {dir}};
    shd_desc_t diff = {.vs = "fullscreen.vert", .fs = "dbg_difference.frag", .dirs = {dir}};
    shd_desc_t sky = {.vs = "fullscreen.vert", .fs = "sky.frag", .dirs = {dir}};
    if (!d->lines || !shd_create(&d->tex_prog, &tex) || !shd_create(&d->line_prog, &line) ||
        !shd_create(&d->overlay_prog, &overlay) || !shd_create(&d->diff_prog, &diff) ||
        !shd_create(&d->sky_prog, &sky)) {
        log_error("the debug-drawing shaders in %s did not build; is the framework's shader directory intact?", dir);
        dbg_destroy(d);
        return NULL;
    }
    make_stream(&d->line_vao, &d->line_vbo, 3, 3);
    make_stream(&d->overlay_vao, &d->overlay_vbo, 2, 4);
    return d;
}

void dbg_destroy(dbg_t *d) {
    if (!d) return;
    shd_destroy(&d->tex_prog);
    shd_destroy(&d->line_prog);
    shd_destroy(&d->overlay_prog);
    shd_destroy(&d->diff_prog);
    shd_destroy(&d->sky_prog);
    if (d->line_vao) glDeleteVertexArrays(1, &d->line_vao);
    if (d->line_vbo) glDeleteBuffers(1, &d->line_vbo);
    if (d->overlay_vao) glDeleteVertexArrays(1, &d->overlay_vao);
    if (d->overlay_vbo) glDeleteBuffers(1, &d->overlay_vbo);
    free(d->lines);
    free(d);
}

void dbg_begin(dbg_t *d, int w, int h) {
    d->width = w;
    d->height = h;
    d->line_count = 0;
}

/* Sets the viewport to a top-left-origin rect (zero = whole target). */
static void set_viewport(const dbg_t *d, dbg_rect_t r) {
    if (r.w <= 0 || r.h <= 0) r = (dbg_rect_t){0, 0, d->width, d->height};
    glViewport(r.x, d->height - r.y - r.h, r.w, r.h);
}

void dbg_draw_texture(dbg_t *d, const tex_t *tex, const dbg_tex_view_t *v) {
    dbg_tex_view_t z = {0};
    if (!v) v = &z;
    int kind = tex->target == GL_TEXTURE_CUBE_MAP ? 1 : tex->target == GL_TEXTURE_2D_ARRAY ? 2 : 0;
    set_viewport(d, v->rect);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    shd_use(&d->tex_prog);
    /* A depth texture set up for sampler2DShadow cannot be read as a plain
     * sampler: switch comparison off while viewing and restore it after. */
    GLint compare = GL_NONE;
    glActiveTexture(GL_TEXTURE0 + (GLenum)kind); /* each sampler type on its own unit */
    glBindTexture(tex->target, tex->id);
    glGetTexParameteriv(tex->target, GL_TEXTURE_COMPARE_MODE, &compare);
    if (compare != GL_NONE) glTexParameteri(tex->target, GL_TEXTURE_COMPARE_MODE, GL_NONE);
    shd_set_int(&d->tex_prog, "u_tex", 0);
    shd_set_int(&d->tex_prog, "u_cube", 1);
    shd_set_int(&d->tex_prog, "u_array", 2);
    shd_set_int(&d->tex_prog, "u_kind", kind);
    shd_set_int(&d->tex_prog, "u_face", v->face);
    shd_set_int(&d->tex_prog, "u_mode", (int)v->mode);
    shd_set_int(&d->tex_prog, "u_channel", v->channel);
    float range[2] = {v->min, v->max};
    if (range[0] == 0.0f && range[1] == 0.0f) range[1] = 1.0f;
    shd_set_vec2(&d->tex_prog, "u_range", range);
    float nf[2] = {v->znear > 0 ? v->znear : 0.1f, v->zfar > 0 ? v->zfar : 100.0f};
    shd_set_vec2(&d->tex_prog, "u_near_far", nf);
    shd_set_int(&d->tex_prog, "u_ortho", v->orthographic);
    mesh_draw_fullscreen();
    if (compare != GL_NONE) glTexParameteri(tex->target, GL_TEXTURE_COMPARE_MODE, compare);
    glBindTexture(tex->target, 0);
    glActiveTexture(GL_TEXTURE0);
    set_viewport(d, (dbg_rect_t){0});
}

void dbg_draw_sky(dbg_t *d) {
    glDisable(GL_DEPTH_TEST);
    shd_use(&d->sky_prog);
    mesh_draw_fullscreen();
}

void dbg_draw_difference(dbg_t *d, const tex_t *a, const tex_t *b, float gain, dbg_rect_t rect) {
    set_viewport(d, rect);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    shd_use(&d->diff_prog);
    tex_bind(a, 0);
    tex_bind(b, 1);
    shd_set_int(&d->diff_prog, "u_a", 0);
    shd_set_int(&d->diff_prog, "u_b", 1);
    shd_set_float(&d->diff_prog, "u_gain", gain);
    mesh_draw_fullscreen();
    glActiveTexture(GL_TEXTURE0);
    set_viewport(d, (dbg_rect_t){0});
}

void dbg_line(dbg_t *d, const vec3 a, const vec3 b, const vec3 c) {
    if (d->line_count + 2 > DBG_MAX_LINES * 2) return;
    line_vertex_t *v = d->lines + d->line_count;
    memcpy(v[0].pos, a, sizeof v[0].pos);
    memcpy(v[1].pos, b, sizeof v[1].pos);
    memcpy(v[0].color, c, sizeof v[0].color);
    memcpy(v[1].color, c, sizeof v[1].color);
    d->line_count += 2;
}

void dbg_frustum(dbg_t *d, const mat4 inv, const vec3 color) {
    vec3 p[8];
    for (int i = 0; i < 8; i++) {
        vec4 c = {i & 1 ? 1.0f : -1.0f, i & 2 ? 1.0f : -1.0f, i & 4 ? 1.0f : -1.0f, 1.0f}, w;
        glm_mat4_mulv((vec4 *)inv, c, w);
        glm_vec3_scale(w, 1.0f / w[3], p[i]);
    }
    /* Corners differ in one bit along each edge. */
    for (int i = 0; i < 8; i++)
        for (int bit = 1; bit < 8; bit <<= 1)
            if (!(i & bit)) dbg_line(d, p[i], p[i | bit], color);
}

void dbg_flush_lines(dbg_t *d, const mat4 view_proj, bool depth_test) {
    if (!d->line_count) return;
    set_viewport(d, (dbg_rect_t){0});
    if (depth_test)
        glEnable(GL_DEPTH_TEST);
    else
        glDisable(GL_DEPTH_TEST);
    shd_use(&d->line_prog);
    shd_set_mat4(&d->line_prog, "u_view_proj", (const float *)view_proj);
    glBindVertexArray(d->line_vao);
    glBindBuffer(GL_ARRAY_BUFFER, d->line_vbo);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(sizeof(line_vertex_t) * (size_t)d->line_count), d->lines,
                 GL_STREAM_DRAW);
    glDrawArrays(GL_LINES, 0, d->line_count);
    glBindVertexArray(0);
    d->line_count = 0;
}

static void draw_overlay(dbg_t *d, const overlay_vertex_t *v, int count) {
    if (!count) return;
    set_viewport(d, (dbg_rect_t){0});
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    shd_use(&d->overlay_prog);
    shd_set_vec2(&d->overlay_prog, "u_target_size", (float[2]){(float)d->width, (float)d->height});
    glBindVertexArray(d->overlay_vao);
    glBindBuffer(GL_ARRAY_BUFFER, d->overlay_vbo);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(sizeof *v * (size_t)count), v, GL_STREAM_DRAW);
    glDrawArrays(GL_TRIANGLES, 0, count);
    glBindVertexArray(0);
    glDisable(GL_BLEND);
}

static void quad(overlay_vertex_t *out, float x0, float y0, float x1, float y1, const float c[4]) {
    const float xy[6][2] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y0}, {x1, y1}, {x0, y1}};
    for (int i = 0; i < 6; i++) {
        memcpy(out[i].pos, xy[i], sizeof xy[i]);
        memcpy(out[i].color, c, 4 * sizeof(float));
    }
}

void dbg_fill(dbg_t *d, dbg_rect_t r, const vec4 color) {
    overlay_vertex_t v[6];
    quad(v, (float)r.x, (float)r.y, (float)(r.x + r.w), (float)(r.y + r.h), color);
    draw_overlay(d, v, 6);
}

/* stb_easy_font emits quads of 4 vertices (x, y, z, rgba8): 16 bytes each. */
typedef struct easy_vertex_t {
    float x, y, z;
    unsigned char rgba[4];
} easy_vertex_t;

void dbg_text(dbg_t *d, int x, int y, float scale, const vec3 color, const char *text) {
    static easy_vertex_t quads[4 * 2000];
    int n = stb_easy_font_print(0, 0, (char *)text, NULL, quads, sizeof quads);
    int w = stb_easy_font_width((char *)text), h = stb_easy_font_height((char *)text);
    overlay_vertex_t *v = malloc(sizeof *v * (size_t)(n + 1) * 6);
    if (!v) return;
    const float box[4] = {0.0f, 0.0f, 0.0f, 0.6f};
    float pad = 3.0f * scale;
    quad(v, (float)x - pad, (float)y - pad, (float)x + (float)w * scale + pad, (float)y + (float)h * scale + pad * 0.3f,
         box);
    const float c[4] = {color[0], color[1], color[2], 1.0f};
    for (int q = 0; q < n; q++) {
        const easy_vertex_t *e = quads + q * 4;
        quad(v + 6 * (q + 1), (float)x + e[0].x * scale, (float)y + e[0].y * scale, (float)x + e[2].x * scale,
             (float)y + e[2].y * scale, c);
    }
    draw_overlay(d, v, (n + 1) * 6);
    free(v);
}

/* ---- text blocks --------------------------------------------------------------- */

#define BLOCK_GAP      14 /* pixels between columns */
#define BLOCK_INDENT   "    "
#define BLOCK_LINE_MAX 512

/* The next row of `line` from *pos that fits `width` pixels at `scale`
 * (broken at the last space that fits, or mid-word when one word is too
 * long), copied into row with the continuation indent when *pos > 0;
 * *pos moves past it. False at the end of the line. */
static bool next_row(const char *line, size_t *pos, int width, float scale, char row[BLOCK_LINE_MAX]) {
    size_t len = strlen(line), start = *pos;
    if (start > 0)
        while (start < len && line[start] == ' ') start++; /* continuations start at a word */
    if (start > len || (start == len && *pos > 0)) return false;
    const char *indent = *pos ? BLOCK_INDENT : "";
    size_t cut = start, hard = start; /* the longest prefix that fits ending at a word's end; at all */
    for (size_t end = start + 1; end <= len && end - start < BLOCK_LINE_MAX - 8; end++) {
        snprintf(row, BLOCK_LINE_MAX, "%s%.*s", indent, (int)(end - start), line + start);
        if ((float)stb_easy_font_width(row) * scale > (float)width) break;
        hard = end;
        if (end == len || line[end] == ' ') cut = end;
    }
    if (cut == start) cut = hard > start ? hard : start + 1; /* a word wider than the column is broken */
    if (cut > len) cut = len;
    snprintf(row, BLOCK_LINE_MAX, "%s%.*s", indent, (int)(cut - start), line + start);
    *pos = cut > 0 ? cut : 1; /* an empty line: one empty row */
    return true;
}

static int line_height(float scale) { return (int)ceilf(((float)stb_easy_font_height("X") + 2.0f) * scale); }

/* Counts the rows at a scale and column width; the widest row in *widest. */
static int count_rows(const char *const *lines, int count, int width, float scale, int *widest) {
    int rows = 0;
    *widest = 0;
    char row[BLOCK_LINE_MAX];
    for (int i = 0; i < count; i++)
        for (size_t pos = 0; next_row(lines[i], &pos, width, scale, row);) {
            rows++;
            int w = (int)ceilf((float)stb_easy_font_width(row) * scale);
            if (w > *widest) *widest = w;
        }
    return rows;
}

dbg_text_layout_t dbg_text_block_layout(const char *const *lines, int count, dbg_rect_t r, float max_scale) {
    dbg_text_layout_t best = {0};
    for (float scale = max_scale; scale >= 0.749f; scale -= 0.125f) {
        int per_column = (r.h - 8) / line_height(scale);
        for (int cols = 1; cols <= 4 && per_column > 0; cols++) {
            int width = (r.w - 8 - BLOCK_GAP * (cols - 1)) / cols, widest;
            if (width < 40) break;
            int rows = count_rows(lines, count, width, scale, &widest);
            best = (dbg_text_layout_t){scale, cols, rows, per_column, widest, width, rows <= per_column * cols};
            if (best.fits) return best;
        }
    }
    return best; /* the smallest scale, the most columns: what fits is drawn */
}

void dbg_text_block(dbg_t *d, const char *const *lines, int count, dbg_rect_t r, float max_scale, const vec3 color) {
    dbg_text_layout_t l = dbg_text_block_layout(lines, count, r, max_scale);
    if (l.columns < 1) return;
    int used_cols = (l.rows + l.rows_per_column - 1) / l.rows_per_column;
    if (used_cols > l.columns) used_cols = l.columns;
    int rows_shown = l.rows < l.rows_per_column ? l.rows : l.rows_per_column;
    dbg_fill(d,
             (dbg_rect_t){r.x, r.y, used_cols * l.column_width + (used_cols - 1) * BLOCK_GAP + 8,
                          rows_shown * line_height(l.scale) + 8},
             (vec4){0.0f, 0.0f, 0.0f, 0.72f});
    char row[BLOCK_LINE_MAX];
    int k = 0;
    for (int i = 0; i < count; i++)
        for (size_t pos = 0; next_row(lines[i], &pos, l.column_width, l.scale, row); k++) {
            int col = k / l.rows_per_column, at = k % l.rows_per_column;
            if (col >= l.columns) return;
            if (row[0])
                dbg_text(d, r.x + 4 + col * (l.column_width + BLOCK_GAP), r.y + 4 + at * line_height(l.scale), l.scale,
                         color, row);
        }
}

bool dbg_show_reference(dbg_t *d, tex_t *shown, img_t *ref, const img_t *frame, float top, dbg_rect_t rect) {
    int n = ref->width * ref->height;
    if (frame && (frame->width != ref->width || frame->height != ref->height || frame->channels < 3)) {
        log_error("dbg_show_reference: the frame is %dx%d, the reference %dx%d", frame->width, frame->height,
                  ref->width, ref->height);
        return false;
    }
    for (int i = 0; frame && i < n; i++) {
        float e = 0;
        for (int k = 0; k < 3; k++) e = fmaxf(e, fabsf(frame->data[frame->channels * i + k] - ref->data[3 * i + k]));
        ref->data[3 * i] = e;
    }
    tex_destroy(shown);
    if (!tex_create(shown,
                    &(tex_desc_t){.width = ref->width, .height = ref->height, .format = GL_RGB32F, .image = ref}))
        return false;
    dbg_draw_texture(
        d, shown,
        &(dbg_tex_view_t){.mode = frame ? DBG_TEX_HEAT : DBG_TEX_COLOR, .max = frame ? top : 0, .rect = rect});
    if (frame)
        dbg_legend(d, (dbg_rect_t){rect.x + rect.w - 280, rect.y + rect.h - 50, 240, 14}, DBG_CMAP_HEAT, 0.0f, top,
                   "error (display value)");
    return true;
}

void dbg_legend(dbg_t *d, dbg_rect_t r, dbg_cmap_t cmap, float min, float max, const char *label) {
    enum { STEPS = 64 };
    overlay_vertex_t v[(STEPS + 1) * 6];
    const float frame[4] = {0.0f, 0.0f, 0.0f, 0.7f};
    quad(v, (float)r.x - 2, (float)r.y - 2, (float)(r.x + r.w + 2), (float)(r.y + r.h + 2), frame);
    for (int i = 0; i < STEPS; i++) {
        float rgb[3], c[4];
        dbg_cmap(cmap, ((float)i + 0.5f) / STEPS, rgb);
        memcpy(c, rgb, sizeof rgb);
        c[3] = 1.0f;
        float x0 = (float)r.x + (float)r.w * (float)i / STEPS, x1 = (float)r.x + (float)r.w * (float)(i + 1) / STEPS;
        quad(v + 6 * (i + 1), x0, (float)r.y, x1, (float)(r.y + r.h), c);
    }
    draw_overlay(d, v, (STEPS + 1) * 6);
    char text[64];
    const float white[3] = {1, 1, 1};
    int ty = r.y + r.h + 6;
    snprintf(text, sizeof text, "%.3g", min);
    dbg_text(d, r.x, ty, 1.5f, white, text);
    snprintf(text, sizeof text, "%.3g", 0.5f * (min + max));
    dbg_text(d, r.x + r.w / 2 - 10, ty, 1.5f, white, text);
    snprintf(text, sizeof text, "%.3g", max);
    dbg_text(d, r.x + r.w - 6 * (int)strlen(text) * 3 / 2, ty, 1.5f, white, text);
    if (label) dbg_text(d, r.x, r.y - 18, 1.5f, white, label);
}

void dbg_cmap(dbg_cmap_t cmap, float t, float rgb[3]) {
    static const float heat[5][3] = {{0.000f, 0.000f, 0.016f},
                                     {0.341f, 0.063f, 0.431f},
                                     {0.737f, 0.216f, 0.329f},
                                     {0.976f, 0.557f, 0.035f},
                                     {0.988f, 1.000f, 0.643f}};
    static const float div[3][3] = {{0.231f, 0.298f, 0.753f}, {0.867f, 0.867f, 0.867f}, {0.706f, 0.016f, 0.149f}};
    t = fminf(fmaxf(t, 0.0f), 1.0f);
    const float(*stops)[3] = cmap == DBG_CMAP_HEAT ? heat : div;
    int segments = cmap == DBG_CMAP_HEAT ? 4 : 2;
    float s = t * (float)segments;
    int i = (int)s < segments ? (int)s : segments - 1;
    float f = s - (float)i;
    for (int c = 0; c < 3; c++) rgb[c] = stops[i][c] + (stops[i + 1][c] - stops[i][c]) * f;
}

/* ---- CPU images --------------------------------------------------------- */

void dbg_img_text(img_t *img, int x, int y, int scale, const float rgb[3], const char *text) {
    static easy_vertex_t quads[4 * 2000];
    int n = stb_easy_font_print(0, 0, (char *)text, NULL, quads, sizeof quads);
    for (int q = 0; q < n; q++) {
        const easy_vertex_t *e = quads + q * 4;
        int x0 = x + (int)(e[0].x * (float)scale), y0 = y + (int)(e[0].y * (float)scale);
        int x1 = x + (int)(e[2].x * (float)scale), y1 = y + (int)(e[2].y * (float)scale);
        for (int py = y0; py < y1; py++)
            for (int px = x0; px < x1; px++) {
                if (px < 0 || py < 0 || px >= img->width || py >= img->height) continue;
                float *p = img_px(img, px, py);
                for (int c = 0; c < 3 && c < img->channels; c++) p[c] = rgb[c];
            }
    }
}

bool dbg_contact_sheet(const img_t *images, const char *const *labels, int count, int cols, img_t *out) {
    if (count <= 0 || cols <= 0) {
        log_error("contact sheet: nothing to tile (%d images)", count);
        return false;
    }
    const int pad = 8, label_h = 24;
    int cell_w = 0, cell_h = 0;
    for (int i = 0; i < count; i++) {
        if (images[i].width > cell_w) cell_w = images[i].width;
        if (images[i].height > cell_h) cell_h = images[i].height;
    }
    int rows = (count + cols - 1) / cols;
    if (cols > count) cols = count;
    int w = pad + cols * (cell_w + pad), h = pad + rows * (cell_h + label_h + pad);
    if (!img_alloc(out, w, h, 3)) return false;
    for (size_t i = 0; i < (size_t)w * (size_t)h * 3; i++) out->data[i] = 0.12f;
    const float white[3] = {0.95f, 0.95f, 0.95f};
    for (int i = 0; i < count; i++) {
        const img_t *im = &images[i];
        int ox = pad + (i % cols) * (cell_w + pad), oy = pad + (i / cols) * (cell_h + label_h + pad);
        if (labels && labels[i]) dbg_img_text(out, ox, oy + 4, 2, white, labels[i]);
        for (int y = 0; y < im->height; y++)
            for (int x = 0; x < im->width; x++) {
                const float *s = img_px(im, x, y);
                float *dst = img_px(out, ox + x, oy + label_h + y);
                for (int c = 0; c < 3; c++) dst[c] = s[im->channels >= 3 ? c : 0];
            }
    }
    return true;
}
