// Lab 02 — shadow bias: reference solution.
uniform float u_bias_constant;
uniform float u_bias_slope;
uniform float u_bias_slope_max;
uniform float u_normal_offset;
uniform float u_texel_world;

float shadow_bias(vec3 n, vec3 l) {
    float c = dot(n, l);
    // tan(theta) = sin / cos; unbounded (so clamped) when c <= 0.
    float tan_theta = c > 1e-4 ? sqrt(max(1.0 - c * c, 0.0)) / c : 1e30;
    return clamp(u_bias_slope * tan_theta, 0.0, u_bias_slope_max) + u_bias_constant;
}

vec3 shadow_lookup_point(vec3 p, vec3 n, vec3 l) {
    return p + n * (u_normal_offset * u_texel_world);
}
