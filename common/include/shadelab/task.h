/* task — a long computation split over threads, with its progress shown.
 *
 * The bakes of the labs (irradiance maps, ambient occlusion, transfer
 * vectors, probes) run through task_run: the items are handed out in
 * chunks to worker threads; the calling thread waits, draws a progress bar
 * in the terminal (when stderr is one) and calls the caller's `progress`
 * callback, which a lab uses to show the same bar in its window. */
#ifndef SHADELAB_TASK_H
#define SHADELAB_TASK_H

#include <stdbool.h>

#ifdef __cplusplus
extern "C" {
#endif

#define TASK_MAX_THREADS 64

/* Items [begin, end) of the job, on some worker thread. */
typedef void (*task_fn)(void *user, int begin, int end);

typedef struct task_desc_t {
    const char *label; /* what is computed, for the bar: "irradiance map" */
    int count;         /* items, 0 .. INT_MAX / 2 */
    task_fn fn;
    void *user;
    int threads; /* workers; 0 = task_threads(0) */
    int chunk;   /* items per grab; 0 = about 64 grabs per thread */
    bool quiet;  /* no bar in the terminal */
    /* Called on the calling thread every ~50 ms while the workers run, and
     * once at the end with done = 1 (fraction of items finished, 0..1). */
    void (*progress)(void *progress_user, const char *label, float done);
    void *progress_user;
} task_desc_t;

/* Runs the job to the end. The time it took and the threads used come back
 * where the pointers are not NULL. False (message logged) when no thread
 * could be started; one that fails to start leaves its share to the
 * others. */
bool task_run(const task_desc_t *desc, double *seconds, int *threads_used);

/* The number of threads for a request: `requested` when > 0 (at most
 * TASK_MAX_THREADS), else the machine's online processors. */
int task_threads(int requested);

#ifdef __cplusplus
}
#endif
#endif
