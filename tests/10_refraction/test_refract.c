/* Lab 10 — graded tests, from the definitions: Snell's law as the relation
 * of the sines and the plane of incidence, the Fresnel equations and
 * Schlick's formula in double precision, the Abbe number's definition,
 * analytic ray-sphere paths (both interfaces), ray-prism paths and the
 * critical angle for the rendered glass. The student's C and GLSL come back
 * from the producer as data. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <criterion/criterion.h>

#include "cases.h"
#include "judge.h"
#include "oracle.h"
#include "shadelab/rt.h"
#include "world.h"

/* The outputs of glass.frag (lab.h, which the judge does not include) and
 * the Fresnel modes (student.h). */
enum { OUT_RADIANCE = 1, OUT_TIR = 4 };
enum { MODE_EXACT, MODE_SCHLICK, MODE_OFF };

/* ---- small helpers ----------------------------------------------------------------- */

static unsigned rng;
static double rnd(void) {
    rng = rng * 1664525u + 1013904223u;
    return (double)(rng >> 8) / 16777216.0;
}
static double dot3(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
static void cross3(const double a[3], const double b[3], double c[3]) {
    c[0] = a[1] * b[2] - a[2] * b[1], c[1] = a[2] * b[0] - a[0] * b[2], c[2] = a[0] * b[1] - a[1] * b[0];
}
static double norm3(const double a[3]) { return sqrt(dot3(a, a)); }
static void normalize3(double a[3]) {
    double l = norm3(a);
    for (int k = 0; k < 3; k++) a[k] /= l;
}
static void random_unit(double d[3]) {
    double z = 2 * rnd() - 1, phi = 6.283185307179586 * rnd(), r = sqrt(1 - z * z);
    d[0] = r * cos(phi), d[1] = r * sin(phi), d[2] = z;
}
static void to_double(const float f[3], double d[3]) {
    for (int k = 0; k < 3; k++) d[k] = f[k];
}
/* The angle between a (unit) and b in radians; pi when b is zero or not finite. */
static double angle_to(const double a[3], const double b[3]) {
    double bl = norm3(b), c[3];
    if (!(bl > 0) || !isfinite(bl)) return 3.14159265358979;
    cross3(a, b, c);
    return atan2(norm3(c), dot3(a, b));
}

/* ---- the definitions --------------------------------------------------------------- */

/* Snell's law for incident i (unit), the normal n on i's side (unit),
 * eta = n1 / n2: the part of t across n is eta times i's, the part along n
 * makes t a unit vector going on through. False past the critical angle. */
static bool ref_refract(const double i[3], const double n[3], double eta, double t[3]) {
    double c = -dot3(i, n), s2 = eta * eta * (1 - c * c);
    if (s2 > 1) return false;
    for (int k = 0; k < 3; k++) t[k] = eta * i[k] + (eta * c - sqrt(1 - s2)) * n[k];
    return true;
}

/* The Fresnel equations for unpolarised light; 1 past the critical angle. */
static double ref_fresnel(double cos_i, double n1, double n2, double *rs, double *rp) {
    double s2 = (n1 / n2) * (n1 / n2) * (1 - cos_i * cos_i);
    double s = 1, p = 1;
    if (s2 <= 1) {
        double ct = sqrt(1 - s2);
        s = (n1 * cos_i - n2 * ct) / (n1 * cos_i + n2 * ct), s *= s;
        p = (n1 * ct - n2 * cos_i) / (n1 * ct + n2 * cos_i), p *= p;
    }
    if (rs) *rs = s;
    if (rp) *rp = p;
    return 0.5 * (s + p);
}

/* Schlick: R0 + (1 - R0)(1 - cos)^5, with cos on the less dense side. */
static double ref_schlick(double cos_i, double n1, double n2) {
    double c = cos_i;
    if (n1 > n2) {
        double s2 = (n1 / n2) * (n1 / n2) * (1 - cos_i * cos_i);
        if (s2 > 1) return 1;
        c = sqrt(1 - s2);
    }
    double r0 = (n1 - n2) / (n1 + n2);
    return r0 * r0 + (1 - r0 * r0) * pow(1 - c, 5);
}

/* One crossing of a glass of index ior in air, n the outward normal. */
typedef struct ref_crossing_t {
    double reflected[3], refracted[3], R, T, cos_i, n1, n2;
    bool entering, tir;
} ref_crossing_t;
static void ref_cross(const double i[3], const double n[3], double ior, int mode, ref_crossing_t *c) {
    double d = dot3(i, n), facing[3];
    c->entering = d < 0;
    for (int k = 0; k < 3; k++) facing[k] = c->entering ? n[k] : -n[k];
    c->n1 = c->entering ? 1 : ior, c->n2 = c->entering ? ior : 1, c->cos_i = fabs(d);
    for (int k = 0; k < 3; k++) c->reflected[k] = i[k] - 2 * d * n[k];
    c->tir = !ref_refract(i, facing, c->n1 / c->n2, c->refracted);
    if (c->tir) memset(c->refracted, 0, sizeof c->refracted);
    c->R = c->tir                 ? 1
           : mode == MODE_EXACT   ? ref_fresnel(c->cos_i, c->n1, c->n2, NULL, NULL)
           : mode == MODE_SCHLICK ? ref_schlick(c->cos_i, c->n1, c->n2)
                                  : 0;
    c->T = 1 - c->R;
}

/* ---- asking the producer ------------------------------------------------------------ */

/* The C case `name` on n records of `size` floats: its results (n records
 * of result_size bytes) into out. */
static void run_c(const char *name, const float *inputs, int n, int size, void *out, size_t result_size) {
    wire_t in = {0}, res;
    wire_add(&in, "inputs", WIRE_BYTES, inputs, sizeof(float) * (size_t)size * (size_t)n);
    judge_produce(name, &in, &res);
    judge_get(&res, "results", out, result_size * (size_t)n);
    wire_free(&in), wire_free(&res);
}

/* The GLSL functions modes[0..count) on n pairs (a, b), in one run of the
 * producer (each run opens the lab, its environment and shaders, which
 * costs more than the probes): out[j * n + i] is mode j's result on pair i. */
static void run_probes(const int *modes, int count, const float (*pairs)[4], int n, float (*out)[4]) {
    wire_t in = {0}, res;
    wire_add(&in, "pairs", WIRE_BYTES, pairs, sizeof(float[4]) * 2 * (size_t)n);
    wire_add(&in, "mode", WIRE_BYTES, &modes[0], sizeof modes[0]);
    wire_add(&in, "modes", WIRE_BYTES, modes, sizeof modes[0] * (size_t)count);
    judge_produce_limited("functions", &in, 6.0, &res);
    judge_get(&res, "results", out, sizeof(float[4]) * (size_t)n * (size_t)count);
    wire_free(&in), wire_free(&res);
}

/* The GLSL function `mode` on n pairs (a, b): out[i] its result. */
static void run_probe(int mode, const float (*pairs)[4], int n, float (*out)[4]) {
    run_probes(&mode, 1, pairs, n, out);
}

/* ---- Snell's law --------------------------------------------------------------------- */

#define SNELL_N 600

/* Cases (i, n, eta) with n on i's side: canonical ones (normal incidence,
 * 45 degrees in and out, grazing, past the critical angle), then random
 * directions at indices from 1/2.5 to 2.5. */
static int snell_inputs(float (*in)[7]) {
    static const double canon[][7] = {
        {0, -1, 0, 0, 1, 0, 1 / 1.5},
        {0, -1, 0, 0, 1, 0, 1.5},
        {0.70710678, -0.70710678, 0, 0, 1, 0, 1 / 1.5},
        {0.70710678, -0.70710678, 0, 0, 1, 0, 1.5}, /* 45 degrees in glass: past the critical 41.8 */
        {0.6, -0.8, 0, 0, 1, 0, 1.333},
        {0.9999, -0.01414, 0, 0, 1, 0, 1 / 2.417},
        {0, 0.6, -0.8, 0, 0, 1, 2.417},
        {0.3, 0, -0.9539392, 0, 0, 1, 1},
    };
    int n = 0;
    for (size_t c = 0; c < sizeof canon / sizeof canon[0]; c++, n++)
        for (int k = 0; k < 7; k++) in[n][k] = (float)canon[c][k];
    rng = 3u;
    while (n < SNELL_N) {
        double i[3], nn[3];
        random_unit(i), random_unit(nn);
        double d = dot3(i, nn);
        if (fabs(d) < 1e-3) continue;
        if (d > 0)
            for (int k = 0; k < 3; k++) nn[k] = -nn[k];
        double eta = rnd() < 0.5 ? 1 / (1 + 1.5 * rnd()) : 1 + 1.5 * rnd();
        for (int k = 0; k < 3; k++) in[n][k] = (float)i[k], in[n][3 + k] = (float)nn[k];
        in[n++][6] = (float)eta;
    }
    return n;
}

/* Checks t = refract(i, n, eta) against Snell's law; NULL when it holds,
 * else what is wrong (into msg). */
static const char *check_snell(const float in[7], const float t_f[3], char *msg, size_t size) {
    double i[3], n[3], t[3], axis[3], eta = in[6];
    to_double(in, i), to_double(in + 3, n), to_double(t_f, t);
    cross3(i, n, axis);
    double sin_i = norm3(axis), beyond = eta * sin_i, len = norm3(t);
    if (!isfinite(len)) return snprintf(msg, size, "not a number (a square root of a negative?)"), msg;
    if (beyond > 1 + 1e-4) { /* past the critical angle */
        if (len > 1e-6)
            return snprintf(msg, size, "past the critical angle (eta sin(i) = %.4f > 1) it must be the zero vector",
                            beyond),
                   msg;
        return NULL;
    }
    if (beyond > 1 - 1e-4) /* at the critical angle either a zero or a grazing vector */
        return len < 1e-6 || fabs(len - 1) < 1e-4
                   ? NULL
                   : (snprintf(msg, size, "at the critical angle: zero or unit length"), msg);
    if (!(fabs(len - 1) < 1e-5)) return snprintf(msg, size, "not a unit vector (length %.6f)", len), msg;
    double tn[3];
    cross3(t, n, tn);
    double sin_t = norm3(tn) / len;
    if (!(dot3(t, n) < 0))
        return snprintf(msg, size, "it does not go through the surface (t . n = %.4f >= 0)", dot3(t, n)), msg;
    if (!(fabs(beyond - sin_t) < 1e-5))
        return snprintf(msg, size, "n1 sin(i) / n2 = %.6f but sin(t) = %.6f (Snell: they are equal)", beyond, sin_t),
               msg;
    if (sin_i > 1e-3 && !(dot3(tn, axis) > 0))
        return snprintf(msg, size, "t bends to the wrong side of the normal: its part across n points against i's"),
               msg;
    if (sin_i > 1e-3 && !(fabs(dot3(t, axis)) / sin_i < 1e-5))
        return snprintf(msg, size, "t leaves the plane of i and n (t . (i x n) / |i x n| = %.2g)",
                        dot3(t, axis) / sin_i),
               msg;
    return NULL;
}

Test(snell, c_refraction_obeys_snells_law) {
    static float in[SNELL_N][7], out[SNELL_N][4];
    int n = snell_inputs(in);
    run_c("refract", &in[0][0], n, 7, out, sizeof out[0]);
    char msg[160];
    for (int k = 0; k < n; k++) {
        const char *bad = check_snell(in[k], out[k], msg, sizeof msg);
        double i[3], nn[3], axis[3];
        to_double(in[k], i), to_double(in[k] + 3, nn), cross3(i, nn, axis);
        double beyond = in[k][6] * norm3(axis);
        bool tir = beyond > 1 + 1e-4, clear = beyond < 1 - 1e-4;
        if (!bad && tir && out[k][3] != 0.0f) bad = "past the critical angle it must return false";
        if (!bad && clear && out[k][3] == 0.0f)
            bad = "it returned false (total internal reflection) below the critical angle";
        if (bad)
            cr_assert_fail("refract_dir(i = (%.4f, %.4f, %.4f), n = (%.4f, %.4f, %.4f), eta = %.4f) gave t = (%.5f, "
                           "%.5f, %.5f), returning %s: %s (README, Snell's law)",
                           in[k][0], in[k][1], in[k][2], in[k][3], in[k][4], in[k][5], in[k][6], out[k][0], out[k][1],
                           out[k][2], out[k][3] != 0.0f ? "true" : "false", bad);
    }
}

static void snell_pairs(const float (*in)[7], int n, float (*pairs)[4]) {
    for (int k = 0; k < n; k++) {
        for (int c = 0; c < 3; c++) pairs[2 * k][c] = in[k][c], pairs[2 * k + 1][c] = in[k][3 + c];
        pairs[2 * k][3] = in[k][6], pairs[2 * k + 1][3] = 0;
    }
}

Test(snell, glsl_refraction_obeys_snells_law) {
    static float in[SNELL_N][7], pairs[2 * SNELL_N][4], out[SNELL_N][4];
    int n = snell_inputs(in);
    snell_pairs((const float(*)[7])in, n, pairs);
    run_probe(PROBE_REFRACT, (const float(*)[4])pairs, n, out);
    char msg[160];
    for (int k = 0; k < n; k++) {
        const char *bad = check_snell(in[k], out[k], msg, sizeof msg);
        if (bad)
            cr_assert_fail("refract_dir(i = (%.4f, %.4f, %.4f), n = (%.4f, %.4f, %.4f), eta = %.4f) in refract.glsl "
                           "gave t = (%.5f, %.5f, %.5f): %s (README, Snell's law)",
                           in[k][0], in[k][1], in[k][2], in[k][3], in[k][4], in[k][5], in[k][6], out[k][0], out[k][1],
                           out[k][2], bad);
    }
}

/* The way back: refracting -t (with the normal on its side, -n, and the
 * indices swapped) gives -i, in C and in GLSL. */
Test(snell, refraction_is_reversible) {
    static float in[SNELL_N][7], back[SNELL_N][7], pairs[2 * SNELL_N][4], out[SNELL_N][4];
    int n = snell_inputs(in), m = 0;
    int from[SNELL_N];
    for (int k = 0; k < n; k++) {
        double i[3], nn[3], t[3];
        to_double(in[k], i), to_double(in[k] + 3, nn);
        double axis[3];
        cross3(i, nn, axis);
        if (in[k][6] * norm3(axis) > 0.999 || !ref_refract(i, nn, in[k][6], t)) continue;
        for (int c = 0; c < 3; c++) back[m][c] = (float)-t[c], back[m][3 + c] = -in[k][3 + c];
        back[m][6] = 1.0f / in[k][6];
        from[m++] = k;
    }
    cr_assert(m > 300, "test setup: %d reversible cases", m);
    for (int pass = 0; pass < 2; pass++) {
        if (pass == 0)
            run_c("refract", &back[0][0], m, 7, out, sizeof out[0]);
        else {
            snell_pairs((const float(*)[7])back, m, pairs);
            run_probe(PROBE_REFRACT, (const float(*)[4])pairs, m, out);
        }
        for (int k = 0; k < m; k++) {
            double want[3], got[3];
            for (int c = 0; c < 3; c++) want[c] = -in[from[k]][c];
            to_double(out[k], got);
            if (angle_to(want, got) > 2e-4)
                cr_assert_fail("%s: refract_dir(-t, -n, 1 / eta) for t = refract(i = (%.4f, %.4f, %.4f), n, eta = "
                               "%.4f) gave (%.5f, %.5f, %.5f), not -i: light retraces its path backwards, from the "
                               "dense side as from the thin one",
                               pass ? "refract.glsl" : "student.c", in[from[k]][0], in[from[k]][1], in[from[k]][2],
                               in[from[k]][6], got[0], got[1], got[2]);
        }
    }
}

/* ---- Fresnel --------------------------------------------------------------------------- */

#define FRESNEL_N 400

/* (cos_i, n1, n2): normal incidence, grazing, Brewster's angle and random
 * angles, entering and leaving, for several index pairs. */
static int fresnel_inputs(float (*in)[3]) {
    static const float pairs[][2] = {{1.0f, 1.5f},   {1.5f, 1.0f},   {1.0f, 2.417f}, {2.417f, 1.0f},
                                     {1.0f, 1.333f}, {1.333f, 1.0f}, {1.2f, 1.9f},   {1.9f, 1.2f}};
    int n = 0;
    rng = 21u;
    for (size_t p = 0; p < sizeof pairs / sizeof pairs[0]; p++) {
        float n1 = pairs[p][0], n2 = pairs[p][1];
        float brewster = cosf(atanf(n2 / n1));
        float fixed[3] = {1.0f, 0.0f, brewster};
        for (int k = 0; k < 3; k++) in[n][0] = fixed[k], in[n][1] = n1, in[n++][2] = n2;
        for (int k = 0; k < FRESNEL_N / 8 - 3; k++) in[n][0] = (float)rnd(), in[n][1] = n1, in[n++][2] = n2;
    }
    return n;
}

Test(fresnel, exact_matches_the_equations) {
    static float in[FRESNEL_N][3], out[FRESNEL_N][4], pairs[2 * FRESNEL_N][4], glsl[FRESNEL_N][4];
    int n = fresnel_inputs(in);
    run_c("fresnel", &in[0][0], n, 3, out, sizeof out[0]);
    for (int k = 0; k < n; k++) {
        for (int c = 0; c < 3; c++) pairs[2 * k][c] = in[k][c], pairs[2 * k + 1][c] = 0;
        pairs[2 * k][3] = pairs[2 * k + 1][3] = 0;
    }
    run_probe(PROBE_FRESNEL, (const float(*)[4])pairs, n, glsl);
    for (int k = 0; k < n; k++) {
        double rs, rp, r = ref_fresnel(in[k][0], in[k][1], in[k][2], &rs, &rp);
        const char *what = in[k][0] == 1.0f   ? " (normal incidence: ((n1 - n2) / (n1 + n2))^2)"
                           : in[k][0] == 0.0f ? " (grazing: everything is reflected)"
                                              : "";
        if (!(fabs(out[k][0] - r) < 1e-4 && fabs(out[k][1] - rs) < 1e-4 && fabs(out[k][2] - rp) < 1e-4))
            cr_assert_fail("fresnel_exact(cos_i = %.4f, n1 = %.3f, n2 = %.3f) in student.c gave R = %.5f, R_s = "
                           "%.5f, R_p = %.5f; the Fresnel equations give %.5f, %.5f, %.5f%s (README, Fresnel)",
                           in[k][0], in[k][1], in[k][2], out[k][0], out[k][1], out[k][2], r, rs, rp, what);
        if (!(fabs(glsl[k][0] - r) < 1e-4))
            cr_assert_fail("fresnel_exact(cos_i = %.4f, n1 = %.3f, n2 = %.3f) in refract.glsl gave %.5f; the "
                           "Fresnel equations give %.5f%s (README, Fresnel)",
                           in[k][0], in[k][1], in[k][2], glsl[k][0], r, what);
    }
    /* Brewster's angle, tan = n2 / n1: no p-polarised reflection. */
    for (int k = 2; k < n; k += FRESNEL_N / 8)
        cr_expect(fabsf(out[k][2]) < 1e-5f,
                  "at Brewster's angle (cos_i = %.4f for n1 = %.3f, n2 = %.3f) R_p must vanish; fresnel_exact() gave "
                  "%.3g",
                  in[k][0], in[k][1], in[k][2], out[k][2]);
}

Test(fresnel, schlick_matches_its_formula) {
    static float in[FRESNEL_N][3], out[FRESNEL_N][4], pairs[2 * FRESNEL_N][4], glsl[FRESNEL_N][4];
    int n = fresnel_inputs(in);
    run_c("fresnel", &in[0][0], n, 3, out, sizeof out[0]);
    for (int k = 0; k < n; k++) {
        for (int c = 0; c < 3; c++) pairs[2 * k][c] = in[k][c], pairs[2 * k + 1][c] = 0;
        pairs[2 * k][3] = pairs[2 * k + 1][3] = 0;
    }
    run_probe(PROBE_FRESNEL, (const float(*)[4])pairs, n, glsl);
    for (int k = 0; k < n; k++) {
        double s = ref_schlick(in[k][0], in[k][1], in[k][2]);
        const char *rule = in[k][1] > in[k][2] ? "; leaving the denser medium it takes the cosine on the other side, "
                                                 "and is 1 past the critical angle"
                                               : "";
        if (!(fabs(out[k][3] - s) < 1e-4))
            cr_assert_fail("fresnel_schlick(cos_i = %.4f, n1 = %.3f, n2 = %.3f) in student.c gave %.5f; Schlick's "
                           "approximation is %.5f%s (README, Fresnel)",
                           in[k][0], in[k][1], in[k][2], out[k][3], s, rule);
        if (!(fabs(glsl[k][1] - s) < 1e-4))
            cr_assert_fail("fresnel_schlick(cos_i = %.4f, n1 = %.3f, n2 = %.3f) in refract.glsl gave %.5f; "
                           "Schlick's approximation is %.5f%s (README, Fresnel)",
                           in[k][0], in[k][1], in[k][2], glsl[k][1], s, rule);
    }
}

/* ---- one crossing ----------------------------------------------------------------------- */

#define CROSS_N 500

/* (i, n outward, ior, mode): both sides, every mode, indices 1.1 .. 2.45. */
static int cross_inputs(float (*in)[8]) {
    rng = 41u;
    int n = 0;
    while (n < CROSS_N) {
        double i[3], nn[3];
        random_unit(i), random_unit(nn);
        if (fabs(dot3(i, nn)) < 2e-3) continue;
        for (int k = 0; k < 3; k++) in[n][k] = (float)i[k], in[n][3 + k] = (float)nn[k];
        in[n][6] = (float)(1.1 + 1.35 * rnd());
        in[n][7] = (float)(n % 3);
        n++;
    }
    return n;
}

typedef struct got_crossing_t {
    double reflected[3], refracted[3], R, T;
    bool entering, tir;
} got_crossing_t;

/* The C and GLSL crossings of the inputs. */
static void run_crossings(const float (*in)[8], int n, got_crossing_t *c_out, got_crossing_t *glsl_out) {
    static cross_record_t rec[CROSS_N];
    static float pairs[2 * CROSS_N][4], got[3 * CROSS_N][4];
    run_c("cross", &in[0][0], n, 8, rec, sizeof rec[0]);
    for (int k = 0; k < n; k++) {
        for (int c = 0; c < 3; c++) pairs[2 * k][c] = in[k][c], pairs[2 * k + 1][c] = in[k][3 + c];
        pairs[2 * k][3] = in[k][6], pairs[2 * k + 1][3] = in[k][7];
    }
    static const int modes[3] = {PROBE_CROSS_REFRACTED, PROBE_CROSS_REFLECTED, PROBE_CROSS_FLAGS};
    run_probes(modes, 3, (const float(*)[4])pairs, n, got);
    const float(*a)[4] = got, (*b)[4] = got + n, (*f)[4] = got + 2 * n;
    for (int k = 0; k < n; k++) {
        to_double(rec[k].reflected, c_out[k].reflected), to_double(rec[k].refracted, c_out[k].refracted);
        c_out[k].R = rec[k].reflectance, c_out[k].T = rec[k].transmittance;
        c_out[k].entering = rec[k].entering != 0, c_out[k].tir = rec[k].tir != 0;
        to_double(b[k], glsl_out[k].reflected), to_double(a[k], glsl_out[k].refracted);
        glsl_out[k].R = a[k][3], glsl_out[k].T = b[k][3];
        glsl_out[k].entering = f[k][0] > 0.5f, glsl_out[k].tir = f[k][1] > 0.5f;
    }
}

static const char *const mode_names[3] = {"FRESNEL_EXACT", "FRESNEL_SCHLICK", "FRESNEL_OFF"};

/* Entering or leaving by the sign of n . i, the directions and the flags. */
Test(crossing, entering_and_leaving) {
    static float in[CROSS_N][8];
    static got_crossing_t got[2][CROSS_N];
    int n = cross_inputs(in);
    run_crossings((const float(*)[8])in, n, got[0], got[1]);
    for (int side = 0; side < 2; side++)
        for (int k = 0; k < n; k++) {
            double i[3], nn[3];
            to_double(in[k], i), to_double(in[k] + 3, nn);
            ref_crossing_t want;
            ref_cross(i, nn, in[k][6], (int)in[k][7], &want);
            const got_crossing_t *g = &got[side][k];
            const char *bad = NULL;
            /* Within the critical angle's band either answer is accepted. */
            double axis[3];
            cross3(i, nn, axis);
            bool band = !want.entering && fabs(in[k][6] * norm3(axis) - 1) < 1e-4;
            if (!isfinite(norm3(g->reflected)) || !isfinite(norm3(g->refracted)) || !isfinite(g->R) || !isfinite(g->T))
                bad = "a direction or R or T is not a number (a square root of a negative?)";
            else if (g->entering != want.entering)
                bad = want.entering ? "n . i < 0: the ray enters the glass" : "n . i > 0: the ray leaves the glass";
            else if (!band && g->tir != want.tir)
                bad = want.tir ? "past the critical angle: total internal reflection"
                               : "no total internal reflection here";
            else if (angle_to(want.reflected, g->reflected) > 1e-3 || fabs(norm3(g->reflected) - 1) > 1e-4)
                bad = "the reflected direction: the mirror of i about the surface, unit length";
            else if (!band && !want.tir &&
                     (angle_to(want.refracted, g->refracted) > 1e-3 || fabs(norm3(g->refracted) - 1) > 1e-4))
                bad = want.entering ? "the refracted direction entering: the normal on i's side and eta = 1 / ior"
                                    : "the refracted direction leaving: the normal on i's side (-n) and eta = ior / 1";
            else if (!band && want.tir && norm3(g->refracted) > 1e-5)
                bad = "at total internal reflection the refracted direction is the zero vector";
            if (bad)
                cr_assert_fail("cross_surface(i = (%.4f, %.4f, %.4f), n = (%.4f, %.4f, %.4f), ior = %.3f) in %s: %s. "
                               "Got entering %d, tir %d, reflected (%.4f, %.4f, %.4f), refracted (%.4f, %.4f, %.4f); "
                               "expected entering %d, tir %d, reflected (%.4f, %.4f, %.4f), refracted (%.4f, %.4f, "
                               "%.4f) (README, Entering and leaving)",
                               i[0], i[1], i[2], nn[0], nn[1], nn[2], in[k][6], side ? "refract.glsl" : "student.c",
                               bad, g->entering, g->tir, g->reflected[0], g->reflected[1], g->reflected[2],
                               g->refracted[0], g->refracted[1], g->refracted[2], want.entering, want.tir,
                               want.reflected[0], want.reflected[1], want.reflected[2], want.refracted[0],
                               want.refracted[1], want.refracted[2]);
        }
}

/* R by the mode at the right angle and indices, T = 1 - R. */
Test(crossing, reflectance_by_mode) {
    static float in[CROSS_N][8];
    static got_crossing_t got[2][CROSS_N];
    int n = cross_inputs(in);
    run_crossings((const float(*)[8])in, n, got[0], got[1]);
    for (int side = 0; side < 2; side++)
        for (int k = 0; k < n; k++) {
            double i[3], nn[3], axis[3];
            to_double(in[k], i), to_double(in[k] + 3, nn);
            cross3(i, nn, axis);
            int mode = (int)in[k][7];
            ref_crossing_t want;
            ref_cross(i, nn, in[k][6], mode, &want);
            if (!want.entering && fabs(in[k][6] * norm3(axis) - 1) < 1e-3) continue; /* at the critical angle */
            const got_crossing_t *g = &got[side][k];
            if (!(fabs(g->R + g->T - 1) < 1e-5))
                cr_assert_fail("cross_surface() in %s: R = %.5f and T = %.5f do not add up to 1 (what is not "
                               "reflected is refracted)",
                               side ? "refract.glsl" : "student.c", g->R, g->T);
            if (!(fabs(g->R - want.R) < 2e-4))
                cr_assert_fail("cross_surface(i = (%.4f, %.4f, %.4f), n = (%.4f, %.4f, %.4f), ior = %.3f, %s) in %s "
                               "gave R = %.5f; expected %.5f: %s",
                               i[0], i[1], i[2], nn[0], nn[1], nn[2], in[k][6], mode_names[mode],
                               side ? "refract.glsl" : "student.c", g->R, want.R,
                               want.tir ? "total internal reflection reflects everything, in every mode"
                               : mode == MODE_OFF
                                   ? "FRESNEL_OFF reflects nothing (except at total internal reflection)"
                                   : "the Fresnel term of the angle on the incident side, from the index there (n1) "
                                     "to the one beyond (n2)");
        }
}

/* ---- dispersion ------------------------------------------------------------------------ */

Test(dispersion, indices_from_abbe) {
    static const float in[][2] = {{1.5168f, 64.17f}, {1.62f, 36.37f}, {2.417f, 55.3f},
                                  {1.333f, 55.7f},   {1.8f, 10.0f},   {1.5f, 5.0f}};
    enum { N = sizeof in / sizeof in[0] };
    float out[N][3];
    run_c("dispersion", &in[0][0], N, 2, out, sizeof out[0]);
    for (int k = 0; k < N; k++) {
        double nd = in[k][0], v = in[k][1], spread = (nd - 1) / v;
        if (!(fabs(out[k][1] - nd) < 1e-5 && fabs((out[k][2] - out[k][0]) - spread) < 1e-5 &&
              fabs(0.5 * (out[k][0] + out[k][2]) - nd) < 1e-5))
            cr_assert_fail("dispersion_indices(n_d = %.4f, V = %.2f) gave (%.5f, %.5f, %.5f): green is n_d, blue "
                           "minus red is n_F - n_C = (n_d - 1) / V = %.5f, spread evenly about green (README, "
                           "Dispersion)",
                           nd, v, out[k][0], out[k][1], out[k][2], spread);
    }
}

/* ---- the rendered glass ---------------------------------------------------------------- */

#define GLASS_PX 200

static void look_at(const vec3 eye, const vec3 target, float fov, mat4 view_proj) {
    mat4 view, proj;
    glm_lookat((float *)eye, (float *)target, (vec3){0, 1, 0}, view);
    glm_perspective(glm_rad(fov), 1.0f, 0.05f, 50.0f, proj);
    glm_mat4_mul(proj, view, view_proj);
}

/* The glass alone as the producer renders it: the lab opened with `sets`,
 * the camera, `output`, looking up `cube` (CUBE_*), with the indices
 * ior_rgb when not NULL. */
/* Where the sphere tests look from. */
static const double sphere_eye[3] = {0.9, 1.3, 2.4};

/* One render of the glass the judge asks for: the lab's settings, the
 * view, what the glass writes, the cube it looks up and the indices per
 * channel (NULL: the lab's). */
typedef struct glass_request_t {
    const char *const *sets;
    mat4 view_proj;
    vec3 eye;
    int output, cube;
    const float *ior_rgb;
} glass_request_t;

static void glass_inputs(const glass_request_t *r, wire_t *in) {
    app_t *app = judge_open(GLASS_PX, GLASS_PX, NULL, r->sets);
    judge_lab_request(app, in);
    judge_add_view(in, r->view_proj, r->eye, GLASS_PX, GLASS_PX);
    wire_add(in, "output", WIRE_BYTES, &r->output, sizeof r->output);
    wire_add(in, "cube", WIRE_BYTES, &r->cube, sizeof r->cube);
    if (r->ior_rgb) wire_add(in, "ior_rgb", WIRE_BYTES, r->ior_rgb, sizeof(float[3]));
    app_close(app);
}

/* The renders a test will ask for, made beforehand by one run of the lab
 * (judge_produce_series: opening the lab costs more than a render);
 * render_glass() takes each from here once. */
#define PREFETCH_MAX 4
static struct {
    glass_request_t request;
    img_t image;
    bool taken;
} prefetched[PREFETCH_MAX];
static int prefetched_count;

static bool same_request(const glass_request_t *a, const glass_request_t *b) {
    return a->sets == b->sets && a->output == b->output && a->cube == b->cube && a->ior_rgb == b->ior_rgb &&
           !memcmp(a->view_proj, b->view_proj, sizeof(mat4)) && !memcmp(a->eye, b->eye, sizeof(vec3));
}

static void prefetch_glass(const glass_request_t *requests, int n) {
    cr_assert(n <= PREFETCH_MAX);
    static wire_t in[PREFETCH_MAX], out[PREFETCH_MAX];
    for (int k = 0; k < n; k++) memset(&in[k], 0, sizeof in[k]), glass_inputs(&requests[k], &in[k]);
    judge_produce_series("glass", in, n, 10.0, out);
    for (int k = 0; k < n; k++) {
        prefetched[k].request = requests[k];
        prefetched[k].taken = false;
        judge_get_image(&out[k], "image", GLASS_PX, GLASS_PX, &prefetched[k].image);
        wire_free(&in[k]), wire_free(&out[k]);
    }
    prefetched_count = n;
}

static void render_glass(const char *const *sets, const mat4 view_proj, const vec3 eye, int output, int cube,
                         const float *ior_rgb, img_t *img) {
    glass_request_t r = {.sets = sets, .output = output, .cube = cube, .ior_rgb = ior_rgb};
    glm_mat4_copy((vec4 *)view_proj, r.view_proj);
    glm_vec3_copy((float *)eye, r.eye);
    for (int k = 0; k < prefetched_count; k++)
        if (!prefetched[k].taken && same_request(&prefetched[k].request, &r)) {
            prefetched[k].taken = true;
            *img = prefetched[k].image; /* the caller frees it */
            return;
        }
    wire_t in = {0}, out;
    glass_inputs(&r, &in);
    judge_produce_limited("glass", &in, 10.0, &out);
    judge_get_image(&out, "image", GLASS_PX, GLASS_PX, img);
    wire_free(&in), wire_free(&out);
}

/* The view of check_sphere(): from sphere_eye at the glass. */
static void sphere_view(mat4 vp, vec3 eye) {
    glm_vec3_copy((vec3){(float)sphere_eye[0], (float)sphere_eye[1], (float)sphere_eye[2]}, eye);
    look_at(eye, lab10_glass_centre, 40.0f, vp);
}

/* check_sphere()'s renders for n settings (sets[k] with cubes[k] and the
 * indices per channel ior_rgb[k]) in one run of the lab. */
static void prefetch_spheres(const char *const *const *sets, const int *cubes, const float *const *ior_rgb, int n) {
    glass_request_t r[PREFETCH_MAX];
    for (int k = 0; k < n; k++) {
        r[k] = (glass_request_t){.sets = sets[k], .output = OUT_RADIANCE, .cube = cubes[k], .ior_rgb = ior_rgb[k]};
        sphere_view(r[k].view_proj, r[k].eye);
    }
    prefetch_glass(r, n);
}

/* The unit direction of pixel (x, y)'s ray from the eye. */
static void pixel_ray(const mat4 inv_vp, const vec3 eye, int x, int y, double d[3]) {
    vec3 far;
    rt_unproject(inv_vp, x, y, 1.0f, GLASS_PX, GLASS_PX, far);
    for (int k = 0; k < 3; k++) d[k] = far[k] - eye[k];
    normalize3(d);
}

/* The analytic sphere's path for the ray from o along d: the front
 * crossing (p1, n1, its crossing) and the back one (p2 and its crossing)
 * at index ior. False when the ray misses. */
typedef struct sphere_path_t {
    double p1[3], p2[3], chord;
    ref_crossing_t front, back;
} sphere_path_t;
static bool sphere_path(const double o[3], const double d[3], double ior, int mode, sphere_path_t *s) {
    const double R = LAB10_SPHERE_RADIUS;
    double oc[3], n[3];
    for (int k = 0; k < 3; k++) oc[k] = o[k] - lab10_glass_centre[k];
    double b = dot3(oc, d), c = dot3(oc, oc) - R * R, disc = b * b - c;
    if (disc < 0 || -b - sqrt(disc) <= 0) return false;
    double t = -b - sqrt(disc);
    for (int k = 0; k < 3; k++) s->p1[k] = o[k] + t * d[k], n[k] = (s->p1[k] - lab10_glass_centre[k]) / R;
    ref_cross(d, n, ior, mode, &s->front);
    if (s->front.tir) return true;
    const double *t1 = s->front.refracted;
    double q[3];
    for (int k = 0; k < 3; k++) q[k] = s->p1[k] - lab10_glass_centre[k];
    s->chord = -2 * dot3(q, t1);
    for (int k = 0; k < 3; k++) s->p2[k] = s->p1[k] + s->chord * t1[k], n[k] = (s->p2[k] - lab10_glass_centre[k]) / R;
    ref_cross(t1, n, ior, mode, &s->back);
    return true;
}

/* What a pixel of the sphere should show: expected(path, ray, rgb) fills
 * rgb, false where no expectation is made. */
typedef bool (*expect_fn)(const double d[3], const double eye[3], double ior, const void *user, double rgb[3]);

/* The glass rendered with `sets` against expect() on the inner pixels of
 * the sphere (a 2-pixel rim left out): at most 2% may differ by more than
 * tol in any channel. */
static void check_sphere(const char *what, const char *const *sets, int cube, const float *ior_rgb, double ior,
                         expect_fn expect, const void *user, double tol, const char *report, const char *hint) {
    vec3 eye;
    mat4 vp, inv;
    sphere_view(vp, eye);
    glm_mat4_inv(vp, inv);
    img_t img = {0}, want = {0}, diff = {0};
    render_glass(sets, vp, eye, OUT_RADIANCE, cube, ior_rgb, &img);
    cr_assert(img_alloc(&want, GLASS_PX, GLASS_PX, 3) && img_alloc(&diff, GLASS_PX, GLASS_PX, 3));
    static bool hit[GLASS_PX][GLASS_PX];
    for (int y = 0; y < GLASS_PX; y++)
        for (int x = 0; x < GLASS_PX; x++) {
            double d[3], rgb[3] = {0, 0, 0};
            pixel_ray(inv, eye, x, y, d);
            sphere_path_t s;
            hit[y][x] = sphere_path(sphere_eye, d, ior, MODE_OFF, &s) && expect(d, sphere_eye, ior, user, rgb);
            for (int k = 0; k < 3; k++) img_px(&want, x, y)[k] = (float)rgb[k];
        }
    int counted = 0, wrong = 0, wx = 0, wy = 0;
    double worst = 0;
    for (int y = 2; y < GLASS_PX - 2; y++)
        for (int x = 2; x < GLASS_PX - 2; x++) {
            bool inner = true;
            for (int dy = -2; dy <= 2 && inner; dy++)
                for (int dx = -2; dx <= 2 && inner; dx++) inner = hit[y + dy][x + dx];
            if (!inner) continue;
            counted++;
            const float *g = img_px(&img, x, y), *e = img_px(&want, x, y);
            double err = g[3] < 0.5f ? 1 : 0;
            for (int k = 0; k < 3; k++) err = fmax(err, isfinite(g[k]) ? fabs((double)g[k] - e[k]) : 1);
            img_px(&diff, x, y)[0] = (float)fmin(1, err / tol / 4);
            if (err > tol) wrong++;
            if (err > worst) worst = err, wx = x, wy = y;
        }
    cr_assert(counted > 3000, "test setup: the sphere covers %d pixels", counted);
    double share = (double)wrong / counted;
    if (share > 0.02) {
        report_image(report, "expected", &want);
        report_image(report, "actual", &img);
        report_image(report, "difference", &diff);
        const float *g = img_px(&img, wx, wy), *e = img_px(&want, wx, wy);
        cr_assert_fail("%s: %.1f%% of the sphere's %d inner pixels differ from the analytic sphere by more than %.3g "
                       "(at most 2%% may); worst at pixel (%d, %d): expected (%.3f, %.3f, %.3f), rendered (%.3f, "
                       "%.3f, %.3f). %s. See %s",
                       what, 100 * share, counted, tol, wx, wy, e[0], e[1], e[2], g[0], g[1], g[2], hint,
                       report_path(report, "difference"));
    }
    img_free(&img), img_free(&want), img_free(&diff);
}

/* The direction cube's colour of direction d (unit). */
static void colour_of(const double d[3], double rgb[3]) {
    for (int k = 0; k < 3; k++) rgb[k] = 0.5 + 0.5 * d[k];
}

static bool expect_background(const double d[3], const double eye[3], double ior, const void *user, double rgb[3]) {
    (void)eye, (void)ior, (void)user;
    colour_of(d, rgb);
    return true;
}

static bool expect_single(const double d[3], const double eye[3], double ior, const void *user, double rgb[3]) {
    int mode = *(const int *)user;
    sphere_path_t s;
    if (!sphere_path(eye, d, ior, mode, &s)) return false;
    double r[3], t[3];
    colour_of(s.front.reflected, r);
    colour_of(s.front.refracted, t);
    for (int k = 0; k < 3; k++) rgb[k] = s.front.tir ? r[k] : s.front.R * r[k] + s.front.T * t[k];
    return true;
}

/* Two interfaces in the mode *user: R1 r1 + T1 (R2 r2 + T2 t2), what is
 * reflected inside at the back looked up as if it left. */
static bool expect_two(const double d[3], const double eye[3], double ior, const void *user, double rgb[3]) {
    int mode = *(const int *)user;
    sphere_path_t s;
    if (!sphere_path(eye, d, ior, mode, &s) || s.front.tir || s.back.tir) return false;
    double r1[3], r2[3], t2[3];
    colour_of(s.front.reflected, r1), colour_of(s.back.reflected, r2), colour_of(s.back.refracted, t2);
    for (int k = 0; k < 3; k++) rgb[k] = s.front.R * r1[k] + s.front.T * (s.back.R * r2[k] + s.back.T * t2[k]);
    return true;
}

/* Each channel k its own index: its direction's k-th component, after
 * one interface or (*two) both. */
typedef struct dispersed_t {
    float iors[3];
    bool two;
} dispersed_t;
static bool expect_dispersed(const double d[3], const double eye[3], double ior, const void *user, double rgb[3]) {
    (void)ior;
    const dispersed_t *u = user;
    for (int k = 0; k < 3; k++) {
        sphere_path_t s;
        double c[3];
        if (!sphere_path(eye, d, u->iors[k], MODE_OFF, &s) || s.front.tir || (u->two && s.back.tir)) return false;
        colour_of(u->two ? s.back.refracted : s.front.refracted, c);
        rgb[k] = c[k];
    }
    return true;
}

/* A white surroundings seen through tinted glass in mode `mode`: what the
 * front reflects, plus what crossed the inside (both of the back's parts)
 * times exp(-sigma * chord). */
typedef struct absorbed_t {
    float sigma[3];
    int mode;
} absorbed_t;
static bool expect_absorbed(const double d[3], const double eye[3], double ior, const void *user, double rgb[3]) {
    const absorbed_t *u = user;
    sphere_path_t s;
    if (!sphere_path(eye, d, ior, u->mode, &s) || s.front.tir || s.back.tir) return false;
    for (int k = 0; k < 3; k++) rgb[k] = s.front.R + s.front.T * exp(-u->sigma[k] * s.chord);
    return true;
}

#define SPHERE_SETS(ior, fresnel, interfaces)                                                                          \
    "object=sphere", "yaw=0", "material=custom", "ior=" ior, "dispersion=0", "absorption=0", "fresnel=" fresnel,       \
        "interfaces=" interfaces

Test(render, glass_vanishes_at_index_1) {
    static const char *const single[] = {SPHERE_SETS("1", "exact", "single"), NULL};
    static const char *const two[] = {SPHERE_SETS("1", "exact", "two"), NULL};
    static const char *const glass[] = {SPHERE_SETS("1.5", "off", "single"), NULL};
    prefetch_spheres((const char *const *const[]){single, two, glass},
                     (const int[]){CUBE_DIRECTION, CUBE_DIRECTION, CUBE_DIRECTION},
                     (const float *const[]){NULL, NULL, NULL}, 3);
    const char *hint = "with n = 1 nothing bends and nothing is reflected: the sphere shows what lies behind it";
    check_sphere("the sphere of index 1, one interface", single, CUBE_DIRECTION, NULL, 1.0, expect_background, NULL,
                 0.01, "render__index_1_single", hint);
    check_sphere("the sphere of index 1, two interfaces", two, CUBE_DIRECTION, NULL, 1.0, expect_background, NULL, 0.01,
                 "render__index_1_two", hint);
    /* ... and only then: at 1.5 it bends the view behind it. */
    vec3 eye;
    mat4 vp, inv;
    sphere_view(vp, eye);
    glm_mat4_inv(vp, inv);
    img_t img = {0};
    render_glass(glass, vp, eye, OUT_RADIANCE, CUBE_DIRECTION, NULL, &img);
    int on = 0, bent = 0;
    for (int y = 0; y < GLASS_PX; y++)
        for (int x = 0; x < GLASS_PX; x++) {
            const float *g = img_px(&img, x, y);
            if (g[3] < 0.5f) continue;
            double d[3], c[3], e = 0;
            pixel_ray(inv, eye, x, y, d);
            colour_of(d, c);
            for (int k = 0; k < 3; k++) e = fmax(e, fabs(g[k] - c[k]));
            on++, bent += e > 0.03;
        }
    cr_assert(on > 3000, "test setup: the sphere covers %d pixels", on);
    cr_assert(bent > on / 2,
              "at index 1.5 only %d of the sphere's %d pixels show something else than what lies straight behind "
              "them: the glass must bend the rays that cross it (shade_single(): the refracted direction)",
              bent, on);
    img_free(&img);
}

Test(render, single_interface_matches_snell) {
    static const char *const sets[] = {SPHERE_SETS("1.5", "off", "single"), NULL};
    int mode = MODE_OFF;
    check_sphere("one interface, n = 1.5, Fresnel off", sets, CUBE_DIRECTION, NULL, 1.5, expect_single, &mode, 0.02,
                 "render__single",
                 "shade_single() looks the refracted direction up (the colour is t * 0.5 + 0.5 in this test's "
                 "cube): cross_surface() at the front, entering");
}

Test(render, fresnel_mix_matches) {
    static const char *const exact[] = {SPHERE_SETS("1.5", "exact", "single"), NULL};
    static const char *const schlick[] = {SPHERE_SETS("2.4", "schlick", "single"), NULL};
    prefetch_spheres((const char *const *const[]){exact, schlick}, (const int[]){CUBE_DIRECTION, CUBE_DIRECTION},
                     (const float *const[]){NULL, NULL}, 2);
    int mode = MODE_EXACT;
    const char *hint = "shade_single(): R times the reflected look-up plus T times the refracted one";
    check_sphere("one interface, n = 1.5, exact Fresnel", exact, CUBE_DIRECTION, NULL, 1.5, expect_single, &mode, 0.02,
                 "render__fresnel_exact", hint);
    mode = MODE_SCHLICK;
    check_sphere("one interface, n = 2.4, Schlick", schlick, CUBE_DIRECTION, NULL, 2.4, expect_single, &mode, 0.02,
                 "render__fresnel_schlick", hint);
}

Test(render, two_interfaces_match_the_trace) {
    static const char *const sets[] = {SPHERE_SETS("1.5", "off", "two"), NULL};
    static const char *const dense[] = {SPHERE_SETS("2.0", "off", "two"), NULL};
    static const char *const exact[] = {SPHERE_SETS("2.4", "exact", "two"), NULL};
    const char *hint = "shade_two(): refract in at the front, back_surface() along the refracted ray, refract out "
                       "there (leaving: the back's outward normal, the index inside over the one outside) and look "
                       "that direction up";
    prefetch_spheres((const char *const *const[]){sets, dense, exact},
                     (const int[]){CUBE_DIRECTION, CUBE_DIRECTION, CUBE_DIRECTION},
                     (const float *const[]){NULL, NULL, NULL}, 3);
    int mode = MODE_OFF;
    check_sphere("two interfaces, n = 1.5, Fresnel off", sets, CUBE_DIRECTION, NULL, 1.5, expect_two, &mode, 0.03,
                 "render__two", hint);
    check_sphere("two interfaces, n = 2.0, Fresnel off", dense, CUBE_DIRECTION, NULL, 2.0, expect_two, &mode, 0.03,
                 "render__two_dense", hint);
    mode = MODE_EXACT;
    check_sphere("two interfaces, n = 2.4, exact Fresnel", exact, CUBE_DIRECTION, NULL, 2.4, expect_two, &mode, 0.03,
                 "render__two_fresnel",
                 "shade_two() with Fresnel: R1 times the front's reflection plus T1 times what comes through the "
                 "inside, where the back splits it again: R2 times its (internal) reflection, looked up as if it "
                 "left, plus T2 times what leaves");
}

Test(render, dispersion_refracts_each_channel) {
    static const char *const single[] = {SPHERE_SETS("1.5", "off", "single"), NULL};
    static const char *const two[] = {SPHERE_SETS("1.5", "off", "two"), NULL};
    dispersed_t u = {{1.35f, 1.5f, 1.75f}, false};
    prefetch_spheres((const char *const *const[]){single, two}, (const int[]){CUBE_DIRECTION, CUBE_DIRECTION},
                     (const float *const[]){u.iors, u.iors}, 2);
    const char *hint = "shade_dispersed(): each channel k shaded with its own index ior_rgb[k], by one interface or "
                       "two as `two` says, and only channel k of that shading kept";
    check_sphere("one interface, dispersion with the indices (1.35, 1.5, 1.75)", single, CUBE_DIRECTION, u.iors, 1.5,
                 expect_dispersed, &u, 0.02, "render__dispersion", hint);
    u.two = true;
    check_sphere("two interfaces, dispersion with the indices (1.35, 1.5, 1.75)", two, CUBE_DIRECTION, u.iors, 1.5,
                 expect_dispersed, &u, 0.03, "render__dispersion_two", hint);
}

Test(absorption, tinted_glass_follows_beer_lambert) {
    static const char *const off[] = {"object=sphere",  "yaw=0",       "material=custom", "ior=1.5", "dispersion=0",
                                      "absorption=1.5", "fresnel=off", "interfaces=two",  NULL};
    static const char *const exact[] = {"object=sphere",  "yaw=0",         "material=custom", "ior=2.4", "dispersion=0",
                                        "absorption=1.5", "fresnel=exact", "interfaces=two",  NULL};
    absorbed_t u = {{1.5f, 0.35f * 1.5f, 0.12f * 1.5f}, MODE_OFF}; /* lab.c's tint */
    prefetch_spheres((const char *const *const[]){off, exact}, (const int[]){CUBE_WHITE, CUBE_WHITE},
                     (const float *const[]){NULL, NULL}, 2);
    const char *hint = "shade_two() (going further): what crosses the inside is multiplied by exp(-sigma d), d the "
                       "distance from the front point to the exit point; what the front reflects never entered";
    check_sphere("tinted glass (absorption 1.5), two interfaces, a white surroundings", off, CUBE_WHITE, NULL, 1.5,
                 expect_absorbed, &u, 0.02, "absorption__sphere", hint);
    u.mode = MODE_EXACT;
    check_sphere("tinted glass (absorption 1.5, n = 2.4, exact Fresnel), a white surroundings", exact, CUBE_WHITE, NULL,
                 2.4, expect_absorbed, &u, 0.02, "absorption__sphere_fresnel", hint);
}

/* ---- total internal reflection ------------------------------------------------------------ */

/* Compares the TIR output's channel `channel` with the analytic mask
 * (want: 1, 0, or -1 where no expectation is made). */
static void check_tir(const char *what, const img_t *img, const signed char *want, int channel, const char *report,
                      const char *hint) {
    int counted = 0, wrong = 0, tir = 0;
    img_t expected = {0}, actual = {0};
    cr_assert(img_alloc(&expected, GLASS_PX, GLASS_PX, 3) && img_alloc(&actual, GLASS_PX, GLASS_PX, 3));
    for (int i = 0; i < GLASS_PX * GLASS_PX; i++) {
        float g = img->data[4 * i + channel];
        expected.data[3 * i] = want[i] < 0 ? 0.3f : (float)want[i];
        actual.data[3 * i] = g;
        if (want[i] < 0) continue;
        counted++, tir += want[i];
        if ((g > 0.5f) != (want[i] == 1)) wrong++;
    }
    cr_assert(counted > 2000 && tir > counted / 10 && tir < counted * 9 / 10,
              "test setup: %d pixels counted, %d of them with total internal reflection", counted, tir);
    if (wrong > counted / 50) {
        report_image(report, "expected", &expected);
        report_image(report, "actual", &actual);
        cr_assert_fail("%s: %d of %d pixels (%.1f%%; at most 2%% may) disagree with the analytic region of total "
                       "internal reflection (%d pixels). %s. Compare %s with %s",
                       what, wrong, counted, 100.0 * wrong / counted, tir, hint, report_path(report, "expected"),
                       report_path(report, "actual"));
    }
    img_free(&expected), img_free(&actual);
}

/* The prism's five planes in world space (outward normal, offset: n . x <= offset inside). */
static int prism_planes(double planes[5][4]) {
    const double cx = lab10_glass_centre[0], cy = lab10_glass_centre[1], cz = lab10_glass_centre[2];
    const double x0 = lab10_prism_corner[0] + cx, z0 = lab10_prism_corner[1] + cz, l = LAB10_PRISM_LEG;
    const double s = 0.70710678118654752;
    double p[5][4] = {{0, 0, 1, z0},                     /* the front leg, facing +z */
                      {-1, 0, 0, -x0},                   /* the other leg, facing -x */
                      {s, 0, -s, s * (x0 + l) - s * z0}, /* the hypotenuse, through (x0 + l, z0) */
                      {0, 1, 0, cy + LAB10_PRISM_HALF},
                      {0, -1, 0, -(cy - LAB10_PRISM_HALF)}};
    memcpy(planes, p, sizeof p);
    return 5;
}

/* Where the ray o + t d crosses the convex prism: t and plane of entry
 * (entering) or of exit; the distance from the crossing to the next plane
 * (how far from an edge). False when it misses. */
static bool prism_crossing(const double planes[5][4], const double o[3], const double d[3], bool entering, double *t,
                           int *plane, double *edge) {
    double lo = entering ? -INFINITY : 0, hi = INFINITY;
    int in = -1, out = -1;
    for (int k = 0; k < 5; k++) {
        double dn = dot3(planes[k], d), s = (planes[k][3] - dot3(planes[k], o)) / dn;
        if (fabs(dn) < 1e-12) continue;
        if (dn < 0 && s > lo) lo = s, in = k;
        if (dn > 0 && s < hi) hi = s, out = k;
    }
    if (entering ? (in < 0 || lo >= hi || lo <= 0) : out < 0) return false;
    *t = entering ? lo : hi, *plane = entering ? in : out;
    double x[3];
    for (int k = 0; k < 3; k++) x[k] = o[k] + *t * d[k];
    *edge = INFINITY;
    for (int k = 0; k < 5; k++)
        if (k != *plane) *edge = fmin(*edge, planes[k][3] - dot3(planes[k], x));
    return true;
}

Test(tir, prism_back_face) {
    static const char *const sets[] = {"object=prism", "yaw=0",       "material=custom", "ior=1.5",
                                       "dispersion=0", "fresnel=off", "interfaces=two",  NULL};
    vec3 eye = {0.3f, 0.95f, 2.4f};
    mat4 vp, inv;
    look_at(eye, lab10_glass_centre, 36.0f, vp);
    glm_mat4_inv(vp, inv);
    img_t img = {0}, colour = {0};
    glass_request_t both[2] = {{.sets = sets, .output = OUT_TIR, .cube = CUBE_DIRECTION},
                               {.sets = sets, .output = OUT_RADIANCE, .cube = CUBE_DIRECTION}};
    for (int k = 0; k < 2; k++) glm_mat4_copy(vp, both[k].view_proj), glm_vec3_copy(eye, both[k].eye);
    prefetch_glass(both, 2);
    render_glass(sets, vp, eye, OUT_TIR, CUBE_DIRECTION, NULL, &img);
    render_glass(sets, vp, eye, OUT_RADIANCE, CUBE_DIRECTION, NULL, &colour);
    double planes[5][4], e[3] = {eye[0], eye[1], eye[2]};
    prism_planes(planes);
    static signed char want[GLASS_PX * GLASS_PX];
    static double leaves[GLASS_PX * GLASS_PX][3];
    for (int y = 0; y < GLASS_PX; y++)
        for (int x = 0; x < GLASS_PX; x++) {
            double d[3], t, edge, p1[3], t1[3];
            int plane, i = y * GLASS_PX + x;
            want[i] = -1;
            pixel_ray(inv, eye, x, y, d);
            if (!prism_crossing(planes, e, d, true, &t, &plane, &edge) || plane != 0 || edge < 0.02) continue;
            for (int k = 0; k < 3; k++) p1[k] = e[k] + t * d[k];
            if (!ref_refract(d, planes[0], 1 / 1.5, t1)) continue;
            if (!prism_crossing(planes, p1, t1, false, &t, &plane, &edge) || edge < 0.03) continue;
            double axis[3];
            cross3(t1, planes[plane], axis);
            double beyond = 1.5 * norm3(axis);
            if (fabs(beyond - 1) < 0.01) continue; /* at the critical angle */
            want[i] = beyond > 1 ? 1 : 0;
            ref_crossing_t back;
            ref_cross(t1, planes[plane], 1.5, MODE_OFF, &back);
            memcpy(leaves[i], back.tir ? back.reflected : back.refracted, sizeof leaves[i]);
        }
    check_tir("the 45-degree prism (n = 1.5) seen through its front face, two interfaces", &img, want, 1, "tir__prism",
              "the ray enters the front face and meets the hypotenuse at about 45 degrees, past the critical angle "
              "of 41.8 degrees where it is steeper: cross_surface() at the back surface, leaving, with the index "
              "inside over the one outside");
    /* What the prism shows there (Fresnel off): the totally reflected ray,
     * looked up as if it left, or the one that leaves. */
    int counted = 0, wrong = 0;
    for (int i = 0; i < GLASS_PX * GLASS_PX; i++) {
        if (want[i] < 0) continue;
        double c[3], err = 0;
        colour_of(leaves[i], c);
        for (int k = 0; k < 3; k++) err = fmax(err, fabs(colour.data[4 * i + k] - c[k]));
        counted++, wrong += !(err < 0.03);
    }
    cr_expect(wrong <= counted / 50,
              "the prism's colours (Fresnel off): %d of %d pixels (more than 2%%) do not show the direction the ray "
              "finally takes, the one that leaves through the back or, where the back reflects totally, the "
              "reflected one (shade_two(): all reflection at total internal reflection)",
              wrong, counted);
    img_free(&img), img_free(&colour);
}

Test(tir, snells_window) {
    static const char *const sets[] = {"object=water",  "material=water",    "dispersion=0",
                                       "fresnel=exact", "interfaces=single", NULL};
    vec3 eye = {0.2f, 0.55f, 0.3f}, target = {0.0f, 1.2f, -0.7f};
    mat4 vp, inv;
    look_at(eye, target, 80.0f, vp);
    glm_mat4_inv(vp, inv);
    img_t img = {0};
    render_glass(sets, vp, eye, OUT_TIR, CUBE_DIRECTION, NULL, &img);
    static signed char want[GLASS_PX * GLASS_PX];
    const double n = 1.333;
    for (int y = 0; y < GLASS_PX; y++)
        for (int x = 0; x < GLASS_PX; x++) {
            double d[3];
            int i = y * GLASS_PX + x;
            want[i] = -1;
            pixel_ray(inv, eye, x, y, d);
            if (!(d[1] > 0)) continue;
            double t = (LAB10_WATER_Y - eye[1]) / d[1], hx = eye[0] + t * d[0], hz = eye[2] + t * d[2];
            if (fabs(hx) > 6.9 || fabs(hz) > 6.9) continue;
            double beyond = n * sqrt(1 - d[1] * d[1]);
            if (fabs(beyond - 1) < 0.01) continue;
            want[i] = beyond > 1 ? 1 : 0;
        }
    check_tir("under water looking up (n = 1.333, one interface)", &img, want, 0, "tir__snells_window",
              "from below the surface the ray leaves the water (n . i > 0): outside the cone of half-angle "
              "asin(1 / n) = 48.6 degrees about the vertical it is totally reflected (Snell's window)");
    img_free(&img);
}
