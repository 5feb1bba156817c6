#version 330 core
// The environment behind the scene: each pixel's view direction, from the
// camera's inverse view-projection, looks up the cube map.
#include "env_display.glsl"
in vec2 v_ndc;
out vec4 frag_color;
uniform samplerCube u_env;
uniform mat4 u_inv_view_proj;
uniform float u_lod; // mip level shown (0 = full resolution)
void main() {
    // Two points on the pixel's ray (any two depths work, also with an
    // infinite far plane).
    vec4 a = u_inv_view_proj * vec4(v_ndc, -1.0, 1.0), b = u_inv_view_proj * vec4(v_ndc, 0.0, 1.0);
    vec3 dir = b.xyz / b.w - a.xyz / a.w;
    frag_color = vec4(env_display(textureLod(u_env, dir, u_lod).rgb), 1.0);
}
