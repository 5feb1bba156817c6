/* Lab 08 — what lab.c exposes to the graded tests' producers (not student code). */
#ifndef LAB08_LAB_H
#define LAB08_LAB_H

#include "shadelab/tex.h"
#include "student.h"
#include "world.h"

/* The cube map the lab built last (from the student's code). */
const tex_t *lab08_cube(void);

#endif
