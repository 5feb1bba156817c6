// Lab 03 — cube shadow maps: reference solution.
uniform vec3 u_light_pos;
uniform float u_far;
uniform samplerCube u_cube_map;
uniform float u_bias;

float stored_distance(vec3 world_pos) { return length(world_pos - u_light_pos) / u_far; }

float cube_shadow_lit(vec3 world_pos) {
    vec3 d = world_pos - u_light_pos;
    // The cube map picks the face and texel from the direction alone.
    float stored = texture(u_cube_map, d).r * u_far;
    return length(d) > stored + u_bias ? 0.0 : 1.0;
}
