// Radiance to display values, the same in every lab that shows an
// environment (env_display() in env.c is its CPU twin): times 2^u_exposure,
// a tone map (0 clamp, 1 Reinhard, 2 filmic: a rational fit of ACES), then
// the display's gamma; 3 keeps the radiance (float targets such as cube maps
// rendered from the scene).
uniform float u_exposure; // EV: each step doubles the brightness
uniform int u_tonemap;    // 0 clamp, 1 Reinhard, 2 filmic, 3 none (radiance)

vec3 env_tonemap(vec3 c) {
    if (u_tonemap == 1) return c / (1.0 + c);
    if (u_tonemap == 2) return clamp(c * (2.51 * c + 0.03) / (c * (2.43 * c + 0.59) + 0.14), 0.0, 1.0);
    return clamp(c, 0.0, 1.0);
}

vec3 env_display(vec3 radiance) {
    if (u_tonemap == 3) return max(radiance * exp2(u_exposure), 0.0);
    return pow(env_tonemap(max(radiance * exp2(u_exposure), 0.0)), vec3(1.0 / 2.2));
}
