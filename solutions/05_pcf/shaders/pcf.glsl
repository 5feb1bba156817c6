// Lab 05 — percentage-closer filtering: reference solution.
//
// s is a fragment's shadow-map coordinate: s.xy in [0, 1] across the map,
// s.z its depth as the light stores it. A texel passes when its stored depth
// is not nearer than s.z - u_bias (the fragment is lit through that texel).
uniform sampler2D u_shadow_map;       // the depths, nearest filtering, no comparison: texture(...).r
uniform sampler2DShadow u_shadow_cmp; // the same depths through the sampler of configure_compare_sampler()
uniform vec2 u_texel;                 // size of one texel in s.xy units (1 / resolution)
uniform float u_bias;                 // depth bias
uniform int u_kernel;                 // N of the N x N grid (1..7)
uniform float u_radius;               // spacing of the grid's samples, in texels
uniform int u_poisson_count;          // samples of the Poisson disk (<= 32)
uniform vec2 u_poisson[32];           // points in the unit disk
uniform float u_poisson_radius;       // the disk's radius, in texels
// PCSS (going further), for the directional light of this lab:
uniform float u_depth_range;          // world units between depth 0 and depth 1
uniform vec2 u_map_world;             // world width and height the whole map covers
uniform float u_light_tan;            // 2 tan(alpha / 2): the light's angular diameter alpha
uniform float u_search_texels;        // blocker search radius in texels

// One comparison: 1.0 when the texel at uv lets the light through to depth z.
float shadow_test(vec2 uv, float z) { return z - u_bias <= texture(u_shadow_map, uv).r ? 1.0 : 0.0; }

// The unfiltered test (given).
float pcf_hard(vec3 s) { return shadow_test(s.xy, s.z); }

// N x N percentage-closer filtering: the mean of the COMPARISON RESULTS of
// the samples at s.xy + (i - (N - 1) / 2, j - (N - 1) / 2) * u_radius texels,
// i, j = 0 .. N - 1 — never the comparison of a mean depth.
float pcf_grid(vec3 s) {
    float sum = 0.0, half_n = float(u_kernel - 1) * 0.5;
    for (int j = 0; j < u_kernel; j++)
        for (int i = 0; i < u_kernel; i++)
            sum += shadow_test(s.xy + (vec2(i, j) - half_n) * u_radius * u_texel, s.z);
    return sum / float(u_kernel * u_kernel);
}

// Hardware 2x2 PCF: one lookup through u_shadow_cmp (reference s.z - u_bias).
float pcf_hardware(vec3 s) { return texture(u_shadow_cmp, vec3(s.xy, s.z - u_bias)); }

// A Poisson disk of u_poisson_count samples, radius u_poisson_radius texels,
// rotated per pixel by an angle from poisson_angle(pixel) (given) so that the
// same pattern does not repeat from pixel to pixel: banding becomes noise.
float poisson_angle(vec2 pixel) { return 6.2831853 * fract(sin(dot(pixel, vec2(12.9898, 78.233))) * 43758.5453); }

float pcf_poisson(vec3 s, vec2 pixel) {
    float a = poisson_angle(pixel);
    mat2 rot = mat2(cos(a), sin(a), -sin(a), cos(a));
    float sum = 0.0;
    for (int k = 0; k < u_poisson_count; k++)
        sum += shadow_test(s.xy + rot * u_poisson[k] * u_poisson_radius * u_texel, s.z);
    return sum / float(u_poisson_count);
}

// Going further — PCSS: (1) the mean depth d_b of the blockers, the texels
// within u_search_texels texels of s.xy (a square or a disc of that radius)
// that are nearer than s.z (with or without u_bias); no blocker: lit, 1.
// (2) The penumbra width in world units w = (s.z - d_b) * u_depth_range *
// u_light_tan (similar triangles), which is w / u_map_world in s.xy units.
// (3) The fraction of comparisons (shadow_test) that pass over the DISC of
// diameter w around s.xy (the light is a disc, and so is the footprint of
// the rays that reach the point): of a u_kernel x u_kernel grid spread over
// the disc's bounding square, the samples that fall inside the disc.
float pcss(vec3 s) {
    // 1. Blockers: mean depth of the nearer texels in the search region.
    float sum = 0.0, count = 0.0;
    const int STEPS = 6;
    for (int j = -STEPS; j <= STEPS; j++)
        for (int i = -STEPS; i <= STEPS; i++) {
            float d = texture(u_shadow_map, s.xy + vec2(i, j) / float(STEPS) * u_search_texels * u_texel).r;
            if (d < s.z - u_bias) {
                sum += d;
                count += 1.0;
            }
        }
    if (count == 0.0) return 1.0;
    float blocker = sum / count;
    // 2. Penumbra width, similar triangles for a light of angular size alpha;
    //    in s.xy units per axis (a map's texels need not be square in the world).
    vec2 width = (s.z - blocker) * u_depth_range * u_light_tan / u_map_world;
    // 3. Filter over it, with the grid's samples inside a disc: the light is
    //    a disc, and so is the footprint of the rays that reach the point.
    float total = 0.0, used = 0.0, half_n = float(u_kernel - 1) * 0.5;
    vec2 spacing = width / float(u_kernel);
    for (int j = 0; j < u_kernel; j++)
        for (int i = 0; i < u_kernel; i++) {
            vec2 o = vec2(i, j) - half_n;
            if (dot(o, o) > (half_n + 0.5) * (half_n + 0.5)) continue;
            total += shadow_test(s.xy + o * spacing, s.z);
            used += 1.0;
        }
    return total / max(used, 1.0);
}
