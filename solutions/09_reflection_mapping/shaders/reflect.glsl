// Lab 09 — Reflection mapping: the reference solution's GLSL.

vec3 world_normal(mat3 normal_matrix, vec3 n) { return normalize(normal_matrix * n); }

vec3 view_vector(vec3 eye, vec3 p) { return normalize(eye - p); }

// A normal facing away from the eye (n . v < 0) would send r into the
// surface: take v's part along the surface instead, the grazing limit.
vec3 facing_view(vec3 v, vec3 n) {
    float nv = dot(n, v);
    return nv < 0.0 ? normalize(v - nv * n) : v;
}

vec3 mirror_direction(vec3 v, vec3 n) {
    v = facing_view(v, n);
    return normalize(2.0 * dot(n, v) * n - v);
}

vec3 mirror_direction_builtin(vec3 v, vec3 n) {
    // reflect(I, N) = I - 2 (N . I) N takes the incident direction I = -v.
    return normalize(reflect(-facing_view(v, n), n));
}

// The ray leaves the box at the nearest of the three far slab planes: for
// each axis, the larger of the two plane distances (a zero component gives
// an infinite one, which never wins the min).
float box_exit(vec3 p, vec3 r, vec3 lo, vec3 hi) {
    vec3 inv = 1.0 / mix(r, vec3(1e-30), equal(r, vec3(0.0)));
    vec3 far_t = max((lo - p) * inv, (hi - p) * inv);
    return min(far_t.x, min(far_t.y, far_t.z));
}

vec3 box_project(vec3 p, vec3 r, vec3 box_min, vec3 box_max, vec3 probe) {
    return p + box_exit(p, r, box_min, box_max) * r - probe;
}

vec3 box_project_oriented(vec3 p, vec3 r, mat3 axes, vec3 centre, vec3 half_size, vec3 probe) {
    // axes is a rotation: its transpose takes world vectors into the box.
    mat3 to_box = transpose(axes);
    float t = box_exit(to_box * (p - centre), to_box * r, -half_size, half_size);
    return p + t * r - probe;
}
