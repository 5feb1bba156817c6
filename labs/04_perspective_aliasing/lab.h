/* Lab 04 — what lab.c exposes to the graded tests' producers (not student code). */
#ifndef LAB04_LAB_H
#define LAB04_LAB_H

#include "student.h"
#include "world.h"

#endif
