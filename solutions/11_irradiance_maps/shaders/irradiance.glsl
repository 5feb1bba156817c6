// Lab 11 — Irradiance environment maps: the reference solution's GLSL.

vec3 irradiance_sh9(vec3 L[9], vec3 n) {
    const float c1 = 0.429043, c2 = 0.511664, c3 = 0.743125, c4 = 0.886227, c5 = 0.247708;
    float x = n.x, y = n.y, z = n.z;
    return c1 * L[8] * (x * x - y * y) + c3 * L[6] * z * z + c4 * L[0] - c5 * L[6] +
           2.0 * c1 * (L[4] * x * y + L[7] * x * z + L[5] * y * z) + 2.0 * c2 * (L[3] * x + L[1] * y + L[2] * z);
}

vec3 irradiance(vec3 n) {
    if (u_method == METHOD_MAP) return texture(u_irradiance, n).rgb;
    if (u_method == METHOD_SH9) return irradiance_sh9(u_sh, n);
    return irradiance_bands(n);
}

vec3 diffuse(vec3 albedo, vec3 n) { return albedo * irradiance(n) / PI; }

float glossy_level(float roughness) {
    float s = 2.0 / max(roughness * roughness, 1e-8) - 2.0;
    return clamp(GLOSSY_TOP - 0.5 * log2(max(s, 1e-8)), 0.0, GLOSSY_TOP);
}

vec3 glossy(vec3 tint, vec3 n, vec3 v, float roughness) {
    return tint * textureLod(u_glossy, reflect(-v, n), glossy_level(roughness)).rgb;
}
