/* Lab 07 — what lab.c exposes to the graded tests' producers (not student code). */
#ifndef LAB07_LAB_H
#define LAB07_LAB_H

#include "student.h"
#include "world.h"

#endif
