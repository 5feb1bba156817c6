// Lab 09 — Reflection mapping: your GLSL. README: "What you implement".
// All vectors are in world space. mirror.vert and mirror.frag (the kit's)
// call these functions; the graded tests call each of them directly too.

// The unit world-space normal of an object-space normal n, through the
// normal matrix that normal_matrix() in student.c computes.
vec3 world_normal(mat3 normal_matrix, vec3 n) {
    // TODO(lab): the normal matrix, and the length of the result.
    return normalize(n);
}

// The unit view vector v at world point p: from the surface towards the eye.
vec3 view_vector(vec3 eye, vec3 p) {
    // TODO(lab): which way does v point?
    return vec3(0.0, 0.0, 1.0);
}

// The mirror direction r of the unit view vector v about the unit normal n,
// written out from the law of reflection (README, The law of reflection),
// unit length. When n and v are more than 90 degrees apart (n . v < 0),
// follow the README's rule for normals that face away from the eye.
vec3 mirror_direction(vec3 v, vec3 n) {
    // TODO(lab): the formula. For now the mirror is glass: the ray goes on.
    return -v;
}

// The same direction, by GLSL's built-in reflect() (mind what its first
// argument is), with the same rule for n . v < 0.
vec3 mirror_direction_builtin(vec3 v, vec3 n) {
    // TODO(lab): reflect().
    return -v;
}

// Box projection (parallax correction): the ray from p (inside the box
// [box_min, box_max]) along r leaves the box somewhere; return the direction
// from `probe` (where the cube map was captured) to that point. Any length;
// the components of r may be zero.
vec3 box_project(vec3 p, vec3 r, vec3 box_min, vec3 box_max, vec3 probe) {
    // TODO(lab): where does the ray leave the box? (README, Box projection.)
    return r;
}

// Going further: the same for a box turned by `axes` (its columns are the
// box's x, y and z axes in world space), centred at `centre`, extending
// +-half_size along its axes.
vec3 box_project_oriented(vec3 p, vec3 r, mat3 axes, vec3 centre, vec3 half_size, vec3 probe) {
    // TODO(lab, going further): in the box's own frame it is box_project().
    return r;
}
