/* Lab 08 — environment maps: the solution, every function written out.
 * This file is also the kit's own copy of the mappings, which the labs
 * after this one link: the build compiles it a second time, with the
 * functions renamed to env_ (env.h), into the library shadelab_env
 * (common/CMakeLists.txt). */
#include "student.h"

#include <math.h>

#include "shadelab/env.h"

static const float PI = 3.14159265358979f;

void dir_to_latlong(const vec3 d, vec2 uv) {
    float len = sqrtf(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    float y = fmaxf(-1.0f, fminf(1.0f, d[1] / len));
    uv[0] = 0.5f + atan2f(d[0], -d[2]) / (2.0f * PI);
    uv[1] = acosf(y) / PI;
}

void latlong_to_dir(const vec2 uv, vec3 d) {
    float phi = 2.0f * PI * (uv[0] - 0.5f), theta = PI * uv[1];
    d[0] = sinf(theta) * sinf(phi);
    d[1] = cosf(theta);
    d[2] = -sinf(theta) * cosf(phi);
}

void dir_to_ball(const vec3 d, vec2 uv) {
    vec3 n = {d[0], d[1], d[2]};
    glm_vec3_normalize(n);
    n[2] += 1.0f;
    glm_vec3_normalize(n);
    uv[0] = 0.5f + 0.5f * n[0];
    uv[1] = 0.5f - 0.5f * n[1];
}

bool ball_to_dir(const vec2 uv, vec3 d) {
    float x = 2.0f * uv[0] - 1.0f, y = 1.0f - 2.0f * uv[1], r2 = x * x + y * y;
    if (r2 > 1.0f) return false;
    float nz = sqrtf(1.0f - r2);
    d[0] = 2.0f * nz * x;
    d[1] = 2.0f * nz * y;
    d[2] = 2.0f * nz * nz - 1.0f;
    return true;
}

int cube_face(const vec3 d, vec2 st) {
    float ax = fabsf(d[0]), ay = fabsf(d[1]), az = fabsf(d[2]), sc, tc, ma;
    int face;
    if (ax >= ay && ax >= az) {
        face = d[0] >= 0 ? 0 : 1;
        ma = ax;
        sc = d[0] >= 0 ? -d[2] : d[2];
        tc = -d[1];
    } else if (ay >= az) {
        face = d[1] >= 0 ? 2 : 3;
        ma = ay;
        sc = d[0];
        tc = d[1] >= 0 ? d[2] : -d[2];
    } else {
        face = d[2] >= 0 ? 4 : 5;
        ma = az;
        sc = d[2] >= 0 ? d[0] : -d[0];
        tc = -d[1];
    }
    st[0] = 0.5f * (sc / ma + 1.0f);
    st[1] = 0.5f * (tc / ma + 1.0f);
    return face;
}

void cube_dir(int face, const vec2 st, vec3 d) {
    float a = 2.0f * st[0] - 1.0f, b = 2.0f * st[1] - 1.0f;
    switch (face) {
    case 0: d[0] = 1.0f, d[1] = -b, d[2] = -a; break;
    case 1: d[0] = -1.0f, d[1] = -b, d[2] = a; break;
    case 2: d[0] = a, d[1] = 1.0f, d[2] = b; break;
    case 3: d[0] = a, d[1] = -1.0f, d[2] = -b; break;
    case 4: d[0] = a, d[1] = -b, d[2] = 1.0f; break;
    default: d[0] = -a, d[1] = -b, d[2] = -1.0f; break;
    }
    glm_vec3_normalize(d);
}

void latlong_to_cube(const img_t *latlong, int size, img_t faces[6]) {
    for (int f = 0; f < 6; f++)
        for (int y = 0; y < size; y++)
            for (int x = 0; x < size; x++) {
                vec2 st = {((float)x + 0.5f) / (float)size, 1.0f - ((float)y + 0.5f) / (float)size}, uv;
                vec3 d;
                cube_dir(f, st, d);
                dir_to_latlong(d, uv);
                env_bilinear(latlong, uv[0] * (float)latlong->width, uv[1] * (float)latlong->height, 0, 0,
                             latlong->width, latlong->height, true, img_px(&faces[f], x, y));
            }
}

static double corner(double a, double b) { return atan2(a * b, sqrt(a * a + b * b + 1.0)); }

double cube_texel_solid_angle(int size, int x, int y) {
    double a0 = 2.0 * x / size - 1.0, a1 = 2.0 * (x + 1) / size - 1.0;
    double b0 = 2.0 * y / size - 1.0, b1 = 2.0 * (y + 1) / size - 1.0;
    return corner(a1, b1) - corner(a0, b1) - corner(a1, b0) + corner(a0, b0);
}
