// Lab 08 — environment maps: your GLSL, the same rules as student.c (see
// student.h and the README). Every shader of the lab that maps directions
// includes this file: the GPU conversion to a cube map (convert = gpu),
// the face-id, lat-long and mirror-ball views. (u, v) are image
// coordinates: u right, v down from the image's top row. Directions passed
// in may have any length but zero; directions returned are unit vectors.
// Given: ENV_PI, and Debevec's angular map (env_dir_to_angular,
// env_angular_to_dir in common/shaders/env_angular.glsl, included here:
// read it as a worked example, do not copy it in), with which lab 08 reads
// --env files in that layout.
#include "env_angular.glsl"

vec2 env_dir_to_latlong(vec3 d) {
    // TODO(lab): as dir_to_latlong() in student.c (atan(y, x) is GLSL's atan2).
    return vec2(0.5);
}

vec3 env_latlong_to_dir(vec2 uv) {
    // TODO(lab): as latlong_to_dir().
    return vec3(0.0, 0.0, -1.0);
}

vec2 env_dir_to_ball(vec3 d) {
    // TODO(lab): as dir_to_ball().
    return vec2(0.5);
}

// (0, 0, 0) outside the ball's disc.
vec3 env_ball_to_dir(vec2 uv) {
    // TODO(lab): as ball_to_dir().
    return vec3(0.0, 0.0, 1.0);
}

// The cube-map face (0..5: +X, -X, +Y, -Y, +Z, -Z) of d and (s, t) on it.
int env_cube_face(vec3 d, out vec2 st) {
    // TODO(lab): as cube_face().
    st = vec2(0.5);
    return 0;
}

vec3 env_cube_dir(int face, vec2 st) {
    // TODO(lab): as cube_dir().
    return vec3(1.0, 0.0, 0.0);
}
