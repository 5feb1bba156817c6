/* Lab 05 — percentage-closer filtering: your C code (see student.h). */
#include "student.h"

#include "shadelab/gl.h"

void configure_compare_sampler(unsigned sampler) {
    (void)sampler;
    /* TODO(lab): the sampler parameters hardware PCF relies on (student.h). */
}
