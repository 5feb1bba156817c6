/* oracle — ground truth and comparisons shared by the judges (judge.h).
 *
 * Oracles are computed by the judge, independently of the lab's solution and
 * of the student's code: shadow masks and volume counts by ray casting the
 * world's triangles (Embree) from the judge's own depth or eye rays, image
 * checks by comparing with references rendered from solutions/ (the second
 * line). What they check comes from the producer (judge_render). Every
 * failed comparison writes expected / actual / difference PNGs into
 * $SHADELAB_REPORT_DIR so the report can point at them. */
#ifndef SHADELAB_ORACLE_H
#define SHADELAB_ORACLE_H

#include <stdbool.h>

#include "shadelab/app.h"
#include "shadelab/img.h"

typedef struct oracle_light_t {
    bool directional;
    vec3 dir_or_pos; /* towards the light (directional) or its position */
} oracle_light_t;

static inline oracle_light_t oracle_light(bool directional, const vec3 dir_or_pos) {
    oracle_light_t l = {directional, {dir_or_pos[0], dir_or_pos[1], dir_or_pos[2]}};
    return l;
}

/* Ray-cast shadow mask over the depth buffer of the last frame: 1 = lit,
 * 0 = shadowed, -1 = background (depth 1): rt_shadow_mask() over the
 * scene's visible triangles. */
bool oracle_shadow_mask(const app_t *app, const img_t *depth, oracle_light_t light, img_t *out);

/* 1 where the visible surface faces the light (its triangle's geometric
 * normal has a positive dot product with the direction to the light), 0
 * where it faces away, -1 for background. From rays cast through each
 * pixel's centre, independent of the lab's normals. */
bool oracle_facing_mask(const app_t *app, const img_t *depth, oracle_light_t light, img_t *out);

/* Shadow-volume counts from their definition: for the eye ray through
 * each pixel's centre, the visible point p (first hit against every
 * visible triangle), then the number of the casters' light-facing
 * triangles the segment from p to the light crosses — the number of times
 * that segment enters a closed caster, i.e. how many volumes (counted with
 * multiplicity, as the stencil counts them) hold p. -1 where the ray sees
 * nothing. *eye_count gets the same count for the eye itself (z-pass
 * assumes 0). */
bool oracle_volume_counts(const app_t *app, oracle_light_t light, int width, int height, img_t *out, int *eye_count);

/* The visible point of every pixel (world position, 3 channels; NaN where
 * the eye ray through the pixel's centre sees nothing), from ray casting
 * the scene: independent of any projection's far plane. */
bool oracle_visible_points(const app_t *app, int width, int height, img_t *out);

/* The same count at single points: a counter over the scene's visible
 * casters (only the one with index `only` among them, in scene order, or
 * all with -1), built once and asked many times. */
typedef struct oracle_counter_t oracle_counter_t;
oracle_counter_t *oracle_counter_create(const app_t *app, int only);
int oracle_counter_at(oracle_counter_t *counter, oracle_light_t light, const vec3 p);
void oracle_counter_destroy(oracle_counter_t *counter);

/* 1 where a pixel lies within `radius` pixels of a change in `truth` (a
 * true shadow edge or a silhouette against the background), else 0. */
void oracle_edge_band(const img_t *truth, int radius, img_t *band);

typedef struct mask_stats_t {
    int compared; /* pixels outside the band and not background */
    int agree;
    int wrongly_shadowed, wrongly_lit;
    int shadowed;          /* of the compared, those the truth has in shadow */
    double agreement;      /* agree / compared */
    double shadowed_found; /* of the shadowed, the fraction the mask has in shadow (1 when there are none) */
} mask_stats_t;

/* Whether a mask comparison found the shadows and not only the light: at
 * least `min_shadowed` of the compared pixels are in shadow in truth, and
 * the mask has at least `found` of them in shadow. Mask tests require it
 * too, so that a mask that is lit everywhere earns nothing. */
bool oracle_found_shadows(const mask_stats_t *s, double min_shadowed, double found);
#define ORACLE_SHADOWS_FOUND 0.9 /* the `found` the mask tests ask for */

/* Compares a rendered mask (channel 0, > 0.5 = lit) with the truth outside
 * the band; writes report images named `name` when agreement < required or
 * fewer than ORACLE_SHADOWS_FOUND of the shadowed pixels are found. */
mask_stats_t oracle_compare_mask(const img_t *truth, const img_t *band, const img_t *actual, double required,
                                 const char *name);

/* The whole check of a lab's "shadow_mask" view: renders it, ray-casts the
 * truth for `light`, leaves out a band of `band` pixels around true edges,
 * compares, and writes report images `name`_* when below `required`. */
mask_stats_t oracle_check_mask(app_t *app, oracle_light_t light, int band, double required, const char *name);

/* The same check of a mask already rendered (the lab's shadow_mask view at
 * app's size, camera and parameters). */
mask_stats_t oracle_check_mask_image(app_t *app, const img_t *mask, oracle_light_t light, int band, double required,
                                     const char *name);

/* As oracle_check_mask, with the truth from oracle_volume_counts (lit
 * where no volume holds the visible point): exact surface points from eye
 * rays instead of the depth buffer, so thin casters in a large scene keep
 * their shadows (the depth-based mask's ray offset grows with the scene). */
mask_stats_t oracle_check_volume_mask(app_t *app, oracle_light_t light, int band, double required, const char *name);

/* Compares a rendered image with tests/golden/<lab>/<golden_name>.png (the
 * window's R/D keys look for <preset>__<view>.png there too): passes when
 * at most `max_fraction` of pixels differ by more than `threshold`. With
 * SHADELAB_UPDATE_GOLDEN=1 in the environment it writes the golden instead.
 * Returns the fraction of differing pixels (or 1 when the golden is missing)
 * and fills `message`; report images are named after report_name. */
double oracle_golden(const char *golden_dir, const char *golden_name, const char *report_name, const img_t *actual,
                     double threshold, char *message, int message_size);

/* Writes <report dir>/<name>_<suffix>.png (no-op without a report dir). */
void report_image(const char *name, const char *suffix, const img_t *img);
/* Where report_image writes name's image `suffix`, for messages (one of
 * four buffers, reused in turn). */
const char *report_path(const char *name, const char *suffix);

#endif
