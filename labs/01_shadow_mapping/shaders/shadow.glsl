// Lab 01 — shadow mapping: the shadow test, written by you.
//
// Included by scene.frag. The lab sets:
//   u_light_view_proj  the light's projection * view (from light_matrices())
//   u_shadow_map       the depth the light saw, in [0, 1] (a sampler2D: .r)
//   u_bias             constant depth offset added in the comparison
uniform mat4 u_light_view_proj;
uniform sampler2D u_shadow_map;
uniform float u_bias;

// The shadow-map coordinate of a world-space point: (s, t) in [0, 1] across
// the map and the point's depth in [0, 1] as the depth pass stored it
// (README, Background: (s, t, d)). u_light_view_proj takes world space to
// the light's clip coordinates; the light's normalised device coordinates,
// [-1, 1] on each axis, are what the map's [0, 1] in s, t and depth covers.
// It must hold for an orthographic and a perspective (spot) projection alike.
vec3 shadow_coord(vec3 world_pos) {
    // TODO(lab)
    return vec3(0.5);
}

// 1.0 when the light reaches world_pos, 0.0 when something is nearer to the
// light than the point by more than u_bias (whatever its value, 0 included).
// Points outside the map (s, t or depth outside [0, 1]) count as lit.
float shadow_lit(vec3 world_pos) {
    // TODO(lab)
    return 1.0;
}
