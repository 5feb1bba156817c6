// Lab 01 — shadow mapping: reference solution of the shadow test.
uniform mat4 u_light_view_proj;
uniform sampler2D u_shadow_map;
uniform float u_bias;

vec3 shadow_coord(vec3 world_pos) {
    vec4 clip = u_light_view_proj * vec4(world_pos, 1.0);
    // Perspective divide (w = 1 for an orthographic light), then the bias
    // matrix: [-1, 1] -> [0, 1].
    return clip.xyz / clip.w * 0.5 + 0.5;
}

float shadow_lit(vec3 world_pos) {
    vec3 s = shadow_coord(world_pos);
    if (any(lessThan(s, vec3(0.0))) || any(greaterThan(s, vec3(1.0)))) return 1.0;
    float stored = texture(u_shadow_map, s.xy).r;
    return s.z > stored + u_bias ? 0.0 : 1.0;
}
