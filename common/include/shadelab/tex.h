/* tex, fbo — textures and framebuffers.
 *
 * Desc structs default when zero: a zero tex_desc_t with a size is an RGBA8,
 * linearly filtered, edge-clamped 2D texture. Destroying a zero handle is a
 * no-op. */
#ifndef SHADELAB_TEX_H
#define SHADELAB_TEX_H

#include <stdbool.h>

#include "shadelab/img.h"

#ifdef __cplusplus
extern "C" {
#endif

/* TEX_DEPTH_ARRAY: `layers` depth maps of one size in one GL_TEXTURE_2D_ARRAY
 * (sampler2DArray), so that a shader choosing a map per fragment reads it
 * with one look-up instead of a branch per sampler. */
typedef enum tex_kind_t { TEX_2D = 0, TEX_DEPTH, TEX_CUBE, TEX_CUBE_DEPTH, TEX_1D, TEX_DEPTH_ARRAY } tex_kind_t;

typedef struct tex_desc_t {
    tex_kind_t kind;
    int width, height;  /* for cube maps: the face size (height ignored) */
    unsigned format;    /* GL internal format; 0 = GL_RGBA8, or GL_DEPTH_COMPONENT24 for depth */
    bool nearest;       /* GL_NEAREST instead of GL_LINEAR */
    bool repeat;        /* GL_REPEAT instead of GL_CLAMP_TO_EDGE */
    bool compare;       /* depth only: GL_COMPARE_REF_TO_TEXTURE, for sampler2DShadow */
    bool border_white;  /* clamp to a border of 1.0 (depth maps: outside = far = lit) */
    const img_t *image; /* optional initial contents (2D/1D, same size; row 0 = top, i.e. t = 1) */
    int layers;         /* TEX_DEPTH_ARRAY: the number of layers (>= 1) */
} tex_desc_t;

typedef struct tex_t {
    unsigned id, target;
    int width, height;
    int layers; /* array textures; 0 otherwise */
    unsigned format;
} tex_t;

bool tex_create(tex_t *tex, const tex_desc_t *desc);
void tex_destroy(tex_t *tex);
void tex_bind(const tex_t *tex, int unit);

/* Reads level 0 back as float: depth textures as 1 channel, others as RGBA.
 * For cube maps, `face` is 0..5 in GL order (+X, -X, +Y, -Y, +Z, -Z); for
 * array textures, the layer. Rows
 * top-down as in img_t (i.e. flipped from GL's order). */
bool tex_read(const tex_t *tex, int face, img_t *out);

typedef struct fbo_desc_t {
    const tex_t *color;    /* optional colour attachment */
    const tex_t *depth;    /* optional depth (or depth-stencil) attachment */
    int face;              /* cube face for cube-map attachments (0..5) */
    int layer;             /* the layer for array-texture attachments */
    bool depth_stencil_rb; /* add a DEPTH24_STENCIL8 renderbuffer (colour-only targets) */
} fbo_desc_t;

typedef struct fbo_t {
    unsigned id, rb;
    int width, height;
} fbo_t;

bool fbo_create(fbo_t *fbo, const fbo_desc_t *desc);
/* Re-points the attachments of an existing FBO (e.g. the next cube face). */
bool fbo_attach(fbo_t *fbo, const fbo_desc_t *desc);
void fbo_destroy(fbo_t *fbo);
/* Binds and sets the viewport to the attachments' size. */
void fbo_bind(const fbo_t *fbo);

/* Draws off screen: a new width x height float target (GL_RGBA32F,
 * nearest, with a depth buffer), cleared to transparent black and the far
 * plane, bound while draw(user) runs, then read back into *out (RGBA, rows
 * top first) and destroyed. The caller binds its own framebuffer again. */
bool fbo_draw_to_image(int width, int height, void (*draw)(void *user), void *user, img_t *out);

#ifdef __cplusplus
}
#endif
#endif
