/* task — a job over threads with a progress bar (task.h). */
#include <limits.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <time.h>
#include <unistd.h>

#include "shadelab/log.h"
#include "shadelab/task.h"

typedef struct job_t {
    const task_desc_t *desc;
    int chunk;
    atomic_int next; /* the first item not yet handed out */
    atomic_int done; /* items finished */
} job_t;

static double now_seconds(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static void *worker(void *arg) {
    job_t *job = arg;
    const task_desc_t *d = job->desc;
    for (;;) {
        int begin = atomic_fetch_add(&job->next, job->chunk);
        if (begin >= d->count) break;
        int end = begin + job->chunk < d->count ? begin + job->chunk : d->count;
        d->fn(d->user, begin, end);
        atomic_fetch_add(&job->done, end - begin);
    }
    return NULL;
}

int task_threads(int requested) {
    if (requested > 0) return requested < TASK_MAX_THREADS ? requested : TASK_MAX_THREADS;
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    return n < 1 ? 1 : n > TASK_MAX_THREADS ? TASK_MAX_THREADS : (int)n;
}

static void draw_bar(const char *label, float done, double elapsed) {
    char bar[31];
    int filled = (int)(done * 30.0f + 0.5f);
    for (int k = 0; k < 30; k++) bar[k] = k < filled ? '#' : '.';
    bar[30] = 0;
    fprintf(stderr, "\r%s [%s] %3d%%  %.1f s", label ? label : "working", bar, (int)(done * 100.0f + 0.5f), elapsed);
    fflush(stderr);
}

bool task_run(const task_desc_t *desc, double *seconds, int *threads_used) {
    double t0 = now_seconds();
    if (desc->count < 0 || desc->count > INT_MAX / 2) { /* the counter below must not wrap */
        log_error("%s: %d items: a job has 0 to %d", desc->label ? desc->label : "task", desc->count, INT_MAX / 2);
        return false;
    }
    int threads = task_threads(desc->threads);
    if (threads > desc->count) threads = desc->count > 0 ? desc->count : 1;
    job_t job = {.desc = desc};
    job.chunk = desc->chunk > 0 ? desc->chunk : desc->count / (threads * 64);
    if (job.chunk < 1) job.chunk = 1;
    if (job.chunk > desc->count / 2 + 1) job.chunk = desc->count / 2 + 1; /* next + chunk stays below INT_MAX */
    atomic_init(&job.next, 0);
    atomic_init(&job.done, 0);
    pthread_t ids[TASK_MAX_THREADS];
    int started = 0;
    for (int k = 0; k < threads && desc->count > 0; k++)
        if (pthread_create(&ids[started], NULL, worker, &job) == 0) started++;
    if (desc->count > 0 && started == 0) {
        log_error("%s: no thread could be started (out of resources?); try fewer threads",
                  desc->label ? desc->label : "task");
        return false;
    }
    bool bar = !desc->quiet && isatty(STDERR_FILENO);
    double shown = t0; /* the bar and the callback every 50 ms; a short job never waits that long */
    while (atomic_load(&job.done) < desc->count) {
        nanosleep(&(struct timespec){0, 1000 * 1000}, NULL);
        if (now_seconds() - shown < 0.05) continue;
        shown = now_seconds();
        float done = (float)atomic_load(&job.done) / (float)desc->count;
        if (bar) draw_bar(desc->label, done, shown - t0);
        if (desc->progress) desc->progress(desc->progress_user, desc->label, done);
    }
    for (int k = 0; k < started; k++) pthread_join(ids[k], NULL);
    double elapsed = now_seconds() - t0;
    if (bar) {
        draw_bar(desc->label, 1.0f, elapsed);
        fputc('\n', stderr);
    }
    if (desc->progress) desc->progress(desc->progress_user, desc->label, 1.0f);
    if (seconds) *seconds = elapsed;
    if (threads_used) *threads_used = started;
    return true;
}
