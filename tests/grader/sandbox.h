/* sandbox — runs untrusted code: a submission's build, and the lab
 * processes ("producers") that run student code for the graded tests.
 *
 * A run is a program started in a process tree of its own that ends with the
 * run: when the program exits, times out or is killed, every process it left
 * behind is killed too (detached, setsid-ed and double-forked ones included).
 * Each run gets limits (CPU and wall-clock time, memory, address space, file
 * size, processes, open files), a working directory that is the only place it may
 * write, and only pipes to talk back on (stdout+stderr, and optionally a data
 * channel on fd 3). What it can do is enforced by the kernel, with what the
 * machine offers:
 *
 *   - as root: the program runs as an unprivileged user of its own (a uid
 *     from SHADELAB_SANDBOX_UID_BASE, default 2100000000, one per concurrent
 *     run), so it can signal, trace and write nothing of anyone else's, and
 *     the process limit counts its processes alone; after the run every
 *     process of that uid is killed.
 *   - Landlock (Linux >= 5.13, unprivileged): the program may read only the
 *     system's directories and the paths it is given, and write only its
 *     working directory (and the paths given as writable); with ABI >= 4 it
 *     cannot open TCP connections, with ABI >= 6 it cannot signal processes
 *     outside the sandbox.
 *   - always: a supervisor process that is a child subreaper, so that
 *     orphans of the run become its children and are killed, and
 *     PR_SET_NO_NEW_PRIVS, so that no setuid program gains privileges.
 *
 * Only libc and Linux headers are used, so the grader builds with a bare
 * compiler. */
#ifndef SHADELAB_SANDBOX_H
#define SHADELAB_SANDBOX_H

#include <stdbool.h>
#include <stddef.h>

typedef struct sandbox_desc_t {
    const char *const *argv;        /* argv[0]: the program's path (PATH is not searched) */
    const char *const *env;         /* its whole environment, NULL-terminated (NULL: empty) */
    const char *workdir;            /* its working directory: exists, writable by the run */
    const char *const *read_paths;  /* also readable (and executable), besides the system's directories */
    const char *const *write_paths; /* also writable */
    double cpu_seconds;             /* CPU time of each of its processes; 0: 10 */
    double wall_seconds;            /* wall-clock time of the run; 0: 4 * cpu + 5 */
    size_t memory;                  /* private writable memory (heap, anonymous maps) per process, bytes; 0: 512 MiB */
    size_t address_space;           /* virtual address space per process, bytes; 0: 4 GiB */
    size_t file_size;               /* the largest file it may write, bytes; 0: 64 MiB */
    int processes;                  /* processes and threads at once; 0: 64 */
    const void *input;              /* its standard input, then end of file (NULL: /dev/null) */
    size_t input_size;
    size_t output_limit; /* bytes of stdout+stderr kept; 0: 1 MiB */
    size_t data_limit;   /* bytes kept from fd 3; 0: fd 3 is not opened */
    /* A directory the runs of one grading share for caches (a shader cache):
     * writable by all (mode 1777) when runs have users of their own. Each
     * run's user gets a subdirectory of its own there, u<uid> (made on first
     * use, mode 0700), as XDG_CACHE_HOME; NULL: none. */
    const char *cache_dir;
} sandbox_desc_t;

typedef enum sandbox_end_t {
    SANDBOX_EXITED,      /* code: the exit status */
    SANDBOX_SIGNALED,    /* code: the signal */
    SANDBOX_CPU_LIMIT,   /* it used up its CPU time */
    SANDBOX_WALL_LIMIT,  /* it ran out of wall-clock time */
    SANDBOX_EXEC_FAILED, /* the program could not be started: see error */
    SANDBOX_ERROR,       /* the sandbox itself failed: see error */
} sandbox_end_t;

typedef struct sandbox_result_t {
    sandbox_end_t end;
    int code;
    double cpu_seconds, wall_seconds; /* of the whole tree */
    char *output;                     /* stdout and stderr as they came, NUL-terminated */
    size_t output_size;
    bool output_truncated;
    char *data; /* what came on fd 3 */
    size_t data_size;
    bool data_truncated;
    int leftovers;   /* processes still there when the program had ended (all killed) */
    char error[512]; /* why, for SANDBOX_EXEC_FAILED and SANDBOX_ERROR */
} sandbox_result_t;

/* What this machine gives the sandbox. */
typedef struct sandbox_caps_t {
    bool separate_user; /* running as root: runs get a uid of their own */
    int landlock;       /* Landlock ABI version, 0 when there is none */
} sandbox_caps_t;

sandbox_caps_t sandbox_caps(void);

/* One line saying what the caps mean for a report ("own user, Landlock 7"),
 * and, when something is missing, what that leaves open. */
void sandbox_describe_caps(sandbox_caps_t caps, char *out, size_t size);

/* Runs the program; false only for SANDBOX_ERROR (r->error says why). The
 * result's buffers are the caller's: sandbox_result_free. */
bool sandbox_run(const sandbox_desc_t *desc, sandbox_result_t *r);
void sandbox_result_free(sandbox_result_t *r);

/* "exited with status 3", "was killed by signal 11 (Segmentation fault)",
 * "used up its 3 s of CPU time", ... */
void sandbox_describe_end(const sandbox_result_t *r, const sandbox_desc_t *desc, char *out, size_t size);

/* Kills every process of every sandbox user whose slot no run holds (root
 * only; else a no-op): for callers that stopped a run's caller (a test
 * killed on its timeout) before its supervisor could clean up. Users of runs
 * still going (another grader's) are left to their supervisors. Returns the
 * number of users that had processes. */
int sandbox_sweep_all(void);

/* Kills every child of the calling process and their descendants, and reaps
 * them: for a caller that is a child subreaper, once the programs it ran
 * have ended (what is left are orphans). Returns how many were alive. */
int sandbox_kill_children(void);

#endif
