#include "wire.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* On the wire: per record, a header {u32 type, u32 name length, u64 size},
 * the name, then the data; the stream starts with the magic. */
static const char magic[4] = {'S', 'L', 'W', '1'};

typedef struct header_t {
    uint32_t type, name_size;
    uint64_t size;
} header_t;

void wire_free(wire_t *w) {
    for (int i = 0; w && i < w->count; i++) free(w->recs[i].name), free(w->recs[i].data);
    if (w) free(w->recs), memset(w, 0, sizeof *w);
}

bool wire_add(wire_t *w, const char *name, wire_type_t type, const void *data, size_t size) {
    size_t name_size = strlen(name);
    if (name_size > WIRE_NAME_MAX) return false;
    if (w->count == w->capacity) {
        int cap = w->capacity ? 2 * w->capacity : 16;
        wire_rec_t *grown = realloc(w->recs, sizeof *grown * (size_t)cap);
        if (!grown) return false;
        w->recs = grown, w->capacity = cap;
    }
    wire_rec_t r = {.name = malloc(name_size + 1), .type = type, .data = malloc(size + 1), .size = size};
    if (!r.name || !r.data) return free(r.name), free(r.data), false;
    memcpy(r.name, name, name_size + 1);
    if (size) memcpy(r.data, data, size);
    ((char *)r.data)[size] = '\0';
    w->recs[w->count++] = r;
    return true;
}

bool wire_add_text(wire_t *w, const char *name, const char *text) {
    return wire_add(w, name, WIRE_TEXT, text, strlen(text));
}

bool wire_add_image(wire_t *w, const char *name, const img_t *img) {
    size_t floats = (size_t)img->width * (size_t)img->height * (size_t)img->channels;
    size_t size = 3 * sizeof(int32_t) + floats * sizeof(float);
    char *buf = malloc(size);
    if (!buf) return false;
    int32_t head[3] = {img->width, img->height, img->channels};
    memcpy(buf, head, sizeof head);
    memcpy(buf + sizeof head, img->data, floats * sizeof(float));
    bool ok = wire_add(w, name, WIRE_IMAGE, buf, size);
    free(buf);
    return ok;
}

const wire_rec_t *wire_find(const wire_t *w, const char *name) {
    for (int i = 0; i < w->count; i++)
        if (w->recs[i].type != WIRE_END && !strcmp(w->recs[i].name, name)) return &w->recs[i];
    return NULL;
}

bool wire_ended(const wire_t *w) { return w->count > 0 && w->recs[w->count - 1].type == WIRE_END; }

bool wire_image(const wire_rec_t *rec, img_t *out, char *why, size_t n) {
    memset(out, 0, sizeof *out);
    int32_t head[3];
    if (rec->type != WIRE_IMAGE || rec->size < sizeof head) {
        snprintf(why, n, "\"%s\" is not an image", rec->name);
        return false;
    }
    memcpy(head, rec->data, sizeof head);
    if (head[0] <= 0 || head[1] <= 0 || head[0] > 16384 || head[1] > 16384 || head[2] < 1 || head[2] > 4 ||
        rec->size != sizeof head + (size_t)head[0] * (size_t)head[1] * (size_t)head[2] * sizeof(float)) {
        snprintf(why, n, "image \"%s\" is malformed (%dx%dx%d in %zu bytes)", rec->name, head[0], head[1], head[2],
                 rec->size);
        return false;
    }
    if (!img_alloc(out, head[0], head[1], head[2])) {
        snprintf(why, n, "no memory for image \"%s\"", rec->name);
        return false;
    }
    memcpy(out->data, (const char *)rec->data + sizeof head, rec->size - sizeof head);
    return true;
}

bool wire_encode_one(const char *name, wire_type_t type, const void *data, size_t size, char **buf, size_t *len) {
    size_t name_size = strlen(name);
    if (name_size > WIRE_NAME_MAX) return false;
    bool first = *len == 0;
    size_t add = (first ? sizeof magic : 0) + sizeof(header_t) + name_size + size;
    char *grown = realloc(*buf, *len + add);
    if (!grown) return false;
    *buf = grown;
    char *p = *buf + *len;
    if (first) memcpy(p, magic, sizeof magic), p += sizeof magic;
    header_t h = {(uint32_t)type, (uint32_t)name_size, (uint64_t)size};
    memcpy(p, &h, sizeof h), p += sizeof h;
    memcpy(p, name, name_size), p += name_size;
    if (size) memcpy(p, data, size);
    *len += add;
    return true;
}

bool wire_encode(const wire_t *w, char **out, size_t *size) {
    *out = NULL, *size = 0;
    for (int i = 0; i < w->count; i++)
        if (!wire_encode_one(w->recs[i].name, w->recs[i].type, w->recs[i].data, w->recs[i].size, out, size))
            return free(*out), *out = NULL, false;
    if (w->count) return true;
    /* No records: the magic alone. */
    if (!(*out = malloc(sizeof magic))) return false;
    memcpy(*out, magic, sizeof magic);
    *size = sizeof magic;
    return true;
}

bool wire_decode(const void *data, size_t size, wire_t *out, char *why, size_t n) {
    memset(out, 0, sizeof *out);
    const char *p = data, *end = p + size;
    if (size == 0) return snprintf(why, n, "nothing was sent"), false;
    if (size < sizeof magic || memcmp(p, magic, sizeof magic))
        return snprintf(why, n, "the data does not start like a record stream"), false;
    p += sizeof magic;
    for (int i = 0; p < end; i++) {
        if (wire_ended(out)) return snprintf(why, n, "records follow the end record"), false;
        header_t h;
        if ((size_t)(end - p) < sizeof h) return snprintf(why, n, "record %d is cut short", i), false;
        memcpy(&h, p, sizeof h), p += sizeof h;
        if (h.type < WIRE_BYTES || h.type > WIRE_END || h.name_size > WIRE_NAME_MAX ||
            h.name_size > (size_t)(end - p) || h.size > (uint64_t)(end - p) - h.name_size)
            return snprintf(why, n, "record %d has a bad header (type %u, name %u bytes, %llu bytes of data)", i,
                            h.type, h.name_size, (unsigned long long)h.size),
                   false;
        char name[WIRE_NAME_MAX + 1];
        memcpy(name, p, h.name_size), name[h.name_size] = '\0', p += h.name_size;
        if (strlen(name) != h.name_size) return snprintf(why, n, "record %d's name holds a NUL", i), false;
        if (!wire_add(out, name, (wire_type_t)h.type, p, (size_t)h.size))
            return snprintf(why, n, "no memory for record %d", i), false;
        p += h.size;
    }
    return true;
}
