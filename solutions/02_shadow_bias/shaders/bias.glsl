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

uniform float u_texel;

float receiver_plane_bias(vec3 s) {
    vec3 dx = dFdx(s), dy = dFdy(s);
    // (dd/ds, dd/dt) solves  dx.x a + dx.y b = dx.z,  dy.x a + dy.y b = dy.z.
    float det = dx.x * dy.y - dx.y * dy.x;
    if (det == 0.0) return 0.0;
    vec2 slope = vec2(dy.y * dx.z - dx.y * dy.z, dx.x * dy.z - dy.x * dx.z) / det;
    return (abs(slope.x) + abs(slope.y)) * u_texel;
}
