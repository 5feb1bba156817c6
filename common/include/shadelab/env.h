/* env — environment maps: distant light as a function of direction.
 *
 * Conventions, used by every lab and by the GLSL in common/shaders:
 *   - World space is right-handed with +y up; the default cameras look
 *     along -z.
 *   - 2D map coordinates (u, v) are image coordinates: u to the right, v
 *     down, (0, 0) the top-left corner of the image as img_t stores it (row
 *     0 at the top). A GL texture made from the image by tex_create has its
 *     top row at t = 1, so GLSL samples it at vec2(u, 1 - v) (env_convert.frag
 *     does).
 *   - Lat-long (equirectangular, W = 2H): the polar angle theta from +y
 *     gives v = theta / pi (the top row looks up); the azimuth phi =
 *     atan2(x, -z) gives u = 1/2 + phi / (2 pi): the CENTRE column looks
 *     along -z, u = 3/4 along +x, u = 1/4 along -x, and the left and right
 *     edges along +z.
 *   - Mirror ball: the ball photographed by an orthographic camera on +z
 *     looking along -z, filling the square image; image right is +x and
 *     image up is +y. A direction d reflects off the normal
 *     n = normalize(d / |d| + (0, 0, 1)) at (u, v) = (1/2 + n_x / 2,
 *     1/2 - n_y / 2).
 *   - Angular map (Debevec's light probe format, same camera): the distance
 *     from the centre is linear in the angle from +z: with
 *     r = acos(d_z) / (pi sqrt(d_x^2 + d_y^2)), (u, v) = (1/2 + d_x r / 2,
 *     1/2 - d_y r / 2).
 *   - Cube map: faces in GL order (+X, -X, +Y, -Y, +Z, -Z), face selection
 *     and (s, t) per the OpenGL spec's table (docs: REFERENCE "Cube maps").
 *     A face stored as an img_t has rows as tex_read gives them: row 0 at
 *     t = 1.
 *   - Cube crosses: the six faces unfolded as seen from inside, each N x N
 *     cell upright for a viewer at the centre. Horizontal (4N x 3N): the
 *     middle row -X, -Z, +X, +Z (-Z is the default view, straight ahead),
 *     +Y above -Z and -Y below it, each joined to -Z along their shared
 *     edge. Vertical (3N x 4N): the same first three rows, and +Z below -Y,
 *     joined to it (so +Z is upside down).
 *
 * Loading, checking and showing environments (env.c) is framework code.
 * The mappings, the face selection and the conversion between layouts
 * (library shadelab_env: lab 08's solution, compiled with env_ names, and
 * env_reference.c) are lab 08's answers: lab 08's students write them; the
 * labs after it link that library. */
#ifndef SHADELAB_ENV_H
#define SHADELAB_ENV_H

#include <stdbool.h>
#include <stddef.h>

#include <cglm/cglm.h>

#include "shadelab/img.h"
#include "shadelab/shd.h"
#include "shadelab/tex.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- layouts and loading (env.c) --------------------------------------------- */

typedef enum env_layout_t {
    ENV_AUTO = 0, /* from the image's shape (env_layout_infer) */
    ENV_LATLONG,  /* equirectangular, 2:1 */
    ENV_BALL,     /* mirror ball, square */
    ENV_ANGULAR,  /* Debevec's angular map, square */
    ENV_CROSS_H,  /* horizontal cube cross, 4:3 */
    ENV_CROSS_V,  /* vertical cube cross, 3:4 */
    ENV_LAYOUT_COUNT
} env_layout_t;

/* "auto", "latlong", "ball", "angular", "cross_h", "cross_v". */
const char *env_layout_name(env_layout_t layout);
/* By name (as above); false for an unknown one. */
bool env_layout_parse(const char *name, env_layout_t *layout);
/* The layout of a width x height image: `requested` when it is not
 * ENV_AUTO and the shape fits it; otherwise from the shape: 2:1 lat-long,
 * square a mirror ball (say ENV_ANGULAR for an angular map), 4:3 and 3:4
 * crosses. False (message in why: the shapes accepted) when it does not
 * fit. */
bool env_layout_infer(int width, int height, env_layout_t requested, env_layout_t *layout, char *why, size_t size);

typedef struct env_desc_t {
    const char *path;    /* EXR, Radiance HDR, or anything img_read reads */
    env_layout_t layout; /* ENV_AUTO: from the shape */
    int max_size;        /* the largest side kept (halved until it fits); 0 = 8192 */
} env_desc_t;

/* An environment image in one layout, checked: RGB, finite, not negative. */
typedef struct env_image_t {
    img_t img;           /* 3 channels */
    env_layout_t layout; /* never ENV_AUTO */
    int negatives;       /* texels with a negative channel, clamped to 0 */
    int halvings;        /* times it was halved to fit max_size */
} env_image_t;

/* Reads and checks an environment. Refuses (false, message logged: what,
 * which file, how to fix) a missing or unreadable file, a shape that fits
 * no layout, and NaN or infinite texels (with their count). Negative
 * texels are clamped to 0 and counted, a grey image is made RGB, an image
 * larger than max_size is halved until it fits; each is logged. */
bool env_load(env_image_t *env, const env_desc_t *desc);
/* The same checks on an image already in memory (copied). */
bool env_from_image(env_image_t *env, const img_t *img, env_layout_t layout, const char *what, int max_size);
void env_free(env_image_t *env);

/* An image's first three channels bilinearly interpolated at pixel
 * coordinates (x, y) (pixel centres at + 0.5; x = u * width, y = v *
 * height), within its pixel rectangle [x0, x1) x [y0, y1): wrapping around
 * in x when wrap_x (a lat-long map's u), clamped to the rectangle
 * otherwise. */
void env_bilinear(const img_t *img, float x, float y, int x0, int y0, int x1, int y1, bool wrap_x, vec3 out);

/* The shipped environments: assets/env/<name>.exr, lat-long. */
#define ENV_SHIPPED_COUNT 5
extern const char *const env_shipped[ENV_SHIPPED_COUNT]; /* the first is the default */

/* The environment a lab shows: the --env file (in the layout --env-layout
 * names, or its shape says), else the shipped map that the lab's enum
 * parameter `param` picks (items in env_shipped's order); read by
 * env_load with max_size. False, with the message logged, when it cannot
 * be used. */
struct app_t;
bool env_load_for_lab(const struct app_t *app, const char *param, int max_size, env_image_t *env);

/* ---- display (env.c, common/shaders/env_display.glsl) ------------------------ */

typedef enum env_tonemap_t {
    ENV_TONEMAP_CLAMP,
    ENV_TONEMAP_REINHARD,
    ENV_TONEMAP_FILMIC,
    ENV_TONEMAP_NONE, /* radiance times 2^exposure, no tone map, no gamma: for float targets that keep radiance */
    ENV_TONEMAP_COUNT
} env_tonemap_t;

/* Radiance to display value, exactly as env_display.glsl does it: times
 * 2^exposure, the tone map, then the display's gamma (1/2.2); with
 * ENV_TONEMAP_NONE only the exposure. */
void env_display(const vec3 radiance, float exposure, env_tonemap_t tonemap, vec3 out);
/* Sets env_display.glsl's uniforms u_exposure and u_tonemap on shd. */
void env_display_uniforms(const shd_t *shd, float exposure, env_tonemap_t tonemap);

/* ---- cube maps on the GPU (env.c) ------------------------------------------- */

/* A float cube map (GL_RGBA32F, alpha 1) of six RGB face images (GL order,
 * each N x N, rows as tex_read gives them), mip-mapped, linearly filtered.
 * The caller's texture bindings and pixel-store state are kept. */
bool env_cube_upload(tex_t *cube, const img_t faces[6]);
/* The same with the mip levels given: levels[k] the six faces of level k
 * (face size N >> k), `count` of them; the chain ends there
 * (GL_TEXTURE_MAX_LEVEL = count - 1). A prefiltered chain (lab 11's
 * glossy levels) is uploaded so. */
bool env_cube_upload_levels(tex_t *cube, const img_t (*levels)[6], int count);

/* The sky box: draws the cube map behind everything, through the camera's
 * inverse view-projection, shown as env_display does. The depth test
 * passes only where nothing was drawn (the far plane); depth is not
 * written. Seamless cube filtering is on while it draws (unless seams);
 * the GL state it
 * changes (depth test, function and mask, the texture unit) is restored. */
typedef struct env_sky_t {
    shd_t prog;
} env_sky_t;
typedef struct env_sky_draw_t {
    const tex_t *cube;
    const float *inv_view_proj; /* mat4 */
    float exposure;             /* EV */
    env_tonemap_t tonemap;
    float lod;  /* mip level shown; 0 = full resolution */
    int unit;   /* texture unit the cube is bound to while drawing; 0 = unit 0 */
    bool seams; /* leave seamless filtering off, to show the seams it removes */
} env_sky_draw_t;
/* Builds the sky's program from dirs (the lab's search path). */
bool env_sky_create(env_sky_t *sky, const char *const dirs[SHD_MAX_DIRS]);
void env_sky_draw(const env_sky_t *sky, const env_sky_draw_t *draw);
void env_sky_destroy(env_sky_t *sky);

/* The environment as a 2D float texture (GL_RGB32F, linear; a lat-long
 * map wraps around in u, every layout clamps in v). */
bool env_texture(tex_t *tex, const env_image_t *env);
/* A new cube map (GL_RGBA32F, mip-mapped) of face size `size`, rendered
 * by `prog` (as env_convert.frag: u_source, the source bound to unit 0,
 * and u_layout) from a source texture of that layout. */
bool env_convert_cube(const tex_t *source, env_layout_t layout, const shd_t *prog, int size, tex_t *cube);

/* Renders the six faces of `cube` (level 0, then its mips are generated)
 * with `prog`: a fragment program run over each face with the uniform
 * u_face (0..5) and v_uv in [0, 1]^2 being (s, t) on the face. The caller
 * binds its inputs first. The framebuffer, viewport and the tests it
 * turns off are restored. The cube must be colour-renderable (RGBA). */
bool env_render_faces(tex_t *cube, const shd_t *prog);

/* ---- mappings: lab 08's answers (library shadelab_env) ----------------------- */

/* Lat-long: direction (unit) to (u, v) in [0, 1]^2, and back. */
void env_dir_to_latlong(const vec3 d, vec2 uv);
void env_latlong_to_dir(const vec2 uv, vec3 d);
/* Mirror ball: direction to (u, v) in the inscribed disc, and back (a
 * point outside the disc gives false). */
void env_dir_to_ball(const vec3 d, vec2 uv);
bool env_ball_to_dir(const vec2 uv, vec3 d);
/* Angular map: the same for Debevec's layout. */
void env_dir_to_angular(const vec3 d, vec2 uv);
bool env_angular_to_dir(const vec2 uv, vec3 d);
/* Cube map: the face (0..5, GL order) and (s, t) in [0, 1]^2 of a
 * direction (any length but zero); and the unit direction through (s, t)
 * of a face. */
int env_cube_face(const vec3 d, vec2 st);
void env_cube_dir(int face, const vec2 st, vec3 d);
/* The exact solid angle of texel (x, y) of a size x size face (any face,
 * either row order: it is symmetric). */
double env_texel_solid_angle(int size, int x, int y);
/* Six N x N face images (GL order, allocated by the caller) resampled from
 * a lat-long image: lab 08's latlong_to_cube(). */
void env_latlong_to_cube(const img_t *latlong, int size, img_t faces[6]);
/* A cross's pixel for (face, s, t), as (u, v) of the cross image. */
void env_cross_uv(env_layout_t cross, int face, const vec2 st, vec2 uv);

/* The environment's radiance in direction d, bilinearly interpolated in
 * its own layout (lat-long wraps in u). */
void env_lookup(const env_image_t *env, const vec3 d, vec3 out);
/* The radiance in direction d (any length but zero) of six N x N face
 * images (GL order, rows as tex_read gives them: row 0 at t = 1),
 * bilinearly within the face it falls on. */
void env_faces_lookup(const img_t faces[6], const vec3 d, vec3 out);
/* A float cube map of face size `size` whose radiance is d * 0.5 + 0.5
 * for the unit direction d through each texel centre: what a shader looks
 * up in it says which direction it looked along (the graded tests' probe
 * of reflection and refraction). */
bool env_direction_cube(int size, tex_t *cube);
/* Fills six N x N face images (GL order, rows as tex_read gives them) from
 * the environment: each texel centre's direction looked up. faces[k] are
 * allocated here. */
bool env_to_cube(const env_image_t *env, int size, img_t faces[6]);
/* The environment as a float cube map of face size `size`, mip-mapped:
 * lat-long, mirror-ball and angular maps converted on the GPU
 * (env_convert.frag, with the env_map.glsl that dirs finds first), crosses
 * on the CPU (env_to_cube). */
bool env_make_cube(const env_image_t *env, int size, const char *const dirs[SHD_MAX_DIRS], tex_t *cube);
/* The environment a lab shows (env_load_for_lab with `param`, at most
 * max_size wide) and its cube of face size `size` (env_make_cube along the
 * lab's shader path). On failure (false, message logged) *env and *cube are
 * left as they were; on success the old ones are freed and replaced. */
bool env_lab_cube(struct app_t *app, const char *param, int max_size, int size, env_image_t *env, tex_t *cube);

#ifdef __cplusplus
}
#endif
#endif
