// Lab 10 — Refraction: your GLSL. README: "What you implement".
// The same rules as your C (student.c), for the GPU. All directions are
// unit vectors in world space; a direction of travel points where the light
// goes. glass.frag (the kit's) calls the shading functions; the graded tests
// call each function directly too. From glass_kit.glsl (included before
// this file) you have: struct crossing, FRESNEL_EXACT / _SCHLICK / _OFF,
// environment(d) (the radiance arriving from direction d) and
// back_surface(p, t, out exit_point, out exit_normal).

// Snell's law in the convention of GLSL's refract(i, n, eta): n on i's
// side (dot(n, i) <= 0), eta = n1 / n2; the zero vector past the critical
// angle. Written out (README, Snell's law), not by calling refract().
vec3 refract_dir(vec3 i, vec3 n, float eta) {
    // TODO(lab): the parts of t along n and across it. For now: straight on.
    return i;
}

// The Fresnel reflectance for unpolarised light (README, Fresnel): cos_i
// on the incident side (index n1), n2 beyond; 1 past the critical angle.
float fresnel_exact(float cos_i, float n1, float n2) {
    // TODO(lab): R_s and R_p, and their mean.
    return 0.0;
}

// Schlick's approximation of it, with the README's rule for n1 > n2.
float fresnel_schlick(float cos_i, float n1, float n2) {
    // TODO(lab)
    return 0.0;
}

// A ray travelling along i meets the surface of a glass of index ior in
// air; n is the surface's OUTWARD normal. Entering or leaving by the sign
// of dot(n, i); R by the mode (FRESNEL_OFF: R = 0 except at total internal
// reflection, where R = 1 and refracted is zero). As cross_surface() in C.
crossing cross_surface(vec3 i, vec3 n, float ior, int fresnel) {
    // TODO(lab): the normal and eta on each side, the mirror direction, R, T.
    crossing c;
    c.reflected = i;
    c.refracted = i;
    c.reflectance = 0.0;
    c.transmittance = 1.0;
    c.entering = true;
    c.tir = false;
    return c;
}

// One interface (README, Shading): the radiance seen along i where it meets
// the glass (outward normal n): what is reflected and what is refracted,
// each looked up in the surroundings, weighed by R and T.
vec3 shade_single(vec3 i, vec3 n, float ior, int fresnel) {
    // TODO(lab): mix the two look-ups. For now the glass is not there.
    return environment(i);
}

// Two interfaces (README, Two interfaces): enter at p, find where the ray
// inside meets the back surface (back_surface()), and leave there; what is
// reflected inside at the back is looked up as if it left. Where there is
// no back surface along the ray, as shade_single(). sigma: going further.
vec3 shade_two(vec3 p, vec3 i, vec3 n, float ior, int fresnel, vec3 sigma) {
    // TODO(lab): both crossings.
    // TODO(lab, going further): tinted glass: what crossed the inside is
    // attenuated by exp(-sigma * the distance it travelled there).
    return shade_single(i, n, ior, fresnel);
}

// Dispersion (README, Dispersion): each colour channel refracted with its
// own index ior_rgb[k], by one interface or two.
vec3 shade_dispersed(vec3 p, vec3 i, vec3 n, vec3 ior_rgb, int fresnel, bool two, vec3 sigma) {
    // TODO(lab): one shading per channel, and that channel of it.
    return two ? shade_two(p, i, n, ior_rgb.g, fresnel, sigma) : shade_single(i, n, ior_rgb.g, fresnel);
}
