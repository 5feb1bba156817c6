// Lab 03 — cube shadow maps: your GLSL.
//
// Included by the depth pass (cube_depth.frag) and by the lighting pass
// (scene.frag). The lab sets:
uniform vec3 u_light_pos;       // the point light, world space
uniform float u_far;            // the cube's far distance (world units)
uniform samplerCube u_cube_map; // the stored values, one cube: texture(u_cube_map, dir).r
uniform float u_bias;           // world units

// Depth pass: the value to store for a fragment at world_pos, written as
// its depth: the distance to the light, divided by u_far (so 0..1).
float stored_distance(vec3 world_pos) {
    // TODO(lab)
    return 1.0;
}

// Lighting pass: 1.0 when the light reaches world_pos, 0.0 when something
// nearer to the light lies on the way. The cube map is indexed by the
// direction from the light to the point and holds what stored_distance()
// wrote; the point is in shadow only when it is farther from the light than
// the stored surface by more than u_bias, a distance in world units
// (whatever u_far and u_bias are).
float cube_shadow_lit(vec3 world_pos) {
    // TODO(lab)
    return 1.0;
}
