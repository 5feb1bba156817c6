/* Lab 03 — what lab.c exposes to the graded tests' producers (not student code). */
#ifndef LAB03_LAB_H
#define LAB03_LAB_H

#include "student.h"
#include "world.h"

#endif
