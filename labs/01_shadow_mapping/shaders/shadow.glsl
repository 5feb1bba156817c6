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
// the map and the point's depth in [0, 1] as the depth pass stored it.
vec3 shadow_coord(vec3 world_pos) {
    // TODO(lab): transform by u_light_view_proj, divide by w (a spot light's
    // projection is perspective), and map clip space [-1, 1] to [0, 1].
    return vec3(0.5);
}

// 1.0 when the light reaches world_pos, 0.0 when something is nearer to the
// light. Points outside the map (s, t or depth outside [0, 1]) count as lit.
float shadow_lit(vec3 world_pos) {
    // TODO(lab): compare the point's depth with the stored depth (plus u_bias).
    return 1.0;
}
