#version 330 core
// Lab 10: one face of the surroundings' cube map, from the glass's centre:
// along each texel's direction, the ground or the chart where the ray meets
// one (when they are shown), else the environment.
#include "env_map.glsl"
#include "surroundings.glsl"
in vec2 v_uv;
out vec4 frag_color;
uniform int u_face;
uniform samplerCube u_sky; // the environment's cube (radiance)
uniform vec3 u_centre;     // the capture point
uniform bool u_chart;      // the ground and the chart are there
void main() {
    vec3 d = env_cube_dir(u_face, v_uv), c;
    if (!(u_chart && surroundings_hit(u_centre, d, c))) c = textureLod(u_sky, d, 0.0).rgb;
    frag_color = vec4(c, 1.0);
}
