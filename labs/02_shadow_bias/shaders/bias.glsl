// Lab 02 — shadow bias: your GLSL (included by scene.frag).
//
// The lab sets these from bias_settings_t (student.h) and the light:
uniform float u_bias_constant;  // depth units
uniform float u_bias_slope;     // k
uniform float u_bias_slope_max; // clamp of the slope term
uniform float u_normal_offset;  // s, in texels
uniform float u_texel_world;    // world width of one shadow-map texel (shadow_texel_world())

// The depth offset added to the stored depth before the comparison, for a
// surface with unit normal n lit from unit direction l (towards the light):
//     clamp(u_bias_slope * tan(theta), 0, u_bias_slope_max) + u_bias_constant
// with theta the angle between n and l. Where the light grazes or is behind
// the surface (n.l <= 0), tan(theta) is unbounded: the clamp gives slope_max
// (and with u_bias_slope = 0 there is no slope term at all: it stays 0).
float shadow_bias(vec3 n, vec3 l) {
    // TODO(lab)
    return 0.0;
}

// The world-space point whose shadow-map texel is compared (normal offset):
//     p + n * u_normal_offset * u_texel_world
vec3 shadow_lookup_point(vec3 p, vec3 n, vec3 l) {
    // TODO(lab)
    return p;
}
