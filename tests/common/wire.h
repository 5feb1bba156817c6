/* wire — what a judge and its producer send each other: named records.
 *
 * A graded test has two halves (tests/common/judge.h, producer.h): the
 * producer runs the lab with the student's code in a sandboxed process and
 * hands back data; the judge, which never loads student code, checks that
 * data against its oracles. Between them travel records — a name, a type and
 * bytes — the judge's inputs on the producer's stdin, the producer's results
 * on its fd 3, each stream closed by an end record.
 *
 * Nothing that arrives is trusted: decoding checks every length, and a
 * stream that is cut short, oversized or malformed is refused with a reason.
 * Records are raw bytes in the machine's own layout: judge and producer are
 * built from the same headers by the same compiler. */
#ifndef SHADELAB_WIRE_H
#define SHADELAB_WIRE_H

#include <stdbool.h>
#include <stddef.h>

#include "shadelab/img.h"

typedef enum wire_type_t {
    WIRE_BYTES = 1, /* a struct, an array: the reader says what size it expects */
    WIRE_TEXT,      /* UTF-8 text without its NUL (a NUL is added on decoding) */
    WIRE_IMAGE,     /* width, height, channels (int32 each), then the floats */
    WIRE_ERROR,     /* text: why the producer could not do what it was asked */
    WIRE_END,       /* the producer finished its case */
} wire_type_t;

typedef struct wire_rec_t {
    char *name;
    wire_type_t type;
    void *data; /* NUL-terminated beyond size, whatever the type */
    size_t size;
} wire_rec_t;

typedef struct wire_t {
    wire_rec_t *recs;
    int count, capacity;
} wire_t;

#define WIRE_NAME_MAX 256
/* The most elements of a series: requests of one case answered by one run
 * of the producer (judge_produce_series). */
#define WIRE_SERIES_MAX 16

void wire_free(wire_t *w); /* safe on a zeroed wire_t */

/* Appends a copy of the data. Names longer than WIRE_NAME_MAX are refused. */
bool wire_add(wire_t *w, const char *name, wire_type_t type, const void *data, size_t size);
bool wire_add_text(wire_t *w, const char *name, const char *text);
bool wire_add_image(wire_t *w, const char *name, const img_t *img);

/* The first record of that name, or NULL. */
const wire_rec_t *wire_find(const wire_t *w, const char *name);
/* Whether the stream holds its end record. */
bool wire_ended(const wire_t *w);

/* An image record's pixels, checked against its header; false (with a
 * reason in why) when it is malformed. */
bool wire_image(const wire_rec_t *rec, img_t *out, char *why, size_t why_size);

/* The serialised stream (malloc'ed) of every record, in order. */
bool wire_encode(const wire_t *w, char **out, size_t *size);
/* Appends one serialised record to a buffer. */
bool wire_encode_one(const char *name, wire_type_t type, const void *data, size_t size, char **buf, size_t *len);

/* Parses a stream into *out (records after an end record are refused). On
 * failure, why says where; the records before the fault are kept. */
bool wire_decode(const void *data, size_t size, wire_t *out, char *why, size_t why_size);

#endif
