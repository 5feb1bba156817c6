// Lab 10 — Refraction: the reference solution's GLSL.

vec3 refract_dir(vec3 i, vec3 n, float eta) {
    // The part across n scales by eta (sin t = eta sin i); the part along n
    // is what keeps t a unit vector.
    float c = -dot(i, n), sin2_t = eta * eta * (1.0 - c * c);
    if (sin2_t > 1.0) return vec3(0.0);
    return normalize(eta * i + (eta * c - sqrt(1.0 - sin2_t)) * n);
}

// cos of the transmitted angle, or -1 past the critical angle.
float cos_transmitted(float cos_i, float n1, float n2) {
    float s = n1 / n2, sin2_t = s * s * (1.0 - cos_i * cos_i);
    return sin2_t > 1.0 ? -1.0 : sqrt(1.0 - sin2_t);
}

float fresnel_exact(float cos_i, float n1, float n2) {
    float ct = cos_transmitted(cos_i, n1, n2);
    if (ct < 0.0) return 1.0;
    float s = (n1 * cos_i - n2 * ct) / (n1 * cos_i + n2 * ct);
    float p = (n1 * ct - n2 * cos_i) / (n1 * ct + n2 * cos_i);
    return 0.5 * (s * s + p * p);
}

float fresnel_schlick(float cos_i, float n1, float n2) {
    float c = cos_i;
    if (n1 > n2) { // the angle on the less dense side
        c = cos_transmitted(cos_i, n1, n2);
        if (c < 0.0) return 1.0;
    }
    float r0 = (n1 - n2) / (n1 + n2);
    r0 *= r0;
    return r0 + (1.0 - r0) * pow(1.0 - c, 5.0);
}

crossing cross_surface(vec3 i, vec3 n, float ior, int fresnel) {
    crossing c;
    float d = dot(i, n);
    c.entering = d < 0.0;
    vec3 facing = c.entering ? n : -n; // the normal on the incident side
    float n1 = c.entering ? 1.0 : ior, n2 = c.entering ? ior : 1.0, cos_i = abs(d);
    c.reflected = normalize(i + 2.0 * cos_i * facing);
    c.refracted = refract_dir(i, facing, n1 / n2);
    c.tir = c.refracted == vec3(0.0);
    c.reflectance = c.tir                    ? 1.0
                    : fresnel == FRESNEL_EXACT   ? fresnel_exact(cos_i, n1, n2)
                    : fresnel == FRESNEL_SCHLICK ? fresnel_schlick(cos_i, n1, n2)
                                                 : 0.0;
    c.transmittance = 1.0 - c.reflectance;
    return c;
}

// R times what the reflection sees plus T times what the refraction sees
// (no look-up along the zero vector at total internal reflection).
vec3 mix_crossing(crossing c, vec3 through) {
    return c.tir ? environment(c.reflected) : c.reflectance * environment(c.reflected) + c.transmittance * through;
}

vec3 shade_single(vec3 i, vec3 n, float ior, int fresnel) {
    crossing c = cross_surface(i, n, ior, fresnel);
    return mix_crossing(c, c.tir ? vec3(0.0) : environment(c.refracted));
}

// One path for both cases, with one look-up for what crosses the inside:
// a software rasteriser runs both sides of an if, so falling back to
// shade_single() would pay its look-ups on top of these. At total internal
// reflection that look-up is along the zero vector, and not used.
vec3 shade_two(vec3 p, vec3 i, vec3 n, float ior, int fresnel, vec3 sigma) {
    crossing front = cross_surface(i, n, ior, fresnel);
    vec3 exit_point, exit_normal;
    bool found = !front.tir && back_surface(p, front.refracted, exit_point, exit_normal);
    crossing back = cross_surface(front.refracted, found ? exit_normal : -front.refracted, ior, fresnel);
    vec3 through = environment(found ? back.refracted : front.refracted);
    vec3 inside = through;
    if (found) inside = mix_crossing(back, back.tir ? vec3(0.0) : through) * exp(-sigma * distance(p, exit_point));
    return mix_crossing(front, front.tir ? vec3(0.0) : inside);
}

vec3 shade_dispersed(vec3 p, vec3 i, vec3 n, vec3 ior_rgb, int fresnel, bool two, vec3 sigma) {
    vec3 c;
    for (int k = 0; k < 3; k++) {
        vec3 s = two ? shade_two(p, i, n, ior_rgb[k], fresnel, sigma) : shade_single(i, n, ior_rgb[k], fresnel);
        c[k] = s[k];
    }
    return c;
}
