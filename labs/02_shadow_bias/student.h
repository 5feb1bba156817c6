/* Lab 02 — shadow bias: the functions you write in student.c (the GLSL half
 * is in shaders/bias.glsl).
 *
 * Depth values are in the shadow map's units, [0, 1] over the light
 * projection's near..far range. */
#ifndef LAB02_STUDENT_H
#define LAB02_STUDENT_H

#include <stdbool.h>

#include <cglm/cglm.h>

/* One way (or a mix of ways) of keeping surfaces from shadowing themselves.
 * The lab passes these to the depth pass (depth_pass_state) and, as
 * uniforms of the same names, to shaders/bias.glsl. Zero everywhere = no
 * bias at all. */
typedef struct bias_settings_t {
    float constant;      /* u_bias_constant: added to the stored depth in the comparison */
    float slope;         /* u_bias_slope: k of the slope-scaled term k * tan(theta) */
    float slope_max;     /* u_bias_slope_max: the slope term is clamped to [0, slope_max] */
    float normal_offset; /* u_normal_offset: s, move the lookup point s texels along the normal */
    float offset_factor; /* polygon offset in the depth pass: multiple of the depth slope DZ */
    float offset_units;  /* polygon offset in the depth pass: multiple of the depth step r */
    bool cull_front;     /* draw only back faces into the shadow map */
    bool receiver_plane; /* u_receiver_plane: add receiver_plane_bias() in the comparison (going further) */
} bias_settings_t;

/* Your recommendation: the settings the graded render tests use (light
 * elevations from 8 to 60 degrees, 1024 and 2048 texel maps). Aim for
 * no acne on lit surfaces and no light leaking under the casters. */
extern const bias_settings_t recommended_bias;

/* The world-space width of one shadow-map texel for an orthographic light
 * projection (as glm_ortho builds it: column major, GL clip space, any
 * left/right/bottom/top, not necessarily centred) of `resolution` x
 * `resolution` texels: the larger of the projection's width and height in
 * world units, divided by the resolution. The lab passes it to the shaders
 * as u_texel_world (used by the normal offset). */
float shadow_texel_world(const mat4 light_proj, int resolution);

/* Sets the GL state of the depth pass for `s`:
 * - polygon offset: the filled polygons of the depth pass get the offset
 *   offset_factor * DZ + offset_units * r (README, Background) when either is
 *   non-zero, and no offset otherwise;
 * - culling: with cull_front, front faces (counter-clockwise, the meshes'
 *   winding) are not drawn; otherwise no face is culled.
 * Each call sets both from `s` alone, whatever state GL was left in: the lab
 * resets them after its pass, but the tests call this several times in a
 * row in one context. */
void depth_pass_state(const bias_settings_t *s);

#endif
