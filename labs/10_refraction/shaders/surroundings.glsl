// Lab 10: the ground and the test chart, shaded alike wherever they are
// seen: rasterised in the scene (scene.frag) and ray-cast from the glass
// into the surroundings' cube map (surround.frag). The numbers are world.h's.
const float CHART_Z = -2.2, CHART_HALF_W = 1.6, CHART_H = 2.4, GROUND_HALF = 7.0;

// The chart: black and white squares of 0.2, a red cross through its
// centre, blue lines every 0.8 and a yellow frame; q = (x, y) on the board.
vec3 chart_albedo(vec2 q) {
    ivec2 cell = ivec2(floor(q / 0.2));
    vec3 a = ((cell.x + cell.y) & 1) == 0 ? vec3(0.85) : vec3(0.05);
    vec2 grid = abs(fract(q / 0.8) - 0.5) * 0.8; // distance to the lines between 0.8 cells, mirrored
    if (min(0.4 - grid.x, 0.4 - grid.y) < 0.012) a = vec3(0.10, 0.28, 0.90);
    vec2 centre = abs(q - vec2(0.0, 0.5 * CHART_H));
    if (min(centre.x, centre.y) < 0.025) a = vec3(0.88, 0.12, 0.08);
    if (abs(q.x) > CHART_HALF_W - 0.08 || q.y < 0.08 || q.y > CHART_H - 0.08) a = vec3(0.95, 0.72, 0.10);
    return a;
}

// The ground: tiles of 0.5, light and dark.
vec3 ground_albedo(vec2 xz) {
    ivec2 cell = ivec2(floor(xz / 0.5));
    return ((cell.x + cell.y) & 1) == 0 ? vec3(0.62, 0.60, 0.56) : vec3(0.22, 0.24, 0.28);
}

// A key light from above and a sky fill.
vec3 surface_light(vec3 albedo, vec3 n) {
    vec3 l = normalize(vec3(0.4, 0.8, 0.45));
    return albedo * (0.85 * max(dot(n, l), 0.0) + 0.3 * (0.5 + 0.5 * n.y));
}

// The radiance of the ground or the chart hit by the ray from o along d,
// when one is: the nearer of the two.
bool surroundings_hit(vec3 o, vec3 d, out vec3 radiance) {
    float best = 1e30;
    radiance = vec3(0.0);
    if (d.y < 0.0) {
        float t = -o.y / d.y;
        vec3 p = o + t * d;
        if (t > 0.0 && max(abs(p.x), abs(p.z)) <= GROUND_HALF) {
            best = t;
            radiance = surface_light(ground_albedo(p.xz), vec3(0.0, 1.0, 0.0));
        }
    }
    if (d.z < 0.0 && o.z > CHART_Z) {
        float t = (CHART_Z - o.z) / d.z;
        vec3 p = o + t * d;
        if (t > 0.0 && t < best && abs(p.x) <= CHART_HALF_W && p.y >= 0.0 && p.y <= CHART_H) {
            best = t;
            radiance = surface_light(chart_albedo(p.xy), vec3(0.0, 0.0, 1.0));
        }
    }
    return best < 1e30;
}
