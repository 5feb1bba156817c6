// Colour maps shared by the debug views (match dbg_cmap() in common/src/dbg.c).

// Heat: black -> purple -> red -> orange -> pale yellow, increasing in
// lightness so that it also reads in grey.
vec3 cmap_heat(float t) {
    t = clamp(t, 0.0, 1.0) * 4.0;
    vec3 c0 = vec3(0.000, 0.000, 0.016), c1 = vec3(0.341, 0.063, 0.431);
    vec3 c2 = vec3(0.737, 0.216, 0.329), c3 = vec3(0.976, 0.557, 0.035);
    vec3 c4 = vec3(0.988, 1.000, 0.643);
    if (t < 1.0) return mix(c0, c1, t);
    if (t < 2.0) return mix(c1, c2, t - 1.0);
    if (t < 3.0) return mix(c2, c3, t - 2.0);
    return mix(c3, c4, t - 3.0);
}

// Diverging: blue (low) -> light grey (middle) -> red (high).
vec3 cmap_diverging(float t) {
    t = clamp(t, 0.0, 1.0);
    vec3 lo = vec3(0.231, 0.298, 0.753), mid = vec3(0.867, 0.867, 0.867), hi = vec3(0.706, 0.016, 0.149);
    return t < 0.5 ? mix(lo, mid, t * 2.0) : mix(mid, hi, t * 2.0 - 1.0);
}

// The six cube faces (GL order): +X red, -X dark red, +Y green, -Y dark
// green, +Z blue, -Z dark blue; magenta for anything else.
vec3 cmap_face(int face) {
    const vec3 colors[6] = vec3[6](vec3(0.90, 0.30, 0.25), vec3(0.45, 0.12, 0.10), vec3(0.35, 0.80, 0.35),
                                   vec3(0.10, 0.35, 0.12), vec3(0.30, 0.50, 0.95), vec3(0.10, 0.15, 0.45));
    return face >= 0 && face < 6 ? colors[face] : vec3(1.0, 0.0, 1.0);
}
