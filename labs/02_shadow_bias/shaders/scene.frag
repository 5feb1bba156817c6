#version 330 core
// Lab 02: the eye pass and the views that look at the depth comparison. The
// bias is in bias.glsl (student code); projection and comparison are here.
#include "bias.glsl"
#include "colormap.glsl"
#include "lighting.glsl"

in vec3 v_world_pos;
in vec3 v_normal;
out vec4 frag_color;

uniform vec3 u_color;
uniform int u_mode; // 0 final, 1 shadow mask, 2 depth difference in texels, 3 facing the light, 4 lit without shadows,
                    // 5 receiver-plane bias in texels
uniform mat4 u_light_view_proj;
uniform sampler2D u_shadow_map;
uniform float u_light_depth_range; // far - near of the light's projection (world units)
uniform float u_texel_range;       // depth_texels view: -range..range texels; receiver_bias: 0..range
uniform int u_receiver_plane;      // 1: add receiver_plane_bias() to the bias (method receiver_plane)
uniform float u_view_texel_world;  // the lab's own texel width (independent of student code)

vec3 project(vec3 p) {
    vec4 c = u_light_view_proj * vec4(p, 1.0);
    return c.xyz / c.w * 0.5 + 0.5;
}

float lit_at(vec3 p, vec3 n) {
    vec3 s = project(shadow_lookup_point(p, n, u_light_dir));
    // Derivatives need all four pixels of a 2x2 block: take them before any
    // pixel leaves early (u_receiver_plane is uniform, so every pixel agrees).
    float receiver = u_receiver_plane != 0 ? receiver_plane_bias(s) : 0.0;
    if (any(lessThan(s, vec3(0.0))) || any(greaterThan(s, vec3(1.0)))) return 1.0;
    return s.z > texture(u_shadow_map, s.xy).r + shadow_bias(n, u_light_dir) + receiver ? 0.0 : 1.0;
}

void main() {
    vec3 n = normalize(v_normal);
    if (u_mode == 1) {
        frag_color = vec4(vec3(lit_at(v_world_pos, n)), 1.0);
    } else if (u_mode == 3) {
        // For the error view: where the surface faces the light (only there
        // does the mask change what is seen).
        frag_color = vec4(vec3(dot(n, u_light_dir) > 0.0 ? 1.0 : 0.0), 1.0);
    } else if (u_mode == 2) {
        // How far behind (red) or in front of (blue) the stored surface this
        // fragment is, in world units of one shadow-map texel: acne lives
        // between 0 and about tan(theta) / 2 texels.
        vec3 s = project(v_world_pos);
        float texels = (s.z - texture(u_shadow_map, s.xy).r) * u_light_depth_range / u_view_texel_world;
        frag_color = vec4(cmap_diverging(0.5 + 0.5 * texels / u_texel_range), 1.0);
    } else if (u_mode == 5) {
        // The student's receiver-plane bias in the same units: the depth
        // change across one texel, in world texel widths (about tan(theta)
        // per axis of the map). Grey where the surface faces away from the
        // light: no bias matters there.
        float texels = receiver_plane_bias(project(v_world_pos)) * u_light_depth_range / u_view_texel_world;
        vec3 c = cmap_heat(clamp(texels / u_texel_range, 0.0, 1.0));
        frag_color = vec4(dot(n, u_light_dir) > 0.0 ? c : vec3(0.35), 1.0);
    } else {
        frag_color = vec4(shade(v_world_pos, n, u_color, u_mode == 4 ? 1.0 : lit_at(v_world_pos, n)), 1.0);
    }
}
