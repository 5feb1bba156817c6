/* Lab 02 — going further: the receiver-plane depth bias
 * (receiver_plane_bias() in shaders/bias.glsl).
 *
 * On a plane the depth in the shadow map's space is an affine function of
 * (s, t), whatever the camera: its slope follows in closed form from the
 * plane and the light's matrix, so the bias the function must return is
 * known exactly at every pixel of a probe that draws the plane. Then the
 * lab's own render with method=receiver_plane must be free of acne against
 * the ray-cast truth, with its shadows still in place. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <criterion/criterion.h>

#include "cases.h"
#include "judge.h"
#include "oracle.h"
#include "world.h"

/* ---- the slope of known planes ---------------------------------------------------- */

typedef struct rp_setup_t {
    const char *what;
    vec3 normal;     /* the plane through `on` with this normal */
    vec3 on;         /* a point of the plane, where the camera looks */
    vec3 light_dir;  /* towards the light */
    vec3 light_up;   /* the light camera's up vector; 0: +y (a tilted one rolls the map's axes) */
    vec4 box;        /* orthographic: left, right, bottom, top; all 0: a perspective light */
    float light_fov; /* perspective light: vertical field of view, degrees */
    vec3 eye;        /* the camera */
    vec3 up;         /* its up vector (tilted ones roll the screen against the map) */
    float fov;       /* degrees */
    int resolution;  /* the map's, for u_texel */
    int edge_on;
} rp_setup_t;

static rp_case_t make_case(const rp_setup_t *u) {
    rp_case_t c = {0};
    vec3 n, l, light_eye, up = {0.0f, 1.0f, 0.0f};
    glm_vec3_normalize_to((float *)u->normal, n);
    glm_vec3_normalize_to((float *)u->light_dir, l);
    glm_vec3_copy(n, c.plane);
    c.plane[3] = glm_vec3_dot(n, (float *)u->on);
    /* The light looks at the plane's point from 12 units away. */
    glm_vec3_scale(l, 12.0f, light_eye);
    glm_vec3_add(light_eye, (float *)u->on, light_eye);
    if (glm_vec3_norm((float *)u->light_up) > 0.0f) glm_vec3_copy((float *)u->light_up, up);
    if (fabsf(glm_vec3_dot(l, up)) > 0.99f * glm_vec3_norm(up)) glm_vec3_copy((vec3){0.0f, 0.0f, 1.0f}, up);
    mat4 lview, lproj, cview, cproj, vp;
    glm_lookat(light_eye, (float *)u->on, up, lview);
    if (u->box[0] != 0.0f || u->box[1] != 0.0f)
        glm_ortho(u->box[0], u->box[1], u->box[2], u->box[3], 1.0f, 25.0f, lproj);
    else
        glm_perspective(glm_rad(u->light_fov), 1.0f, 2.0f, 30.0f, lproj);
    glm_mat4_mul(lproj, lview, c.light_view_proj);
    glm_lookat((float *)u->eye, (float *)u->on, (float *)u->up, cview);
    glm_perspective(glm_rad(u->fov), 1.0f, 0.1f, 100.0f, cproj);
    glm_mat4_mul(cproj, cview, vp);
    glm_mat4_inv(vp, c.inv_view_proj);
    c.texel = 1.0f / (float)u->resolution;
    c.edge_on = u->edge_on;
    return c;
}

/* The plane in the shadow coordinate's space, q = 0.5 * ndc + 0.5: with
 * the world plane as the covector (n, -w), its clip-space covector is
 * L^-T (n, -w) (a projective map keeps planes planes, an orthographic or a
 * perspective light alike), and (A, B, C, D) . (2q - 1, 1) = 0 gives the
 * normal (A, B, C) in q. So dd/ds = -A / C and dd/dt = -B / C. */
static void plane_in_map(const rp_case_t *c, double abcd[4]) {
    mat4 inv;
    glm_mat4_inv((vec4 *)c->light_view_proj, inv);
    double pi[4] = {c->plane[0], c->plane[1], c->plane[2], -(double)c->plane[3]};
    for (int j = 0; j < 4; j++) {
        abcd[j] = 0.0;
        for (int i = 0; i < 4; i++) abcd[j] += (double)inv[j][i] * pi[i]; /* cglm: inv[column][row] */
    }
}

Test(receiver, slope_of_known_planes, .timeout = 30) {
    const rp_setup_t setups[] = {
        {.what = "the ground under a light 15° high, seen from the side",
         .normal = {0, 1, 0},
         .on = {0.5f, 0, -0.3f},
         .light_dir = {-0.47f, 0.26f, -0.84f},
         .box = {-6, 6, -5, 5},
         .eye = {3, 2.5f, 2},
         .up = {0, 1, 0},
         .fov = 20,
         .resolution = 1024},
        {.what = "the ground under a light 51° high with its map turned, the camera rolled",
         .normal = {0, 1, 0},
         .on = {0, 0, 0},
         .light_dir = {0.6f, 0.84f, 0.3f},
         .light_up = {0.7f, 1, 0.2f},
         .box = {-3, 7, -2, 4},
         .eye = {-2, 4, 3},
         .up = {0.5f, 1, 0.2f},
         .fov = 25,
         .resolution = 2048},
        {.what = "a tilted plane (0.3, 0.8, -0.5), off-centre light box",
         .normal = {0.3f, 0.8f, -0.5f},
         .on = {1, 0.5f, 0},
         .light_dir = {-0.2f, 0.7f, -0.68f},
         .box = {-2, 9, -7, 3},
         .eye = {2, 4, -3},
         .up = {0, 1, 0},
         .fov = 22,
         .resolution = 1024},
        {.what = "a wall x = 1 lit at 70° from its normal",
         .normal = {1, 0, 0},
         .on = {1, 1, 0},
         .light_dir = {0.34f, 0.2f, 0.92f},
         .box = {-5, 5, -5, 5},
         .eye = {4, 1.5f, 1.5f},
         .up = {0, 1, 0.3f},
         .fov = 30,
         .resolution = 512},
        {.what = "a tilted plane (-0.4, 0.6, 0.7) under a perspective (spot) light",
         .normal = {-0.4f, 0.6f, 0.7f},
         .on = {0, 1, 0},
         .light_dir = {0.1f, 0.9f, 0.4f},
         .light_fov = 50,
         .eye = {-1, 3, 3},
         .up = {0.3f, 1, 0},
         .fov = 20,
         .resolution = 1024},
        {.what = "the ground seen edge-on (its image a line: no area in the map)",
         .normal = {0, 1, 0},
         .on = {0, 0, 0},
         .light_dir = {0.6f, 0.84f, 0.3f},
         .box = {-3, 7, -2, 4},
         .eye = {-2, 4, 3},
         .up = {0, 1, 0},
         .fov = 25,
         .resolution = 1024,
         .edge_on = 1},
    };
    const int n = (int)(sizeof setups / sizeof setups[0]);
    rp_case_t cases[16];
    for (int i = 0; i < n; i++) cases[i] = make_case(&setups[i]);
    wire_t in = {0}, out = {0};
    wire_add(&in, "cases", WIRE_BYTES, cases, sizeof(rp_case_t) * (size_t)n);
    judge_produce("receiver_plane", &in, &out);
    const float(*res)[4];
    int count;
    judge_get_array(&out, "results", sizeof(float[4]), &res, &count);
    cr_assert_eq(count, n * RP_SIZE * RP_SIZE, "receiver_plane: %d results, expected %d", count, n * RP_SIZE * RP_SIZE);
    for (int i = 0; i < n; i++) {
        const rp_case_t *c = &cases[i];
        double q[4];
        plane_in_map(c, q);
        double dds = -q[0] / q[2], ddt = -q[1] / q[2];
        double want = setups[i].edge_on ? 0.0 : (fabs(dds) + fabs(ddt)) * (double)c->texel;
        int bad = 0;
        for (int k = 0; k < RP_SIZE * RP_SIZE && !bad; k++) {
            const float *r = res[i * RP_SIZE * RP_SIZE + k];
            /* The probe's point must be on the plane, or the test is wrong. */
            double on = q[0] * (2.0 * r[0] - 1.0) + q[1] * (2.0 * r[1] - 1.0) + q[2] * (2.0 * r[2] - 1.0) + q[3];
            cr_assert(fabs(on) < 1e-3 * (fabs(q[0]) + fabs(q[1]) + fabs(q[2])),
                      "test setup: the probe's point (%g, %g, %g) is not on %s", r[0], r[1], r[2], setups[i].what);
            double got = r[3];
            bool ok = isfinite(got) && (setups[i].edge_on ? got == 0.0 : fabs(got - want) <= 0.01 * want + 1e-9);
            if (!ok) bad = 1;
            if (setups[i].edge_on)
                cr_expect(ok,
                          "receiver_plane_bias() on %s = %g at pixel %d of %dx%d, expected 0: where the pixel's "
                          "steps dFdx(s), dFdy(s) span no area of the map (determinant 0) the slope is unknown, "
                          "and the result must be 0, not inf or NaN",
                          setups[i].what, got, k, RP_SIZE, RP_SIZE);
            else
                cr_expect(ok,
                          "receiver_plane_bias() on %s (map of %d texels) = %.6g at pixel %d of %dx%d, expected "
                          "(|dd/ds| + |dd/dt|) * u_texel = (|%.5g| + |%.5g|) / %d = %.6g (within 1%%): the depth "
                          "slope of the plane in the map's (s, t), from both screen steps",
                          setups[i].what, setups[i].resolution, got, k, RP_SIZE, RP_SIZE, dds, ddt,
                          setups[i].resolution, want);
        }
    }
    wire_free(&in);
    wire_free(&out);
}

/* ---- the lab's render: no acne, shadows kept ------------------------------------------ */

#define W        480
#define H        270
#define BAND     2
#define MAX_ACNE 0.005 /* of lit, light-facing pixels */

/* Seen by the contact camera, where the receivers are the ground, the thin
 * casters and the crate, and much of what is in shadow is in view. */
static void check_no_acne(float elevation) {
    char el[64];
    snprintf(el, sizeof el, "light_elevation=%g", elevation);
    const char *sets[] = {"method=receiver_plane", el, "shadow_map_size=1024", NULL};
    app_t *app = judge_open(W, H, "contact", sets);
    img_t mask = {0}, depth = {0}, truth = {0}, facing = {0}, band = {0};
    judge_render(app, "shadow_mask", &mask, NULL, NULL);
    judge_depth(app, &depth);
    light_t light;
    lab02_light(app_params(app), &light);
    oracle_light_t ol = {.directional = true};
    glm_vec3_copy(light.direction, ol.dir_or_pos);
    cr_assert(oracle_shadow_mask(app, &depth, ol, &truth));
    cr_assert(oracle_facing_mask(app, &depth, ol, &facing));
    oracle_edge_band(&truth, BAND, &band);
    long lit = 0, acne = 0, shadowed = 0, found = 0;
    for (int i = 0; i < W * H; i++) {
        if (truth.data[i] < 0.0f || facing.data[i] < 0.5f || band.data[i] > 0.0f) continue;
        bool lit_here = mask.data[4 * i] > 0.5f;
        if (truth.data[i] > 0.5f)
            lit++, acne += !lit_here;
        else
            shadowed++, found += !lit_here;
    }
    double fraction = lit ? (double)acne / (double)lit : 1.0;
    double kept = shadowed ? (double)found / (double)shadowed : 0.0;
    char name[96];
    snprintf(name, sizeof name, "receiver__removes_acne_%gdeg", elevation);
    if (fraction > MAX_ACNE || kept < ORACLE_SHADOWS_FOUND) oracle_compare_mask(&truth, &band, &mask, 2.0, name);
    cr_expect(lit > W * H / 8 && shadowed > W * H / 100, "test setup: too few pixels to judge (%ld lit, %ld shadowed)",
              lit, shadowed);
    cr_expect(fraction <= MAX_ACNE,
              "method=receiver_plane, light at %g°, 1024 map, camera 'contact': %.2f%% of the lit surfaces facing "
              "the light are shadowed (acne; at most %.1f%% allowed). See %s (red). receiver_plane_bias() in "
              "shaders/bias.glsl must cover the depth change across a whole texel, on every surface",
              elevation, 100.0 * fraction, 100.0 * MAX_ACNE, report_path(name, "difference"));
    cr_expect(kept >= ORACLE_SHADOWS_FOUND,
              "method=receiver_plane, light at %g°, 1024 map, camera 'contact': only %.1f%% of the truly shadowed "
              "surfaces facing the light are in shadow (at least %.0f%% expected). See %s. receiver_plane_bias() in "
              "shaders/bias.glsl is far too large: one texel's depth change, in the map's units",
              elevation, 100.0 * kept, 100.0 * ORACLE_SHADOWS_FOUND, report_path(name, "difference"));
    img_free(&mask), img_free(&depth), img_free(&truth), img_free(&facing), img_free(&band);
    app_close(app);
}

Test(receiver, removes_acne, .timeout = 90) {
    check_no_acne(8.0f);
    check_no_acne(45.0f);
}
