/* Tests of the record streams between judges and producers (tests/common/
 * wire.c): what the judge reads comes from code it does not trust, so every
 * malformed stream must be refused with a reason, never read past its end. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <criterion/criterion.h>

#include "wire.h"

Test(wire, round_trip) {
    wire_t w = {0}, back;
    float v[3] = {1.5f, -2.0f, 3.25f};
    img_t img;
    cr_assert(img_alloc(&img, 3, 2, 4));
    for (int i = 0; i < 24; i++) img.data[i] = (float)i * 0.5f;
    cr_assert(wire_add(&w, "vec", WIRE_BYTES, v, sizeof v));
    cr_assert(wire_add_text(&w, "text", "hello"));
    cr_assert(wire_add_image(&w, "img", &img));
    cr_assert(wire_add(&w, "", WIRE_END, NULL, 0));
    char *buf, why[256];
    size_t size;
    cr_assert(wire_encode(&w, &buf, &size));
    cr_assert(wire_decode(buf, size, &back, why, sizeof why), "%s", why);
    cr_expect(wire_ended(&back));
    const wire_rec_t *r = wire_find(&back, "vec");
    cr_assert(r && r->type == WIRE_BYTES && r->size == sizeof v && !memcmp(r->data, v, sizeof v));
    r = wire_find(&back, "text");
    cr_assert(r && r->type == WIRE_TEXT);
    cr_expect_str_eq(r->data, "hello");
    img_t got;
    cr_assert(wire_image(wire_find(&back, "img"), &got, why, sizeof why), "%s", why);
    cr_expect(got.width == 3 && got.height == 2 && got.channels == 4 && !memcmp(got.data, img.data, 24 * 4));
    cr_expect(wire_find(&back, "missing") == NULL);
    img_free(&img), img_free(&got), free(buf), wire_free(&w), wire_free(&back);
}

Test(wire, empty_inputs_are_the_magic_alone) {
    wire_t w = {0}, back;
    char *buf, why[256];
    size_t size;
    cr_assert(wire_encode(&w, &buf, &size));
    cr_expect_eq(size, 4);
    cr_assert(wire_decode(buf, size, &back, why, sizeof why), "%s", why);
    cr_expect_eq(back.count, 0);
    free(buf);
}

/* A stream of one record with a header we write by hand. */
static size_t forge(char *buf, uint32_t type, uint32_t name_size, uint64_t size, const char *name, size_t body) {
    memcpy(buf, "SLW1", 4);
    memcpy(buf + 4, &type, 4);
    memcpy(buf + 8, &name_size, 4);
    memcpy(buf + 12, &size, 8);
    memcpy(buf + 20, name, strlen(name));
    memset(buf + 20 + strlen(name), 'x', body);
    return 20 + strlen(name) + body;
}

static void refused(const void *data, size_t size, const char *mention) {
    wire_t back;
    char why[256] = "";
    cr_expect(!wire_decode(data, size, &back, why, sizeof why), "a malformed stream was accepted (%s)", mention);
    cr_expect(strstr(why, mention) != NULL, "the reason should mention \"%s\": %s", mention, why);
    wire_free(&back);
}

Test(wire, malformed_streams_are_refused) {
    static char buf[1 << 16];
    refused("", 0, "nothing");
    refused("XXXX", 4, "does not start");
    refused("SLW1abc", 7, "cut short");
    refused(buf, forge(buf, 99, 1, 0, "a", 0), "bad header");                   /* unknown type */
    refused(buf, forge(buf, WIRE_BYTES, 1, 1000, "a", 10), "bad header");       /* data past the end */
    refused(buf, forge(buf, WIRE_BYTES, 1, UINT64_MAX, "a", 10), "bad header"); /* a size that wraps */
    refused(buf, forge(buf, WIRE_BYTES, 5000, 0, "a", 10), "bad header");       /* a name longer than allowed */
    char nul[3] = {'a', 0, 'b'};
    size_t n = forge(buf, WIRE_BYTES, 3, 0, "", 0);
    memcpy(buf + 20, nul, 3);
    refused(buf, n + 3, "NUL");
    /* Anything after the end record. */
    wire_t w = {0};
    wire_add(&w, "", WIRE_END, NULL, 0);
    wire_add(&w, "late", WIRE_BYTES, "x", 1);
    char *enc;
    size_t size;
    cr_assert(wire_encode(&w, &enc, &size));
    refused(enc, size, "follow the end");
    free(enc), wire_free(&w);
}

Test(wire, malformed_images_are_refused) {
    wire_t w = {0};
    int32_t head[3] = {4, 4, 4};
    wire_add(&w, "short", WIRE_IMAGE, head, sizeof head); /* no pixels */
    int32_t bad[3] = {-4, 4, 1};
    wire_add(&w, "negative", WIRE_IMAGE, bad, sizeof bad);
    int32_t five[3] = {1, 1, 5};
    char body[12 + 20];
    memcpy(body, five, 12);
    wire_add(&w, "channels", WIRE_IMAGE, body, sizeof body);
    wire_add(&w, "bytes", WIRE_BYTES, body, sizeof body);
    static const char *const names[] = {"short", "negative", "channels", "bytes"};
    for (int i = 0; i < 4; i++) {
        img_t img;
        char why[256] = "";
        cr_expect(!wire_image(wire_find(&w, names[i]), &img, why, sizeof why), "image \"%s\" was accepted", names[i]);
        cr_expect(why[0], "no reason given for \"%s\"", names[i]);
    }
    wire_free(&w);
}
