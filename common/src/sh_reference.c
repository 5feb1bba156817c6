/* sh_reference — the kit's part of lab 11's answers (library shadelab_sh):
 * a lat-long image as texels with each row's exact solid angle, and the
 * irradiance's coefficients band by band. The steps they build on (the
 * cube's texels, the projection, the quadratic form, the brute force, the
 * Phong prefilter, the clamped cosine's bands) are lab 11's solution itself,
 * solutions/11_irradiance_maps/student.c, compiled into the same library
 * with sh_ names (common/CMakeLists.txt). The conventions are sh.h's and
 * env.h's. */
#include <math.h>

#include "shadelab/env.h"
#include "shadelab/sh.h"

void sh_texels_from_latlong(const img_t *latlong, sh_texels_t *t) {
    const int w = latlong->width, h = latlong->height;
    const double pi = 3.14159265358979323846;
    int k = 0;
    for (int y = 0; y < h; y++) {
        /* Row y spans polar angles y pi / h .. (y + 1) pi / h. */
        double dw = (2.0 * pi / w) * (cos(pi * y / h) - cos(pi * (y + 1) / h));
        for (int x = 0; x < w && k < t->count; x++, k++) {
            vec3 d;
            env_latlong_to_dir((vec2){((float)x + 0.5f) / (float)w, ((float)y + 0.5f) / (float)h}, d);
            const float *l = img_px(latlong, x, y);
            int g = latlong->channels > 1 ? 1 : 0, b = latlong->channels > 2 ? 2 : 0;
            t->x[k] = d[0], t->y[k] = d[1], t->z[k] = d[2];
            t->r[k] = (float)(l[0] * dw), t->g[k] = (float)(l[g] * dw), t->b[k] = (float)(l[b] * dw);
        }
    }
}

void sh_irradiance_coeffs(const sh_rgb_t *l, sh_rgb_t *e) {
    *e = *l;
    for (int band = 0; band < SH_MAX_BANDS; band++) {
        float a = band < l->bands ? sh_cosine_band(band) : 0.0f;
        for (int m = -band; m <= band; m++)
            for (int c = 0; c < 3; c++) e->c[SH_INDEX(band, m)][c] *= a;
    }
}
