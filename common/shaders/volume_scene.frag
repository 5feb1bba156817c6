#version 330 core
// The shadow-volume labs' scene passes. The ambient pass writes the ambient term; the
// lit pass adds the light's share where the stencil says "outside every
// volume". Both are in display form, so the lit pass adds the difference
// display(ambient + direct) - display(ambient): the sum in the target is
// exactly the shaded pixel, with no HDR buffer.
#include "lighting.glsl"

in vec3 v_world_pos;
in vec3 v_normal;
out vec4 frag_color;

uniform vec3 u_color;
// The pass, VOL_SCENE_* in shadelab/volume.h, a constant: one program per
// pass, since a software renderer runs every side of a branch.
#ifndef VOL_SCENE_MODE
#define VOL_SCENE_MODE 0
#endif
uniform vec4 u_flat;   // MODE_FLAT: colour and opacity
uniform float u_reach; // a point light's reach in world units; 0 (the default): unbounded

// 1 at the light, smoothly down to exactly 0 at the reach and beyond, so
// that nothing outside the ball changes (lab 07's scissor rectangle).
float reach_window(vec3 p) {
    if (u_reach <= 0.0) return 1.0;
    float d = distance(p, u_light_pos) / u_reach;
    float x = clamp(1.0 - d * d * d * d, 0.0, 1.0);
    return x * x;
}

void main() {
    vec3 n = normalize(v_normal);
#if VOL_SCENE_MODE == 0 // ambient pass
    frag_color = vec4(display(shade_ambient(n, u_color)), 1.0);
#elif VOL_SCENE_MODE == 1 // lit pass
    vec3 ambient = shade_ambient(n, u_color);
    vec3 direct = shade_direct(v_world_pos, n, u_color) * reach_window(v_world_pos);
    frag_color = vec4(display(ambient + direct) - display(ambient), 1.0);
#elif VOL_SCENE_MODE == 2
    // The mask: 0.25 from the ambient pass, 0.75 added by the lit pass, so a lit
    // pass that replaces instead of adding shows (0.75, not 1).
    frag_color = vec4(vec3(0.25), 1.0); // mask: ambient
#elif VOL_SCENE_MODE == 3
    bool reached = u_reach <= 0.0 || distance(v_world_pos, u_light_pos) < u_reach;
    frag_color = vec4(vec3(reached ? 0.75 : 0.0), 1.0); // mask: lit, in reach
#elif VOL_SCENE_MODE == 4 // no shadows
    vec3 direct = shade_direct(v_world_pos, n, u_color) * reach_window(v_world_pos);
    frag_color = vec4(display(shade_ambient(n, u_color) + direct), 1.0);
#elif VOL_SCENE_MODE == 5
    frag_color = u_flat; // overlays
#else
    frag_color = vec4(u_color, 1.0); // the bulb
#endif
}
