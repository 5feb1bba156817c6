/* Lab 04 — what lab.c exposes to the graded tests' producers (not student code). */
#ifndef LAB04_LAB_H
#define LAB04_LAB_H

#include "student.h"
#include "world.h"

/* The light maps of the last frame: how many (1 unless cascades), each
 * one's projection * view, and the far distance of its slice. */
int lab04_light_maps(mat4 view_proj[4], float split_far[4]);

#endif
