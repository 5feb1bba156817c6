// Lab 08 — environment maps: the solution's GLSL half, the same rules as
// student.c. It is also the kit's own copy, which every shader of the labs
// after this one reaches by including env_map.glsl (the build puts a copy
// on their search path, common/shaders/env_map.glsl). (u, v) are image
// coordinates: u right, v down from the image's top row.
#include "env_angular.glsl"

vec2 env_dir_to_latlong(vec3 d) {
    d = dot(d, d) > 0.0 ? normalize(d) : vec3(0.0, 1.0, 0.0);
    return vec2(0.5 + atan(d.x, -d.z) / (2.0 * ENV_PI), acos(clamp(d.y, -1.0, 1.0)) / ENV_PI);
}

vec3 env_latlong_to_dir(vec2 uv) {
    float phi = 2.0 * ENV_PI * (uv.x - 0.5), theta = ENV_PI * uv.y;
    return vec3(sin(theta) * sin(phi), cos(theta), -sin(theta) * cos(phi));
}

vec2 env_dir_to_ball(vec3 d) {
    vec3 n = (dot(d, d) > 0.0 ? normalize(d) : vec3(0.0, 0.0, 1.0)) + vec3(0.0, 0.0, 1.0);
    n = dot(n, n) < 1e-12 ? vec3(1.0, 0.0, 0.0) : normalize(n);
    return vec2(0.5 + 0.5 * n.x, 0.5 - 0.5 * n.y);
}

// (0, 0, 0) outside the ball.
vec3 env_ball_to_dir(vec2 uv) {
    vec2 p = vec2(2.0 * uv.x - 1.0, 1.0 - 2.0 * uv.y);
    float r2 = dot(p, p);
    if (r2 > 1.0) return vec3(0.0);
    float nz = sqrt(1.0 - r2);
    return vec3(2.0 * nz * p, 2.0 * nz * nz - 1.0);
}

// The cube-map face (0..5: +X, -X, +Y, -Y, +Z, -Z) and (s, t) of d, by the
// OpenGL spec's table; ties go to x, then y.
int env_cube_face(vec3 d, out vec2 st) {
    vec3 a = abs(d);
    int face;
    float sc, tc, ma;
    if (a.x >= a.y && a.x >= a.z) {
        face = d.x >= 0.0 ? 0 : 1;
        ma = a.x;
        sc = d.x >= 0.0 ? -d.z : d.z;
        tc = -d.y;
    } else if (a.y >= a.z) {
        face = d.y >= 0.0 ? 2 : 3;
        ma = a.y;
        sc = d.x;
        tc = d.y >= 0.0 ? d.z : -d.z;
    } else {
        face = d.z >= 0.0 ? 4 : 5;
        ma = a.z;
        sc = d.z >= 0.0 ? d.x : -d.x;
        tc = -d.y;
    }
    st = ma > 0.0 ? 0.5 * (vec2(sc, tc) / ma + 1.0) : vec2(0.5);
    return ma > 0.0 ? face : 0;
}

vec3 env_cube_dir(int face, vec2 st) {
    vec2 p = 2.0 * st - 1.0;
    vec3 d;
    if (face == 0) d = vec3(1.0, -p.y, -p.x);
    else if (face == 1) d = vec3(-1.0, -p.y, p.x);
    else if (face == 2) d = vec3(p.x, 1.0, p.y);
    else if (face == 3) d = vec3(p.x, -1.0, -p.y);
    else if (face == 4) d = vec3(p.x, -p.y, 1.0);
    else d = vec3(-p.x, -p.y, -1.0);
    return normalize(d);
}
