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

// Going further (graded): receiver-plane depth bias.
uniform float u_texel; // one shadow-map texel in s and t units: 1 / resolution

// The depth offset that the receiver's own slope calls for, from the
// shadow coordinate s = (s, t, d) of this fragment (all three in [0, 1], as
// the comparison uses them). Over a small patch the receiver is a plane in
// the map's space, d = d0 + (dd/ds) s + (dd/dt) t; one screen pixel to the
// right moves the coordinate by dFdx(s), one pixel up by dFdy(s), and both
// steps stay on that plane. Find dd/ds and dd/dt from the two steps, and
// return how much d can change across one texel:
//     (|dd/ds| + |dd/dt|) * u_texel
// The result is >= 0 and the same whichever way the camera looks at the
// plane. Where the pixel's two steps do not span an area of the map (the
// determinant of the 2x2 system is 0) the slope is unknown: return 0.
// The lab calls this where every pixel of a 2x2 block runs it (derivatives
// need their neighbours), with no normal offset and only a tiny constant
// bias besides (method receiver_plane).
float receiver_plane_bias(vec3 s) {
    // TODO(lab): going further
    return 0.0;
}
