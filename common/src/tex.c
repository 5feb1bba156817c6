#include "shadelab/tex.h"

#include <stdlib.h>
#include <string.h>

#include "shadelab/gl.h"
#include "shadelab/log.h"

static bool is_depth_kind(tex_kind_t k) { return k == TEX_DEPTH || k == TEX_CUBE_DEPTH || k == TEX_DEPTH_ARRAY; }

static GLenum upload_format(GLenum internal, bool depth) {
    if (depth) return internal == GL_DEPTH24_STENCIL8 ? GL_DEPTH_STENCIL : GL_DEPTH_COMPONENT;
    switch (internal) {
    case GL_R8:
    case GL_R16F:
    case GL_R32F: return GL_RED;
    case GL_RG8:
    case GL_RG16F:
    case GL_RG32F: return GL_RG;
    case GL_RGB8:
    case GL_RGB16F:
    case GL_RGB32F: return GL_RGB;
    default: return GL_RGBA;
    }
}

static GLenum upload_type(GLenum internal) { return internal == GL_DEPTH24_STENCIL8 ? GL_UNSIGNED_INT_24_8 : GL_FLOAT; }

bool tex_create(tex_t *t, const tex_desc_t *d) {
    memset(t, 0, sizeof *t);
    bool depth = is_depth_kind(d->kind);
    if (d->width <= 0 || (d->kind != TEX_1D && d->kind != TEX_CUBE && d->kind != TEX_CUBE_DEPTH && d->height <= 0)) {
        log_error("tex_create: size %dx%d is invalid (both sides must be > 0)", d->width, d->height);
        return false;
    }
    if (d->kind == TEX_DEPTH_ARRAY && (d->layers < 1 || d->image)) {
        log_error("tex_create: an array texture needs layers >= 1 (got %d) and takes no initial image", d->layers);
        return false;
    }
    t->width = d->width;
    t->layers = d->kind == TEX_DEPTH_ARRAY ? d->layers : 0;
    t->height = d->kind == TEX_1D ? 1 : (d->kind == TEX_CUBE || d->kind == TEX_CUBE_DEPTH ? d->width : d->height);
    t->format = d->format ? d->format : (depth ? GL_DEPTH_COMPONENT24 : GL_RGBA8);
    t->target = d->kind == TEX_1D                                    ? GL_TEXTURE_1D
                : (d->kind == TEX_CUBE || d->kind == TEX_CUBE_DEPTH) ? GL_TEXTURE_CUBE_MAP
                : d->kind == TEX_DEPTH_ARRAY                         ? GL_TEXTURE_2D_ARRAY
                                                                     : GL_TEXTURE_2D;
    glGenTextures(1, &t->id);
    glBindTexture(t->target, t->id);
    GLenum fmt = upload_format(t->format, depth), type = upload_type(t->format);
    const void *pixels = NULL;
    float *converted = NULL;
    if (d->image && d->image->data && !depth) {
        /* Expand to the upload format's channel count (img_t is float). */
        int want = fmt == GL_RED ? 1 : fmt == GL_RG ? 2 : fmt == GL_RGB ? 3 : 4;
        const img_t *im = d->image;
        if (im->width != t->width || (t->target == GL_TEXTURE_2D && im->height != t->height)) {
            log_error("tex_create: the image is %dx%d but the texture %dx%d", im->width, im->height, t->width,
                      t->height);
            glDeleteTextures(1, &t->id);
            t->id = 0;
            return false;
        }
        size_t n = (size_t)im->width * (size_t)im->height;
        converted = malloc(n * (size_t)want * sizeof(float));
        if (!converted) return false;
        /* img_t rows go top-down, GL's bottom-up: flip so the image's top is
         * at t = 1 (tex_read flips back). */
        for (size_t i = 0; i < n; i++) {
            size_t x = i % (size_t)im->width, y = i / (size_t)im->width;
            size_t dst = ((size_t)(im->height - 1) - y) * (size_t)im->width + x;
            for (int c = 0; c < want; c++)
                converted[dst * (size_t)want + (size_t)c] = c < im->channels
                                                                ? im->data[i * (size_t)im->channels + (size_t)c]
                                                                : (c == 3 ? 1.0f : im->data[i * (size_t)im->channels]);
        }
        pixels = converted;
    }
    if (t->target == GL_TEXTURE_CUBE_MAP) {
        for (int f = 0; f < 6; f++)
            glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + (GLenum)f, 0, (GLint)t->format, t->width, t->width, 0, fmt,
                         type, NULL);
    } else if (t->target == GL_TEXTURE_2D_ARRAY) {
        glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, (GLint)t->format, t->width, t->height, t->layers, 0, fmt, type, NULL);
    } else if (t->target == GL_TEXTURE_1D) {
        glTexImage1D(GL_TEXTURE_1D, 0, (GLint)t->format, t->width, 0, fmt, type, pixels);
    } else {
        glTexImage2D(GL_TEXTURE_2D, 0, (GLint)t->format, t->width, t->height, 0, fmt, type, pixels);
    }
    free(converted);
    GLint filter = d->nearest ? GL_NEAREST : GL_LINEAR;
    GLint wrap = d->repeat ? GL_REPEAT : (d->border_white ? GL_CLAMP_TO_BORDER : GL_CLAMP_TO_EDGE);
    glTexParameteri(t->target, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(t->target, GL_TEXTURE_MAG_FILTER, filter);
    glTexParameteri(t->target, GL_TEXTURE_WRAP_S, wrap);
    glTexParameteri(t->target, GL_TEXTURE_WRAP_T, wrap);
    glTexParameteri(t->target, GL_TEXTURE_WRAP_R, wrap);
    if (d->border_white) {
        const float white[4] = {1, 1, 1, 1};
        glTexParameterfv(t->target, GL_TEXTURE_BORDER_COLOR, white);
    }
    if (depth && d->compare) {
        glTexParameteri(t->target, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
        glTexParameteri(t->target, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    }
    glBindTexture(t->target, 0);
    if (!gl_check("creating a texture")) {
        tex_destroy(t);
        return false;
    }
    return true;
}

void tex_destroy(tex_t *t) {
    if (t->id) glDeleteTextures(1, &t->id);
    memset(t, 0, sizeof *t);
}

void tex_bind(const tex_t *t, int unit) {
    glActiveTexture(GL_TEXTURE0 + (GLenum)unit);
    glBindTexture(t->target ? t->target : GL_TEXTURE_2D, t->id);
}

bool tex_read(const tex_t *t, int face, img_t *out) {
    bool depth = t->format == GL_DEPTH_COMPONENT16 || t->format == GL_DEPTH_COMPONENT24 ||
                 t->format == GL_DEPTH_COMPONENT32F || t->format == GL_DEPTH24_STENCIL8 ||
                 t->format == GL_DEPTH_COMPONENT32;
    int ch = depth ? 1 : 4;
    if (!img_alloc(out, t->width, t->height, ch)) return false;
    size_t row = (size_t)t->width * (size_t)ch, plane = row * (size_t)t->height;
    bool array = t->target == GL_TEXTURE_2D_ARRAY;
    if (array && (face < 0 || face >= t->layers)) {
        log_error("tex_read: layer %d of an array of %d", face, t->layers);
        img_free(out);
        return false;
    }
    /* glGetTexImage returns every layer of an array. */
    float *tmp = malloc(plane * (size_t)(array ? t->layers : 1) * sizeof(float));
    if (!tmp) return false;
    GLenum target = t->target == GL_TEXTURE_CUBE_MAP ? GL_TEXTURE_CUBE_MAP_POSITIVE_X + (GLenum)face : t->target;
    glBindTexture(t->target, t->id);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glGetTexImage(target, 0, depth ? GL_DEPTH_COMPONENT : GL_RGBA, GL_FLOAT, tmp);
    glBindTexture(t->target, 0);
    const float *layer = tmp + (array ? plane * (size_t)face : 0);
    for (int y = 0; y < t->height; y++)
        memcpy(out->data + (size_t)y * row, layer + (size_t)(t->height - 1 - y) * row, row * sizeof(float));
    free(tmp);
    return gl_check("reading a texture back");
}

/* One attachment: a cube map's face, an array's layer, or a 2D texture. */
static void attach(GLenum attachment, const tex_t *t, GLenum face, int layer) {
    if (t->target == GL_TEXTURE_2D_ARRAY)
        glFramebufferTextureLayer(GL_FRAMEBUFFER, attachment, t->id, 0, layer);
    else
        glFramebufferTexture2D(GL_FRAMEBUFFER, attachment, t->target == GL_TEXTURE_CUBE_MAP ? face : GL_TEXTURE_2D,
                               t->id, 0);
}

bool fbo_attach(fbo_t *f, const fbo_desc_t *d) {
    glBindFramebuffer(GL_FRAMEBUFFER, f->id);
    const tex_t *any = d->color ? d->color : d->depth;
    if (!any) {
        log_error("fbo: a framebuffer needs a colour or a depth attachment");
        return false;
    }
    f->width = any->width;
    f->height = any->height;
    if (any->target == GL_TEXTURE_2D_ARRAY && (d->layer < 0 || d->layer >= any->layers)) {
        log_error("fbo: layer %d of an array of %d layers", d->layer, any->layers);
        return false;
    }
    GLenum face = GL_TEXTURE_CUBE_MAP_POSITIVE_X + (GLenum)d->face;
    if (d->color) {
        attach(GL_COLOR_ATTACHMENT0, d->color, face, d->layer);
    } else {
        glDrawBuffer(GL_NONE);
        glReadBuffer(GL_NONE);
    }
    if (d->depth) {
        attach(d->depth->format == GL_DEPTH24_STENCIL8 ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT, d->depth,
               face, d->layer);
    } else if (d->depth_stencil_rb) {
        if (!f->rb) glGenRenderbuffers(1, &f->rb);
        glBindRenderbuffer(GL_RENDERBUFFER, f->rb);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, f->width, f->height);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, f->rb);
    }
    GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        log_error("fbo: framebuffer incomplete (status 0x%04x) for a %dx%d target; check the attachments' formats",
                  status, f->width, f->height);
        return false;
    }
    return true;
}

bool fbo_create(fbo_t *f, const fbo_desc_t *d) {
    memset(f, 0, sizeof *f);
    glGenFramebuffers(1, &f->id);
    if (!fbo_attach(f, d)) {
        fbo_destroy(f);
        return false;
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return true;
}

void fbo_destroy(fbo_t *f) {
    if (f->id) glDeleteFramebuffers(1, &f->id);
    if (f->rb) glDeleteRenderbuffers(1, &f->rb);
    memset(f, 0, sizeof *f);
}

void fbo_bind(const fbo_t *f) {
    glBindFramebuffer(GL_FRAMEBUFFER, f->id);
    glViewport(0, 0, f->width, f->height);
}

bool fbo_draw_to_image(int w, int h, void (*draw)(void *user), void *user, img_t *out) {
    tex_t color = {0}, depth = {0};
    fbo_t fbo = {0};
    bool ok = tex_create(&color, &(tex_desc_t){.width = w, .height = h, .format = GL_RGBA32F, .nearest = true}) &&
              tex_create(&depth, &(tex_desc_t){.kind = TEX_DEPTH, .width = w, .height = h}) &&
              fbo_create(&fbo, &(fbo_desc_t){.color = &color, .depth = &depth});
    if (ok) {
        fbo_bind(&fbo);
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        draw(user);
        ok = tex_read(&color, 0, out);
    }
    fbo_destroy(&fbo);
    tex_destroy(&depth);
    tex_destroy(&color);
    return ok;
}
