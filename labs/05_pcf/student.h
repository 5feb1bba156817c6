/* Lab 05 — percentage-closer filtering: the C half of your work (the
 * filters themselves are in shaders/pcf.glsl). */
#ifndef LAB05_STUDENT_H
#define LAB05_STUDENT_H

/* Configures a GL sampler object for hardware PCF: depth comparison
 * (GL_TEXTURE_COMPARE_MODE = GL_COMPARE_REF_TO_TEXTURE, GL_TEXTURE_COMPARE_FUNC
 * = GL_LEQUAL: 1 where the reference is not farther than the stored depth)
 * and linear filtering (GL_LINEAR for minification and magnification), so
 * that one texture() through a sampler2DShadow returns the bilinear
 * weighting of the 2x2 comparisons around the lookup. The lab binds the
 * shadow map through this sampler for u_shadow_cmp. */
void configure_compare_sampler(unsigned sampler);

#endif
