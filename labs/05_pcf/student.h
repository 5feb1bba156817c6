/* Lab 05 — percentage-closer filtering: the C half of your work (the
 * filters themselves are in shaders/pcf.glsl). */
#ifndef LAB05_STUDENT_H
#define LAB05_STUDENT_H

/* Configures a GL sampler object for hardware PCF. The lab binds the shadow
 * map (a depth texture of a single level, no mipmaps) through this sampler
 * for u_shadow_cmp, a sampler2DShadow; one texture() through it must then
 * return the bilinear weighting of the 2x2 comparisons around the lookup,
 * each comparison 1 where the reference depth is not farther than the
 * stored depth (lit) and 0 where it is. Set every parameter that relies on
 * — whether and how the sampler compares, and how it filters when
 * minifying and when magnifying — whatever the sampler held before. The
 * wrap modes and the border colour (outside the map is lit) are the lab's:
 * it sets them before this call. */
void configure_compare_sampler(unsigned sampler);

#endif
