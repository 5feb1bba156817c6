/* Lab 08 — environment maps: reference solution. The steps are the kit's
 * own (library shadelab_env, common/src/env_reference.c), which the labs
 * after this one link. */
#include "student.h"

#include "shadelab/env.h"

void dir_to_latlong(const vec3 d, vec2 uv) { env_dir_to_latlong(d, uv); }
void latlong_to_dir(const vec2 uv, vec3 d) { env_latlong_to_dir(uv, d); }
void dir_to_ball(const vec3 d, vec2 uv) { env_dir_to_ball(d, uv); }
bool ball_to_dir(const vec2 uv, vec3 d) { return env_ball_to_dir(uv, d); }
int cube_face(const vec3 d, vec2 st) { return env_cube_face(d, st); }
void cube_dir(int face, const vec2 st, vec3 d) { env_cube_dir(face, st, d); }

void latlong_to_cube(const img_t *latlong, int size, img_t faces[6]) {
    env_image_t env = {.img = *latlong, .layout = ENV_LATLONG};
    img_t made[6];
    if (!env_to_cube(&env, size, made)) return;
    for (int f = 0; f < 6; f++) {
        for (int i = 0; i < size * size * 3; i++) faces[f].data[i] = made[f].data[i];
        img_free(&made[f]);
    }
}

double cube_texel_solid_angle(int size, int x, int y) { return env_texel_solid_angle(size, x, y); }
