#include "stencil_sim.h"

#include <stdio.h>

#include <criterion/criterion.h>

#include "judge.h"

static int clamp_ref(GLint ref) { return ref < 0 ? 0 : ref > 255 ? 255 : ref; }

bool stencil_passes(GLint func, GLint ref, GLint mask, int stencil) {
    int r = clamp_ref(ref) & mask, s = stencil & mask;
    switch (func) {
    case GL_NEVER: return false;
    case GL_LESS: return r < s;
    case GL_LEQUAL: return r <= s;
    case GL_GREATER: return r > s;
    case GL_GEQUAL: return r >= s;
    case GL_EQUAL: return r == s;
    case GL_NOTEQUAL: return r != s;
    default: return true; /* GL_ALWAYS */
    }
}

int stencil_op(GLint op, int s, GLint ref) {
    switch (op) {
    case GL_ZERO: return 0;
    case GL_REPLACE: return clamp_ref(ref);
    case GL_INCR: return s < 255 ? s + 1 : 255;
    case GL_DECR: return s > 0 ? s - 1 : 0;
    case GL_INCR_WRAP: return (s + 1) & 0xff;
    case GL_DECR_WRAP: return (s + 255) & 0xff;
    case GL_INVERT: return ~s & 0xff;
    default: return s; /* GL_KEEP */
    }
}

stencil_face_t stencil_face(const pass_record_t *r, bool ccw) {
    const draw_state_t *g = &r->gl;
    bool gl_front = ccw == (r->front_face != GL_CW);
    bool culled = g->cull && (g->cull_mode == GL_FRONT_AND_BACK || g->cull_mode == (gl_front ? GL_FRONT : GL_BACK));
    if (gl_front)
        return (stencil_face_t){.drawn = !culled,
                                .func = g->stencil_func,
                                .ref = g->stencil_ref,
                                .mask = g->stencil_value_mask,
                                .sfail = r->front_sfail,
                                .zfail = g->front_zfail,
                                .zpass = g->front_pass,
                                .write_mask = g->write_mask};
    return (stencil_face_t){.drawn = !culled,
                            .func = g->stencil_back_func,
                            .ref = r->back_ref,
                            .mask = r->back_value_mask,
                            .sfail = r->back_sfail,
                            .zfail = g->back_zfail,
                            .zpass = g->back_pass,
                            .write_mask = g->back_write_mask};
}

int stencil_first_failing(const stencil_face_t *f) {
    for (int v = 0; v < 256; v++)
        if (!stencil_passes(f->func, f->ref, f->mask, v)) return v;
    return -1;
}

bool stencil_depth_passes(const draw_state_t *g, bool in_front) {
    if (!g->depth_test) return true;
    switch (g->depth_func) {
    case GL_ALWAYS:
    case GL_NOTEQUAL: return true;
    case GL_LESS:
    case GL_LEQUAL: return in_front;
    case GL_GREATER:
    case GL_GEQUAL: return !in_front;
    default: return false; /* GL_NEVER, GL_EQUAL */
    }
}

int stencil_fragment(const pass_record_t *r, const stencil_face_t *f, int s, bool in_front) {
    if (!r->gl.stencil_test) return s;
    GLint op = !stencil_passes(f->func, f->ref, f->mask, s) ? f->sfail
               : stencil_depth_passes(&r->gl, in_front)     ? f->zpass
                                                            : f->zfail;
    int v = stencil_op(op, s, f->ref);
    return ((s & ~f->write_mask) | (v & f->write_mask)) & 0xff;
}

bool stencil_inert(const pass_record_t *r) {
    if (!r->gl.stencil_test) return true;
    for (int side = 0; side < 2; side++) {
        stencil_face_t f = stencil_face(r, side == 1);
        for (int v = 0; v < 256; v++)
            if (!stencil_passes(f.func, f.ref, f.mask, v) || stencil_fragment(r, &f, v, true) != v ||
                stencil_fragment(r, &f, v, false) != v)
                return false;
    }
    return true;
}

const char *const stencil_order_names[3] = {"back faces first", "front faces first", "back and front alternating"};

int stencil_simulate(const pass_record_t *calls, int count, const stencil_pixel_t *c) {
    int s = c->before;
    for (int i = 0; i < count; i++) {
        const pass_record_t *r = &calls[i];
        stencil_face_t front = stencil_face(r, true), back = stencil_face(r, false);
        int nf = front.drawn ? c->front + c->hidden_front : 0, nb = back.drawn ? c->back + c->hidden_back : 0;
        int fi = 0, bi = 0;
        while (fi < nf || bi < nb) {
            bool take_back = bi < nb && (fi >= nf || c->order == 0 || (c->order == 2 && bi <= fi));
            if (take_back) {
                s = stencil_fragment(r, &back, s, bi < c->back);
                bi++;
            } else {
                s = stencil_fragment(r, &front, s, fi < c->front);
                fi++;
            }
        }
    }
    return s;
}

const char *stencil_onoff(bool on) { return on ? "on" : "off"; }

void stencil_describe_draws(const pass_record_t *calls, int count, char *out, size_t size) {
    size_t used = 0;
    out[0] = '\0';
    for (int i = 0; i < count && used < size; i++) {
        const pass_record_t *r = &calls[i];
        char sides[2][96];
        for (int k = 0; k < 2; k++) {
            stencil_face_t f = stencil_face(r, k == 0);
            if (!f.drawn)
                snprintf(sides[k], sizeof sides[k], "culled");
            else
                snprintf(sides[k], sizeof sides[k], "depth pass %s, depth fail %s, write mask 0x%x",
                         gl_op_name(f.zpass), gl_op_name(f.zfail), f.write_mask);
        }
        int n = snprintf(out + used, size - used,
                         "; draw %d: front faces of the volumes: %s; back faces: %s; depth test %s (0x%x), stencil "
                         "test %s",
                         i, sides[0], sides[1], stencil_onoff(r->gl.depth_test), r->gl.depth_func,
                         stencil_onoff(r->gl.stencil_test));
        used += n > 0 ? (size_t)n : 0;
    }
}

void stencil_check_counting_draw(const char *who, const pass_record_t *r, int i) {
    cr_expect(!(r->colour_mask & 7),
              "%s, draw %d: colour writes must be off while counting (the volumes would paint over the image)", who, i);
    cr_expect(!r->gl.depth_write,
              "%s, draw %d: depth writes must be off while counting (the volumes' faces would replace the visible "
              "surface's depth and hide each other)",
              who, i);
    cr_expect(r->gl.stencil_test, "%s, draw %d: the stencil test must be enabled, or the stencil is not written", who,
              i);
    for (int side = 0; side < 2; side++) {
        stencil_face_t f = stencil_face(r, side == 0);
        if (!f.drawn) continue;
        int fails = stencil_first_failing(&f);
        cr_expect(fails < 0,
                  "%s, draw %d: every fragment of the volumes' %s faces must count, but the stencil function fails "
                  "where the stencil holds %d",
                  who, i, side ? "back" : "front", fails);
    }
}

pass_record_t stencil_state_of(const wire_t *out, int start) {
    char name[16];
    snprintf(name, sizeof name, "state%d", start);
    pass_record_t r;
    JUDGE_GET(out, name, r);
    return r;
}

int stencil_draws_of(const wire_t *out, int start, const char *fn, const pass_record_t **calls) {
    char name[16];
    int n, attempts;
    snprintf(name, sizeof name, "calls%d", start);
    judge_get_array(out, name, sizeof(pass_record_t), calls, &n);
    snprintf(name, sizeof name, "draws%d", start);
    JUDGE_GET(out, name, attempts);
    cr_assert(attempts <= PASS_MAX_DRAWS, "%s called draw_volumes %d times", fn, attempts);
    return n;
}

void stencil_check_two_pass(const char *who, const pass_record_t *calls, int n) {
    cr_assert(n >= 1, "%s: never called draw_volumes", who);
    int front = 0, back = 0;
    for (int i = 0; i < n; i++) {
        bool f = stencil_face(&calls[i], true).drawn, b = stencil_face(&calls[i], false).drawn;
        front += f, back += b;
        cr_expect(f != b,
                  "%s, draw %d: two-pass: each draw rasterises one side of the volumes and culls the other (face "
                  "culling %s, mode 0x%x: %s)",
                  who, i, stencil_onoff(calls[i].gl.cull), calls[i].gl.cull_mode,
                  f ? "both sides drawn" : "nothing drawn");
    }
    cr_expect(n == 2 && front == 1 && back == 1,
              "%s: two-pass: two draws, the volumes' front faces in one and their back faces in the other (got %d "
              "draws: %d with front, %d with back faces)",
              who, n, front, back);
}

void stencil_check_single_pass(const char *who, const pass_record_t *calls, int n) {
    cr_assert(n == 1, "%s: single pass draws the volumes once, not %d times", who, n);
    cr_expect(stencil_face(&calls[0], true).drawn && stencil_face(&calls[0], false).drawn,
              "%s: single pass: both sides of the volumes in one draw, so no face culling (culling %s, mode 0x%x)", who,
              stencil_onoff(calls[0].gl.cull), calls[0].gl.cull_mode);
}

void stencil_check_pass(const stencil_pass_check_t *c, bool single_pass) {
    int single = single_pass;
    wire_t in = {0}, out;
    wire_add(&in, "single", WIRE_BYTES, &single, sizeof single);
    judge_produce(c->case_name, &in, &out);
    wire_free(&in);
    char fn[64];
    snprintf(fn, sizeof fn, "%s()", c->fn);
    for (int start = 0; start < START_COUNT; start++) {
        char who[256];
        snprintf(who, sizeof who, "%s(%s, ...) %s", c->fn, single_pass ? "true" : "false", start_names[start]);
        const pass_record_t *calls;
        int n = stencil_draws_of(&out, start, fn, &calls);
        for (int i = 0; i < n; i++) c->check_draw(who, &calls[i], i);
        if (single_pass)
            stencil_check_single_pass(who, calls, n);
        else
            stencil_check_two_pass(who, calls, n);
        c->check_counts(who, calls, n);
    }
    wire_free(&out);
}
