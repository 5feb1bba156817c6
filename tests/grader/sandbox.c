/* sandbox — see sandbox.h. */
#define _GNU_SOURCE
#include "sandbox.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <grp.h>
#include <math.h>
#include <poll.h>
#include <signal.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#define MAX_SLOTS        256          /* concurrent runs as root, each with a uid of its own */
#define DEFAULT_UID_BASE 2100000000UL /* far above Debian's ranges for people (1000-59999) and systemd's */

static double now(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static void set_error(char *out, size_t size, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static void set_error(char *out, size_t size, const char *fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(out, size, fmt, ap);
    va_end(ap);
}

/* ---------------------------------------------------------------- Landlock
 * The kernel's ABI, declared here because Debian 12's headers stop at ABI 2
 * while kernels offer more (the values are fixed by the kernel's UAPI). */

#ifndef SYS_landlock_create_ruleset
#define SYS_landlock_create_ruleset 444
#define SYS_landlock_add_rule       445
#define SYS_landlock_restrict_self  446
#endif

enum {
    LL_FS_EXECUTE = 1 << 0,
    LL_FS_WRITE_FILE = 1 << 1,
    LL_FS_READ_FILE = 1 << 2,
    LL_FS_READ_DIR = 1 << 3,
    LL_FS_REMOVE_DIR = 1 << 4,
    LL_FS_REMOVE_FILE = 1 << 5,
    LL_FS_MAKE_CHAR = 1 << 6,
    LL_FS_MAKE_DIR = 1 << 7,
    LL_FS_MAKE_REG = 1 << 8,
    LL_FS_MAKE_SOCK = 1 << 9,
    LL_FS_MAKE_FIFO = 1 << 10,
    LL_FS_MAKE_BLOCK = 1 << 11,
    LL_FS_MAKE_SYM = 1 << 12,
    LL_FS_REFER = 1 << 13,     /* ABI 2 */
    LL_FS_TRUNCATE = 1 << 14,  /* ABI 3 */
    LL_FS_IOCTL_DEV = 1 << 15, /* ABI 5 */
    LL_NET_BIND_TCP = 1 << 0,  /* ABI 4 */
    LL_NET_CONNECT_TCP = 1 << 1,
    LL_SCOPE_ABSTRACT_UNIX_SOCKET = 1 << 0, /* ABI 6 */
    LL_SCOPE_SIGNAL = 1 << 1,
    LL_RULE_PATH_BENEATH = 1,
    LL_CREATE_RULESET_VERSION = 1 << 0,
};

struct ll_ruleset_attr {
    uint64_t handled_access_fs;
    uint64_t handled_access_net;
    uint64_t scoped;
};

struct ll_path_beneath_attr {
    uint64_t allowed_access;
    int32_t parent_fd;
} __attribute__((packed));

static int landlock_abi(void) {
    const char *off = getenv("SHADELAB_SANDBOX_LANDLOCK");
    if (off && !strcmp(off, "0")) return 0;
    long v = syscall(SYS_landlock_create_ruleset, NULL, 0, LL_CREATE_RULESET_VERSION);
    return v > 0 ? (int)v : 0;
}

static uint64_t fs_rights(int abi) {
    uint64_t r = (LL_FS_MAKE_SYM << 1) - 1; /* ABI 1: bits 0..12 */
    if (abi >= 2) r |= LL_FS_REFER;
    if (abi >= 3) r |= LL_FS_TRUNCATE;
    if (abi >= 5) r |= LL_FS_IOCTL_DEV;
    return r;
}

/* Allows `rights` beneath path (on the file only, for a file). Paths that
 * do not exist are skipped: the system's list names some that a machine may
 * lack. */
static bool landlock_allow(int ruleset, const char *path, uint64_t rights, char *err, size_t n) {
    int fd = open(path, O_PATH | O_CLOEXEC);
    if (fd < 0)
        return errno == ENOENT || errno == ENOTDIR ? true : (set_error(err, n, "%s: %s", path, strerror(errno)), false);
    struct stat st;
    if (fstat(fd, &st) == 0 && !S_ISDIR(st.st_mode))
        rights &= LL_FS_EXECUTE | LL_FS_WRITE_FILE | LL_FS_READ_FILE | LL_FS_TRUNCATE | LL_FS_IOCTL_DEV;
    struct ll_path_beneath_attr attr = {.allowed_access = rights, .parent_fd = fd};
    bool ok = syscall(SYS_landlock_add_rule, ruleset, LL_RULE_PATH_BENEATH, &attr, 0) == 0;
    if (!ok) set_error(err, n, "Landlock rule for %s: %s", path, strerror(errno));
    close(fd);
    return ok;
}

/* What every program needs to read: libraries, configuration, devices to
 * read from, and the kernel's views of itself (Mesa reads /proc and /sys). */
static const char *const system_read_paths[] = {"/usr",  "/lib", "/lib32", "/lib64", "/libx32", "/bin",
                                                "/sbin", "/etc", "/proc",  "/sys",   "/dev",    NULL};

/* cache: the run's own cache directory (under d->cache_dir), or NULL. */
static bool landlock_apply(int abi, const sandbox_desc_t *d, const char *cache, char *err, size_t n) {
    struct ll_ruleset_attr attr = {.handled_access_fs = fs_rights(abi)};
    size_t attr_size = sizeof attr.handled_access_fs;
    if (abi >= 4) attr.handled_access_net = LL_NET_BIND_TCP | LL_NET_CONNECT_TCP, attr_size += sizeof(uint64_t);
    if (abi >= 6) attr.scoped = LL_SCOPE_ABSTRACT_UNIX_SOCKET | LL_SCOPE_SIGNAL, attr_size += sizeof(uint64_t);
    int rs = (int)syscall(SYS_landlock_create_ruleset, &attr, attr_size, 0);
    if (rs < 0) return set_error(err, n, "Landlock: cannot create a ruleset: %s", strerror(errno)), false;
    const uint64_t read = LL_FS_EXECUTE | LL_FS_READ_FILE | LL_FS_READ_DIR, all = fs_rights(abi);
    bool ok = true;
    for (const char *const *p = system_read_paths; ok && *p; p++) ok = landlock_allow(rs, *p, read, err, n);
    /* Devices are read above; these few are written to as well. */
    for (const char *const *p = (const char *const[]){"/dev/null", "/dev/zero", "/dev/full", NULL}; ok && *p; p++)
        ok = landlock_allow(rs, *p, LL_FS_READ_FILE | LL_FS_WRITE_FILE, err, n);
    for (const char *const *p = d->read_paths; ok && p && *p; p++) ok = landlock_allow(rs, *p, read, err, n);
    for (const char *const *p = d->write_paths; ok && p && *p; p++) ok = landlock_allow(rs, *p, all, err, n);
    if (ok) ok = landlock_allow(rs, d->workdir, all, err, n);
    if (ok && cache) ok = landlock_allow(rs, cache, all, err, n);
    if (ok && syscall(SYS_landlock_restrict_self, rs, 0) != 0)
        ok = false, set_error(err, n, "Landlock: cannot restrict the process: %s", strerror(errno));
    close(rs);
    return ok;
}

/* ---------------------------------------------------------------- users */

static unsigned long uid_base(void);

/* Whether runs get a user of their own: as root, unless turned off, and if
 * this system lets root become such a user (a user namespace may map only
 * some uids): tried once per process, in a child. */
static bool use_separate_user(void) {
    const char *off = getenv("SHADELAB_SANDBOX_USERS");
    if (geteuid() != 0 || (off && !strcmp(off, "0"))) return false;
    static int works = -1;
    if (works < 0) {
        uid_t uid = (uid_t)uid_base();
        pid_t pid = fork();
        if (pid == 0)
            _exit(setgroups(0, NULL) == 0 && setresgid(uid, uid, uid) == 0 && setresuid(uid, uid, uid) == 0 ? 0 : 1);
        int status = 1;
        if (pid > 0) waitpid(pid, &status, 0);
        works = pid > 0 && WIFEXITED(status) && WEXITSTATUS(status) == 0;
        if (!works)
            fprintf(stderr,
                    "shadelab sandbox: warning: this system does not let root become uid %lu, so graded code "
                    "runs as root (set SHADELAB_SANDBOX_UID_BASE to uids it allows)\n",
                    (unsigned long)uid);
    }
    return works;
}

static unsigned long uid_base(void) {
    const char *s = getenv("SHADELAB_SANDBOX_UID_BASE");
    char *end;
    unsigned long v = s && *s ? strtoul(s, &end, 10) : 0;
    return s && *s && !*end && v >= 1000 && v < 4000000000UL ? v : DEFAULT_UID_BASE;
}

/* What /proc says of process `pid` (its directory name): real uid, state
 * letter and parent. False when it is gone. */
static bool proc_info(const char *pid, long *uid, char *state, long *ppid) {
    char path[64], line[256];
    snprintf(path, sizeof path, "/proc/%s/status", pid);
    FILE *f = fopen(path, "re");
    if (!f) return false;
    int found = 0;
    while (found < 3 && fgets(line, sizeof line, f)) {
        if (!strncmp(line, "State:", 6)) *state = line[6 + strspn(line + 6, " \t")], found++;
        if (!strncmp(line, "PPid:", 5)) *ppid = strtol(line + 5, NULL, 10), found++;
        if (!strncmp(line, "Uid:", 4)) *uid = strtol(line + 4, NULL, 10), found++;
    }
    fclose(f);
    return found == 3;
}

/* Calls fn for every living (not zombie) process; returns how many it
 * counted (fn returns 1 for those it counts). */
static int each_process(int (*fn)(pid_t pid, long uid, long ppid, void *user), void *user) {
    DIR *d = opendir("/proc");
    int count = 0;
    for (struct dirent *e; d && (e = readdir(d));) {
        long uid, ppid;
        char state;
        if (e->d_name[0] < '0' || e->d_name[0] > '9' || !proc_info(e->d_name, &uid, &state, &ppid) || state == 'Z')
            continue;
        count += fn((pid_t)atol(e->d_name), uid, ppid, user);
    }
    if (d) closedir(d);
    return count;
}

static int of_user(pid_t pid, long uid, long ppid, void *user) {
    (void)pid, (void)ppid;
    return uid == (long)*(uid_t *)user;
}

/* Kills every process of `uid`: a helper becomes that user and signals
 * everything it may (kill(-1) spares only itself). Returns whether any was
 * alive. */
static bool kill_user(uid_t uid) {
    if (!each_process(of_user, &uid)) return false;
    pid_t pid = fork();
    if (pid == 0) {
        if (setresgid(uid, uid, uid) != 0 || setresuid(uid, uid, uid) != 0) _exit(1);
        for (int i = 0; i < 3 && kill(-1, SIGKILL) == 0; i++) usleep(500);
        _exit(0);
    }
    if (pid > 0) waitpid(pid, NULL, 0);
    return true;
}

/* A slot of the sandbox users: a lock held for the run (by the caller and,
 * through fork, its supervisor, so that a slot stays taken until its
 * processes are gone). Returns the lock's fd, or -1. */
static int slot_acquire(uid_t *uid, char *err, size_t n) {
    char dir[128];
    snprintf(dir, sizeof dir, "/tmp/shadelab-sandbox-%lu", (unsigned long)geteuid());
    struct stat st;
    if (mkdir(dir, 0700) != 0 && errno != EEXIST) return set_error(err, n, "%s: %s", dir, strerror(errno)), -1;
    if (lstat(dir, &st) != 0 || !S_ISDIR(st.st_mode) || st.st_uid != geteuid() || (st.st_mode & 077))
        return set_error(err, n, "%s is not a private directory of this user: remove it", dir), -1;
    for (int slot = 0; slot < MAX_SLOTS; slot++) {
        char path[192];
        snprintf(path, sizeof path, "%s/slot-%d", dir, slot);
        int fd = open(path, O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0600);
        if (fd < 0) return set_error(err, n, "%s: %s", path, strerror(errno)), -1;
        if (flock(fd, LOCK_EX | LOCK_NB) == 0) {
            *uid = (uid_t)(uid_base() + (unsigned long)slot);
            kill_user(*uid); /* a grader that died may have left some */
            return fd;
        }
        close(fd);
    }
    return set_error(err, n, "all %d sandbox slots are in use", MAX_SLOTS), -1;
}

/* Kills what is left under the users of the slots no run holds. A slot whose
 * lock is held belongs to a run still going — another grader's, when several
 * grade at once — whose supervisor sweeps it when the run ends. */
int sandbox_sweep_all(void) {
    if (!use_separate_user()) return 0;
    char dir[128];
    snprintf(dir, sizeof dir, "/tmp/shadelab-sandbox-%lu", (unsigned long)geteuid());
    int found = 0;
    for (int slot = 0; slot < MAX_SLOTS; slot++) {
        char path[192];
        snprintf(path, sizeof path, "%s/slot-%d", dir, slot);
        int fd = open(path, O_RDWR | O_CLOEXEC | O_NOFOLLOW);
        if (fd >= 0 && flock(fd, LOCK_EX | LOCK_NB) != 0) {
            close(fd);
            continue;
        }
        found += kill_user((uid_t)(uid_base() + (unsigned long)slot));
        if (fd >= 0) close(fd);
    }
    return found;
}

/* ---------------------------------------------------------------- descendants */

static int kill_child(pid_t pid, long uid, long ppid, void *user) {
    (void)uid;
    if (ppid != (long)*(pid_t *)user) return 0;
    kill(pid, SIGKILL);
    return 1;
}

/* Kills everything the run left behind and reaps it all. As a subreaper the
 * supervisor inherits every orphan of the run: each round kills its living
 * children, whose own children become its children when they die. Returns
 * how many processes were found alive. */
static int sweep(uid_t uid) {
    int leftovers = 0;
    pid_t self = getpid();
    for (int round = 0; round < 100000; round++) {
        while (waitpid(-1, NULL, WNOHANG) > 0) {
        }
        int alive = each_process(kill_child, &self);
        if (uid && kill_user(uid)) alive++;
        leftovers += alive;
        if (!alive) {
            if (waitpid(-1, NULL, WNOHANG) < 0 && errno == ECHILD) break;
            usleep(1000); /* killed, but not yet a zombie */
        }
    }
    return leftovers;
}

int sandbox_kill_children(void) { return sweep(0); }

/* Closes every descriptor but those in keep (and 0-2). */
static void close_others(const int *keep, int n) {
    DIR *d = opendir("/proc/self/fd");
    int self = d ? dirfd(d) : -1;
    for (struct dirent *e; d && (e = readdir(d));) {
        int fd = atoi(e->d_name);
        bool kept = fd <= 2 || fd == self || e->d_name[0] < '0' || e->d_name[0] > '9';
        for (int i = 0; i < n && !kept; i++) kept = keep[i] == fd;
        if (!kept) close(fd);
    }
    if (d) closedir(d);
}

/* ---------------------------------------------------------------- the run */

typedef struct report_t {
    int end, code, leftovers;
    double cpu, wall;
    char error[512];
} report_t;

typedef struct exec_error_t {
    char stage[64];
    int err;
} exec_error_t;

static void child_fail(int fd, const char *stage) {
    exec_error_t e = {.err = errno};
    snprintf(e.stage, sizeof e.stage, "%s", stage);
    if (write(fd, &e, sizeof e) < 0) {
    }
    _exit(127);
}

/* In the program's process: everything between fork and exec. */
static void child_exec(const sandbox_desc_t *d, int abi, uid_t uid, int in_fd, int out_fd, int data_fd, int err_fd) {
    setsid();
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, NULL);
    for (int s = 1; s < NSIG; s++) signal(s, SIG_DFL);
    /* Up out of the way, then into place; then nothing else stays open. */
    int fds[4] = {in_fd, out_fd, data_fd, err_fd};
    for (int i = 0; i < 4; i++)
        if (fds[i] >= 0 && (fds[i] = fcntl(fds[i], F_DUPFD_CLOEXEC, 100)) < 0) child_fail(err_fd, "fcntl");
    err_fd = fds[3];
    if (dup2(fds[0], 0) < 0 || dup2(fds[1], 1) < 0 || dup2(fds[1], 2) < 0) child_fail(err_fd, "dup2");
    if (fds[2] >= 0 && dup2(fds[2], 3) < 0) child_fail(err_fd, "dup2");
    int keep = fds[2] >= 0 ? 4 : 3;
    if (dup2(err_fd, keep) < 0 || fcntl(keep, F_SETFD, FD_CLOEXEC) < 0) child_fail(err_fd, "dup2");
    err_fd = keep;
    syscall(SYS_close_range, keep + 1, ~0U, 0);

    struct {
        int resource;
        rlim_t value;
    } limits[] = {
        /* Memory is what a process allocates (RLIMIT_DATA: heap and private
         * anonymous maps); the address space only bounds reservations
         * (libraries, a JIT's arenas), far above it. */
        {RLIMIT_DATA, d->memory ? d->memory : (rlim_t)512 << 20},
        {RLIMIT_AS, d->address_space ? d->address_space : (rlim_t)4 << 30},
        {RLIMIT_FSIZE, d->file_size ? d->file_size : (rlim_t)64 << 20},
        {RLIMIT_NOFILE, 256},
        {RLIMIT_CORE, 0},
    };
    for (size_t i = 0; i < sizeof limits / sizeof limits[0]; i++) {
        struct rlimit r = {limits[i].value, limits[i].value};
        if (setrlimit(limits[i].resource, &r) != 0) child_fail(err_fd, "setrlimit");
    }
    /* Whole seconds: SIGXCPU at the soft limit, SIGKILL a second later. */
    rlim_t cpu = (rlim_t)ceil(d->cpu_seconds > 0 ? d->cpu_seconds : 10.0);
    if (setrlimit(RLIMIT_CPU, &(struct rlimit){cpu, cpu + 1}) != 0) child_fail(err_fd, "setrlimit");
    /* RLIMIT_NPROC counts every process and thread of the real user: exact
     * for a sandbox user; for the caller's own user, a ceiling above what
     * it runs already. */
    rlim_t procs = (rlim_t)(d->processes > 0 ? d->processes : 64);
    uid_t me = getuid();
    if (!uid) procs += (rlim_t)each_process(of_user, &me);
    if (setrlimit(RLIMIT_NPROC, &(struct rlimit){procs, procs}) != 0) child_fail(err_fd, "setrlimit");

    if (chdir(d->workdir) != 0) child_fail(err_fd, "chdir");
    if (uid) {
        if (setgroups(0, NULL) != 0 || setresgid(uid, uid, uid) != 0 || setresuid(uid, uid, uid) != 0)
            child_fail(err_fd, "setresuid");
        if (getuid() != uid || geteuid() != uid) child_fail(err_fd, "setresuid");
    }
    umask(022);
    /* A cache of its user's own in the runs' shared cache directory; none
     * when the place is taken by something that is not its own. */
    static const char *const no_env[] = {NULL};
    const char *const *envp = d->env ? d->env : no_env;
    const char *cache_envp[72];
    char cache_home[600], sub[560];
    const char *cache = NULL;
    if (d->cache_dir) {
        struct stat st;
        snprintf(sub, sizeof sub, "%s/u%lu", d->cache_dir, (unsigned long)geteuid());
        if ((mkdir(sub, 0700) == 0 || errno == EEXIST) && lstat(sub, &st) == 0 && S_ISDIR(st.st_mode) &&
            st.st_uid == geteuid() && !(st.st_mode & 077)) {
            int n = 0;
            for (const char *const *e = envp; *e && n < 70; e++)
                if (strncmp(*e, "XDG_CACHE_HOME=", 15)) cache_envp[n++] = *e;
            snprintf(cache_home, sizeof cache_home, "XDG_CACHE_HOME=%s", sub);
            cache_envp[n++] = cache_home;
            cache_envp[n] = NULL;
            envp = cache_envp;
            cache = sub;
        }
    }
    if (prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) != 0) child_fail(err_fd, "no_new_privs");
    if (abi > 0) {
        char why[256];
        if (!landlock_apply(abi, d, cache, why, sizeof why)) {
            errno = EPERM;
            child_fail(err_fd, "landlock");
        }
    }
    execve(d->argv[0], (char *const *)d->argv, (char *const *)envp);
    child_fail(err_fd, "exec");
}

static int pidfd_open_(pid_t pid) { return (int)syscall(SYS_pidfd_open, pid, 0); }

/* CPU seconds the process has used so far (user + system), or -1. */
static double process_cpu(pid_t pid) {
    char path[64], buf[1024];
    snprintf(path, sizeof path, "/proc/%d/stat", (int)pid);
    int fd = open(path, O_RDONLY | O_CLOEXEC);
    ssize_t k = fd >= 0 ? read(fd, buf, sizeof buf - 1) : -1;
    if (fd >= 0) close(fd);
    if (k <= 0) return -1.0;
    buf[k] = '\0';
    char *rp = strrchr(buf, ')');
    unsigned long utime, stime;
    /* After "(comm)": state ppid pgrp session tty tpgid flags minflt cminflt majflt cmajflt utime stime */
    if (!rp || sscanf(rp + 1, " %*c %*d %*d %*d %*d %*d %*u %*u %*u %*u %*u %lu %lu", &utime, &stime) != 2) return -1.0;
    return (double)(utime + stime) / (double)sysconf(_SC_CLK_TCK);
}

/* The supervisor: starts the program, enforces the wall-clock limit, kills
 * what is left, and reports on `report_fd`. Never returns. */
static void supervise(const sandbox_desc_t *d, int abi, uid_t uid, int in_fd, int out_fd, int data_fd, int report_fd,
                      int lock_fd) {
    /* The caller's descriptors are not the run's business; the slot's lock
     * stays held until the sweep is done. */
    close_others((const int[]){in_fd, out_fd, data_fd, report_fd, lock_fd}, 5);
    prctl(PR_SET_CHILD_SUBREAPER, 1);
    report_t rep = {0};
    int errp[2];
    if (pipe2(errp, O_CLOEXEC) != 0) {
        rep.end = SANDBOX_ERROR;
        set_error(rep.error, sizeof rep.error, "pipe: %s", strerror(errno));
        if (write(report_fd, &rep, sizeof rep) < 0) {
        }
        _exit(0);
    }
    double start = now();
    double cpu_limit = d->cpu_seconds > 0 ? d->cpu_seconds : 10.0;
    double wall = d->wall_seconds > 0 ? d->wall_seconds : 4.0 * cpu_limit + 5.0;
    pid_t child = fork();
    if (child == 0) {
        close(errp[0]), close(report_fd);
        child_exec(d, abi, uid, in_fd, out_fd, data_fd, errp[1]);
    }
    close(errp[1]);
    if (in_fd >= 0) close(in_fd);
    close(out_fd);
    if (data_fd >= 0) close(data_fd);
    int status = 0;
    bool wall_hit = false, cpu_hit = false;
    struct rusage ru = {0};
    if (child < 0) {
        rep.end = SANDBOX_ERROR;
        set_error(rep.error, sizeof rep.error, "fork: %s", strerror(errno));
    } else {
        int pfd = pidfd_open_(child);
        for (;;) {
            pid_t w = wait4(child, &status, WNOHANG, &ru);
            if (w == child) break;
            double left = start + wall - now();
            /* RLIMIT_CPU counts whole seconds: a finer limit is watched here. */
            bool over_cpu = cpu_limit != floor(cpu_limit) && process_cpu(child) >= cpu_limit;
            if (left <= 0 || over_cpu) {
                kill(-child, SIGKILL), kill(child, SIGKILL);
                wait4(child, &status, 0, &ru);
                wall_hit = !over_cpu, cpu_hit = over_cpu;
                break;
            }
            int wait_ms = (int)fmin(left * 1000.0 + 1.0, cpu_limit != floor(cpu_limit) ? 20.0 : 200.0);
            if (pfd >= 0)
                poll(&(struct pollfd){.fd = pfd, .events = POLLIN}, 1, wait_ms);
            else
                usleep(2000);
        }
        if (pfd >= 0) close(pfd);
    }
    rep.wall = now() - start;
    exec_error_t ee;
    ssize_t got = child > 0 ? read(errp[0], &ee, sizeof ee) : 0;
    close(errp[0]);
    rep.leftovers = sweep(uid);
    struct rusage all;
    getrusage(RUSAGE_CHILDREN, &all);
    rep.cpu = (double)all.ru_utime.tv_sec + (double)all.ru_utime.tv_usec * 1e-6 + (double)all.ru_stime.tv_sec +
              (double)all.ru_stime.tv_usec * 1e-6;
    double own_cpu = (double)ru.ru_utime.tv_sec + (double)ru.ru_utime.tv_usec * 1e-6 + (double)ru.ru_stime.tv_sec +
                     (double)ru.ru_stime.tv_usec * 1e-6;
    if (rep.end == SANDBOX_ERROR) {
    } else if (got == (ssize_t)sizeof ee) {
        rep.end = SANDBOX_EXEC_FAILED;
        set_error(rep.error, sizeof rep.error, "%s: %s%s", ee.stage, strerror(ee.err),
                  !strcmp(ee.stage, "exec") ? "" : " (setting up the sandbox)");
    } else if (wall_hit) {
        rep.end = SANDBOX_WALL_LIMIT;
    } else if (cpu_hit) {
        rep.end = SANDBOX_CPU_LIMIT;
    } else if (WIFSIGNALED(status)) {
        int sig = WTERMSIG(status);
        rep.end = sig == SIGXCPU || (sig == SIGKILL && own_cpu >= floor(cpu_limit) - 0.05) ? SANDBOX_CPU_LIMIT
                                                                                           : SANDBOX_SIGNALED;
        rep.code = sig;
    } else {
        rep.end = SANDBOX_EXITED;
        rep.code = WEXITSTATUS(status);
    }
    if (write(report_fd, &rep, sizeof rep) < 0) {
    }
    _exit(0);
}

/* Appends what arrives on fd to a buffer of at most `limit` bytes (the
 * rest is read and dropped, so the writer never blocks); false at EOF. */
static bool drain(int fd, char **buf, size_t *size, size_t limit, bool *truncated) {
    char chunk[65536];
    ssize_t k = read(fd, chunk, sizeof chunk);
    if (k < 0 && (errno == EINTR || errno == EAGAIN)) return true;
    if (k <= 0) return false;
    size_t take = *size >= limit ? 0 : (size_t)k < limit - *size ? (size_t)k : limit - *size;
    if (take < (size_t)k) *truncated = true;
    if (take) {
        char *grown = realloc(*buf, *size + take + 1);
        if (!grown) {
            *truncated = true;
            return true;
        }
        *buf = grown;
        memcpy(*buf + *size, chunk, take);
        *size += take;
        (*buf)[*size] = '\0';
    }
    return true;
}

/* Gives a freshly made directory tree to the sandbox user. */
static bool chown_tree(const char *path, uid_t uid, char *err, size_t n) {
    struct stat st;
    if (lstat(path, &st) != 0) return set_error(err, n, "%s: %s", path, strerror(errno)), false;
    if (lchown(path, uid, uid) != 0) return set_error(err, n, "chown %s: %s", path, strerror(errno)), false;
    if (!S_ISDIR(st.st_mode)) return true;
    DIR *d = opendir(path);
    if (!d) return set_error(err, n, "%s: %s", path, strerror(errno)), false;
    bool ok = true;
    for (struct dirent *e; ok && (e = readdir(d));) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
        char *sub;
        if (asprintf(&sub, "%s/%s", path, e->d_name) < 0) break;
        ok = chown_tree(sub, uid, err, n);
        free(sub);
    }
    closedir(d);
    return ok;
}

bool sandbox_run(const sandbox_desc_t *d, sandbox_result_t *r) {
    memset(r, 0, sizeof *r);
    r->end = SANDBOX_ERROR;
    if (!d->argv || !d->argv[0] || !d->workdir) {
        set_error(r->error, sizeof r->error, "sandbox_run: argv and workdir are required");
        return false;
    }
    const char *const *lists[] = {&d->workdir, d->read_paths, d->write_paths};
    for (int l = 0; l < 3; l++)
        for (const char *const *p = lists[l]; p && *p && (l > 0 || p == &d->workdir); p++)
            if (**p != '/') {
                set_error(r->error, sizeof r->error, "sandbox_run: %s is not an absolute path", *p);
                return false;
            }
    int abi = landlock_abi();
    uid_t uid = 0;
    int lock = -1;
    if (use_separate_user()) {
        if ((lock = slot_acquire(&uid, r->error, sizeof r->error)) < 0) return false;
        if (!chown_tree(d->workdir, uid, r->error, sizeof r->error)) goto fail;
        for (const char *const *p = d->write_paths; p && *p; p++)
            if (!chown_tree(*p, uid, r->error, sizeof r->error)) goto fail;
    }
    int in[2] = {-1, -1}, out[2], data[2] = {-1, -1}, rep[2];
    if (pipe2(out, O_CLOEXEC) != 0 || pipe2(rep, O_CLOEXEC) != 0 || (d->input && pipe2(in, O_CLOEXEC) != 0) ||
        (d->data_limit && pipe2(data, O_CLOEXEC) != 0)) {
        set_error(r->error, sizeof r->error, "pipe: %s", strerror(errno));
        goto fail;
    }
    if (!d->input && (in[0] = open("/dev/null", O_RDONLY | O_CLOEXEC)) < 0) {
        set_error(r->error, sizeof r->error, "/dev/null: %s", strerror(errno));
        goto fail;
    }
    fflush(stdout), fflush(stderr);
    pid_t sup = fork();
    if (sup < 0) {
        set_error(r->error, sizeof r->error, "fork: %s", strerror(errno));
        goto fail;
    }
    if (sup == 0) {
        close(out[0]), close(rep[0]);
        if (in[1] >= 0) close(in[1]);
        if (data[0] >= 0) close(data[0]);
        supervise(d, abi, uid, in[0], out[1], data[1], rep[1], lock);
    }
    close(in[0]), close(out[1]), close(rep[1]);
    if (data[1] >= 0) close(data[1]);
    if (in[1] >= 0) fcntl(in[1], F_SETFL, O_NONBLOCK);

    /* Feed the input and collect the output until every pipe is closed: the
     * supervisor closes the report pipe last, after the sweep. */
    struct sigaction ignore = {.sa_handler = SIG_IGN}, old_pipe;
    sigaction(SIGPIPE, &ignore, &old_pipe);
    const char *input = d->input;
    size_t sent = 0;
    report_t report = {.end = -1};
    size_t report_got = 0;
    int out_fd = out[0], data_fd = data[0], rep_fd = rep[0], in_fd = in[1];
    size_t out_limit = d->output_limit ? d->output_limit : (size_t)1 << 20;
    while (out_fd >= 0 || data_fd >= 0 || rep_fd >= 0) {
        struct pollfd p[4] = {{.fd = in_fd, .events = POLLOUT},
                              {.fd = out_fd, .events = POLLIN},
                              {.fd = data_fd, .events = POLLIN},
                              {.fd = rep_fd, .events = POLLIN}};
        if (poll(p, 4, 1000) < 0 && errno != EINTR) break;
        if (in_fd >= 0 && (p[0].revents & (POLLOUT | POLLERR | POLLHUP))) {
            ssize_t k = write(in_fd, input + sent, d->input_size - sent);
            if (k > 0) sent += (size_t)k;
            if ((k < 0 && errno != EAGAIN && errno != EINTR) || sent >= d->input_size) close(in_fd), in_fd = -1;
        }
        if (out_fd >= 0 && (p[1].revents & (POLLIN | POLLHUP | POLLERR)) &&
            !drain(out_fd, &r->output, &r->output_size, out_limit, &r->output_truncated))
            close(out_fd), out_fd = -1;
        if (data_fd >= 0 && (p[2].revents & (POLLIN | POLLHUP | POLLERR)) &&
            !drain(data_fd, &r->data, &r->data_size, d->data_limit, &r->data_truncated))
            close(data_fd), data_fd = -1;
        if (rep_fd >= 0 && (p[3].revents & (POLLIN | POLLHUP | POLLERR))) {
            ssize_t k = read(rep_fd, (char *)&report + report_got, sizeof report - report_got);
            if (k > 0) report_got += (size_t)k;
            if (k == 0 || (k < 0 && errno != EINTR)) close(rep_fd), rep_fd = -1;
        }
    }
    if (in_fd >= 0) close(in_fd);
    sigaction(SIGPIPE, &old_pipe, NULL);
    waitpid(sup, NULL, 0);
    close(lock);
    if (!r->output) r->output = calloc(1, 1);
    if (report_got != sizeof report) {
        set_error(r->error, sizeof r->error, "the sandbox's supervisor gave no report");
        return false;
    }
    r->end = (sandbox_end_t)report.end;
    r->code = report.code;
    r->cpu_seconds = report.cpu;
    r->wall_seconds = report.wall;
    r->leftovers = report.leftovers;
    memcpy(r->error, report.error, sizeof r->error);
    return r->end != SANDBOX_ERROR;
fail:
    if (lock >= 0) close(lock);
    return false;
}

void sandbox_result_free(sandbox_result_t *r) {
    free(r->output);
    free(r->data);
    memset(r, 0, sizeof *r);
}

sandbox_caps_t sandbox_caps(void) { return (sandbox_caps_t){use_separate_user(), landlock_abi()}; }

void sandbox_describe_caps(sandbox_caps_t c, char *out, size_t size) {
    snprintf(out, size, "%s; %s%s",
             c.separate_user ? "graded code runs as a user of its own" : "graded code runs as you",
             c.landlock ? "Landlock confines its files" : "no Landlock on this kernel",
             c.landlock        ? ""
             : c.separate_user ? " (it can read what any user may read)"
                               : " (it can read and write what you can: grade as root, or on Linux >= 5.13, to "
                                 "confine it)");
}

void sandbox_describe_end(const sandbox_result_t *r, const sandbox_desc_t *d, char *out, size_t size) {
    double cpu = d->cpu_seconds > 0 ? d->cpu_seconds : 10.0;
    switch (r->end) {
    case SANDBOX_EXITED: snprintf(out, size, "exited with status %d", r->code); break;
    case SANDBOX_SIGNALED: snprintf(out, size, "was killed by signal %d (%s)", r->code, strsignal(r->code)); break;
    case SANDBOX_CPU_LIMIT: snprintf(out, size, "used up its %g s of CPU time (an endless loop?)", cpu); break;
    case SANDBOX_WALL_LIMIT:
        snprintf(out, size, "ran out of time (%.0f s: waiting for something that never came?)", r->wall_seconds);
        break;
    case SANDBOX_EXEC_FAILED: snprintf(out, size, "could not be started: %s", r->error); break;
    default: snprintf(out, size, "could not be run: %s", r->error); break;
    }
}
