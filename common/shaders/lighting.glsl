// The labs' light model (uniforms set by light_set_uniforms()).
// Blinn-Phong from one light (directional, spot with a soft cone, or point)
// plus a hemisphere ambient term, tone-mapped and gamma-encoded for display.
uniform int u_light_type;     // 0 directional, 1 spot, 2 point
uniform vec3 u_light_dir;     // directional: towards the light
uniform vec3 u_light_pos;     // spot, point
uniform vec3 u_spot_axis;     // spot: unit vector along the cone
uniform float u_spot_cos;     // spot: cos(half cone angle)
uniform vec3 u_eye;

// Linear light in display form: Reinhard keeps highlights from clipping,
// then the display's gamma.
vec3 display(vec3 c) {
    c = c / (1.0 + c);
    return pow(c, vec3(1.0 / 2.2));
}

// The light model's two terms in linear light: the ambient (sky) term, and
// the direct term of the light, which shadows switch off.
vec3 shade_ambient(vec3 n, vec3 albedo) {
    return albedo * mix(vec3(0.18, 0.16, 0.15), vec3(0.30, 0.38, 0.52), 0.5 + 0.5 * n.y);
}

vec3 shade_direct(vec3 p, vec3 n, vec3 albedo) {
    vec3 l = u_light_type == 0 ? u_light_dir : normalize(u_light_pos - p);
    float cone = 1.0;
    if (u_light_type == 1) {
        float c = dot(-l, u_spot_axis);
        cone = smoothstep(u_spot_cos, mix(u_spot_cos, 1.0, 0.25), c);
    }
    vec3 v = normalize(u_eye - p);
    vec3 h = normalize(l + v);
    float ndl = max(dot(n, l), 0.0);
    float spec = pow(max(dot(n, h), 0.0), 48.0) * 0.35 * step(0.0, dot(n, l));
    vec3 sun = vec3(1.0, 0.95, 0.85) * 2.4;
    return (albedo * ndl + spec) * sun * cone;
}

// lit: 1 = unshadowed, 0 = in shadow (or anything between for soft shadows).
vec3 shade(vec3 p, vec3 n, vec3 albedo, float lit) {
    return display(shade_ambient(n, albedo) + shade_direct(p, n, albedo) * lit);
}
