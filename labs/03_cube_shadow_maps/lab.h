/* Lab 03 — what lab.c exposes to the graded tests' producers (not student code). */
#ifndef LAB03_LAB_H
#define LAB03_LAB_H

#include "student.h"
#include "world.h"
#include "shadelab/tex.h"

/* The cube map of the last frame's depth pass (six passes or one layered
 * pass, as the parameter passes says). */
const tex_t *lab03_cube_map(void);

#endif
