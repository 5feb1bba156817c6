/* Lab 11 — the producer of the graded tests (see tests/common/producer.h). */
#include "lab.h"
#include "producer.h"

static void nothing_case(prod_t *p) { (void)p; }
PRODUCER_CASES({"nothing", nothing_case});
