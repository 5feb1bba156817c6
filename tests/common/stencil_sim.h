/* stencil_sim — the judges' model of what GL does with a recorded pass
 * state (glstate.h's pass_record_t): the stencil test and operations of
 * each side, face culling, the depth test against the visible surface, and
 * the count a stencil pass leaves at a pixel. The stencil labs judge a
 * student's state by this effect, never by its literal encoding, so every
 * equivalent one passes (glFrontFace(GL_CW) with the face names swapped,
 * GL_LEQUAL for GL_LESS, a stencil function that always passes, the
 * counting moved to the other depth slot with the depth function
 * inverted, wrapping operations in either order ...). */
#ifndef SHADELAB_STENCIL_SIM_H
#define SHADELAB_STENCIL_SIM_H

#include <stdbool.h>
#include <stddef.h>

#include "glstate.h"
#include "wire.h"

/* GL's stencil test: (ref & mask) FUNC (stencil & mask), ref clamped to 8 bits. */
bool stencil_passes(GLint func, GLint ref, GLint mask, int stencil);
/* An 8-bit stencil operation as GL does it. */
int stencil_op(GLint op, int stencil, GLint ref);

/* The stencil state GL applies to one side of the geometry. */
typedef struct stencil_face_t {
    bool drawn; /* not culled */
    GLint func, ref, mask, sfail, zfail, zpass, write_mask;
} stencil_face_t;

/* The state for the faces wound counter-clockwise on screen (ccw: the
 * volumes' front faces and the scene's visible surfaces) or clockwise:
 * which of GL's front and back states that is follows glFrontFace. */
stencil_face_t stencil_face(const pass_record_t *r, bool ccw);
/* The first stencil value (0..255) at which the face's stencil test fails;
 * -1 when it passes everywhere. */
int stencil_first_failing(const stencil_face_t *f);

/* Whether the depth test lets through a fragment in front of the visible
 * surface (in_front) or behind it. GL_EQUAL and GL_NEVER let none through:
 * a volume face is never exactly on the surface. */
bool stencil_depth_passes(const draw_state_t *g, bool in_front);
/* One fragment of a face, in front of the visible surface or behind it,
 * through the depth and stencil tests: the stencil's new value. Without
 * the stencil test nothing is written. */
int stencil_fragment(const pass_record_t *r, const stencil_face_t *f, int stencil, bool in_front);
/* Whether the stencil neither rejects nor changes anything, on either side. */
bool stencil_inert(const pass_record_t *r);

/* The volume faces in front of and behind the visible surface at one
 * pixel, the stencil there before the pass, and the order in which one
 * draw's fragments of the two sides arrive. */
typedef struct stencil_pixel_t {
    int front, back;               /* front and back faces in front of the surface */
    int hidden_front, hidden_back; /* ... behind it */
    int before;                    /* the stencil before the pass */
    int order;                     /* 0 back faces first, 1 front faces first, 2 alternating from a back face */
} stencil_pixel_t;
extern const char *const stencil_order_names[3];

/* The stencil after the recorded draws at a pixel like c: each draw
 * rasterises the sides it does not cull, in c's order. */
int stencil_simulate(const pass_record_t *calls, int count, const stencil_pixel_t *c);

/* What each draw does to each side of the volumes, "; draw <i>: ..." per
 * draw, for messages. */
void stencil_describe_draws(const pass_record_t *calls, int count, char *out, size_t size);

/* The checks that every counting draw of a stencil pass shares, whatever
 * its method: no colour or depth writes, the stencil test on, and every
 * fragment of a drawn side counted (the test passes at any value). `who`
 * names the call and the start state; i is the draw. */
void stencil_check_counting_draw(const char *who, const pass_record_t *r, int i);

/* How a stencil pass splits its draws: two-pass, two draws, each
 * rasterising one side of the volumes and culling the other (n >= 1
 * asserted); single pass, one draw of both sides. */
void stencil_check_two_pass(const char *who, const pass_record_t *calls, int n);
void stencil_check_single_pass(const char *who, const pass_record_t *calls, int n);

/* A lab's stencil pass, judged from every start state: the producer's case
 * (prod_send_pass_draws) runs with single_pass, and for each start every
 * draw goes through check_draw (the lab's own rules, after
 * stencil_check_counting_draw if it wants them), the split through
 * stencil_check_two_pass or _single_pass, and the draws together through
 * check_counts (the lab's simulated pixel cases). `fn` names the
 * student's function in messages ("stencil_pass"). */
typedef struct stencil_pass_check_t {
    const char *case_name, *fn;
    void (*check_draw)(const char *who, const pass_record_t *r, int i);
    void (*check_counts)(const char *who, const pass_record_t *calls, int n);
} stencil_pass_check_t;
void stencil_check_pass(const stencil_pass_check_t *check, bool single_pass);

/* From a producer's answer (prod_send_pass_states / prod_send_pass_draws):
 * the state function's record from start `start`, and the pass's draws
 * from it (their count; fails the test when `fn` drew more than
 * PASS_MAX_DRAWS times). */
pass_record_t stencil_state_of(const wire_t *out, int start);
int stencil_draws_of(const wire_t *out, int start, const char *fn, const pass_record_t **calls);

/* "on" or "off". */
const char *stencil_onoff(bool on);

#endif
