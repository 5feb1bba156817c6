// Lab 11 — Irradiance environment maps: your GLSL. The kit's part
// (irradiance_kit.glsl) comes first: PI, the METHOD_* constants, the maps
// and the coefficients. README: "What you implement".

// The irradiance at unit normal n from nine SH coefficients L[0..8] (index
// l*l + l + m), by Ramamoorthi & Hanrahan's quadratic form: the same rule
// as irradiance_sh9() in student.c.
vec3 irradiance_sh9(vec3 L[9], vec3 n) {
    // TODO(lab): the quadratic form (README, Nine numbers). For now: none.
    return vec3(0.0);
}

// The irradiance E(n) at unit world normal n by the method u_method picks:
// the irradiance map u_irradiance, your irradiance_sh9() of u_sh, or the
// kit's irradiance_bands().
vec3 irradiance(vec3 n) {
    // TODO(lab): what the irradiance depends on, and where each method
    // keeps it (README, Looking it up). For now: none.
    return vec3(0.0);
}

// The radiance a matte (Lambertian) surface of this albedo sends towards
// the eye where its normal is n.
vec3 diffuse(vec3 albedo, vec3 n) {
    // TODO(lab): README, The integral. For now: the albedo, unlit.
    return albedo;
}

// The glossy chain's level for a roughness in [0, 1]: the Phong exponent
// is s = 2 / roughness^2 - 2, and level k holds the lobe of exponent
// 4^(5 - k) (0 .. GLOSSY_TOP; the mirror at 0).
float glossy_level(float roughness) {
    // TODO(lab): README, Glossy. For now: the mirror.
    return 0.0;
}

// A glossy surface of this tint: the environment seen through the lobe
// about the mirror direction of v (unit, towards the eye) about n.
vec3 glossy(vec3 tint, vec3 n, vec3 v, float roughness) {
    // TODO(lab): README, Glossy. For now: the tint, unlit.
    return tint;
}
