/* shadelab_grade: scores the shadelab labs (see README.md next to this file).
 *
 * The grader never links student code: it runs each lab's judge — a Criterion test binary built from
 * the kit alone, which runs the submission's producer in the sandbox and checks what it hands back —
 * reads Criterion's TAP report and scores it against the lab's rubric.  Everything it writes goes to
 * a private directory first and into --out only once every process of the lab is gone.  Only libc and
 * POSIX are used (and sandbox.c, likewise), so it builds when nothing else does. */
#ifndef _POSIX_C_SOURCE
#define _POSIX_C_SOURCE 200809L
#endif

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "sandbox.h"

#define LOG_CAP       (4u << 20) /* output kept per lab: a test printing in a loop must not eat memory */
#define TAIL_LINES    15         /* lines of output quoted when a binary gave no report */
#define DRAIN_SECONDS 2.0        /* how long to keep reading after the binary exits */

static const char usage[] =
    "usage: shadelab_grade --out DIR [--timeout SECONDS] [--expect full|below|zero] [--title TEXT]\n"
    "                      [--summary FILE] [--producer-cache DIR]\n"
    "                      --lab NAME BINARY RUBRIC [--producer PATH [--producer-root DIR]] [--build-log FILE]\n"
    "                      [--only SUITE::TEST]... [--lab ...]\n"
    "       shadelab_grade sandbox ... -- PROGRAM [ARGS...]   (see sandbox_cli.c)";

/* ------------------------------------------------------------ helpers */

/* A grader error: the command line or the kit is wrong, not the student's code. */
static void die(const char *fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    fflush(stdout), fputs("shadelab_grade: error: ", stderr), vfprintf(stderr, fmt, ap), fputc('\n', stderr);
    va_end(ap);
    exit(2);
}

static void *xrealloc(void *p, size_t n) {
    if (!(p = realloc(p, n ? n : 1))) die("out of memory");
    return p;
}

/* A growable string; s is NUL-terminated once anything was added. */
typedef struct {
    char *s;
    size_t len, cap;
} Buf;

static void buf_reserve(Buf *b, size_t n) {
    if (b->len + n + 1 > b->cap) b->s = xrealloc(b->s, b->cap = (b->len + n + 1) * 2);
}

static void buf_addn(Buf *b, const char *s, size_t n) {
    buf_reserve(b, n);
    memcpy(b->s + b->len, s, n);
    b->s[b->len += n] = '\0';
}

static void buf_add(Buf *b, const char *s) { buf_addn(b, s, strlen(s)); }
static const char *str(const Buf *b) { return b->s ? b->s : ""; }
static void buf_free(Buf *b) { free(b->s), *b = (Buf){0}; }

static void buf_vprintf(Buf *b, const char *fmt, va_list ap) {
    va_list again;
    va_copy(again, ap);
    int n = vsnprintf(NULL, 0, fmt, ap);
    if (n < 0) die("cannot format text");
    buf_reserve(b, (size_t)n);
    vsnprintf(b->s + b->len, (size_t)n + 1, fmt, again);
    va_end(again);
    b->len += (size_t)n;
}

static void buf_printf(Buf *b, const char *fmt, ...) {
    va_list ap;
    va_start(ap, fmt), buf_vprintf(b, fmt, ap), va_end(ap);
}

static char *xasprintf(const char *fmt, ...) {
    Buf b = {0};
    va_list ap;
    va_start(ap, fmt), buf_vprintf(&b, fmt, ap), va_end(ap);
    return b.s;
}

static char *trim(char *s) {
    while (*s == ' ' || *s == '\t') s++;
    char *e = s + strlen(s);
    while (e > s && strchr(" \t\r\n", e[-1])) *--e = '\0';
    return s;
}

static double now(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec / 1e9;
}

/* Length of the valid UTF-8 sequence at s, 0 if there is none.  Student
 * messages can hold any bytes, but results.json and junit.xml must not. */
static size_t utf8_len(const unsigned char *s) {
    static const unsigned long min[] = {0, 0, 0x80, 0x800, 0x10000}; /* below: overlong */
    size_t n = s[0] < 0x80 ? 1 : s[0] < 0xC0 ? 0 : s[0] < 0xE0 ? 2 : s[0] < 0xF0 ? 3 : s[0] < 0xF8 ? 4 : 0;
    unsigned long cp = n == 1 ? s[0] : s[0] & (0x7Fu >> n);
    for (size_t i = 1; i < n; i++) {
        if ((s[i] & 0xC0) != 0x80) return 0; /* this also stops at the NUL */
        cp = cp << 6 | (s[i] & 0x3F);
    }
    /* Surrogates are not characters; U+FFFE and U+FFFF are not allowed in XML. */
    if (!n || cp < min[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF) || cp == 0xFFFE || cp == 0xFFFF) return 0;
    return n;
}

/* Replaces invalid UTF-8 and control characters other than \t and \n by
 * U+FFFD, so that every output format can carry the text as it is. */
static void sanitize(Buf *b) {
    Buf out = {0};
    buf_add(&out, "");
    for (const unsigned char *s = (const unsigned char *)str(b); *s;) {
        size_t n = utf8_len(s);
        if (!n || (*s < 0x20 && *s != '\t' && *s != '\n') || *s == 0x7F)
            buf_add(&out, "\xEF\xBF\xBD"), s++;
        else
            buf_addn(&out, (const char *)s, n), s += n;
    }
    buf_free(b);
    *b = out;
}

static void mkdir_p(const char *path) {
    char *p = xasprintf("%s", path);
    for (char *s = p + 1;; s++) {
        if (*s != '/' && *s != '\0') continue;
        char c = *s;
        *s = '\0';
        if (mkdir(p, 0777) != 0 && errno != EEXIST) die("cannot create directory %s: %s", p, strerror(errno));
        if (!(*s = c)) break;
    }
    struct stat st;
    if (stat(path, &st) != 0 || !S_ISDIR(st.st_mode)) die("%s is not a directory: pass another --out", path);
    free(p);
}

/* ------------------------------------------------------------ model */

typedef struct {
    char *name;   /* suite::test */
    char *prefix; /* suite__test: how render tests name their report files */
    double points;
    int extra;    /* "going further": `+N` in the rubric, points above the lab's maximum */
    char *hint;
    int reported; /* results Criterion gave (a parameterized test gives several) */
    int failed;   /* whether one was not a pass; after finish_lab: whether the test scored 0 */
    int unselected; /* left out by --only: not run, scores 0, neither passed nor failed */
    Buf output;   /* the failure reasons in order, then what finish_lab adds: shown to the student */
    Buf images;   /* report files that belong to this test */
} Test;

enum run_kind { RUN_MISSING, RUN_EXEC_FAILED, RUN_DONE, RUN_KILLED };

typedef struct {
    const char *name, *binary, *rubric;
    /* The submission's producer, the tree it may read, and the log of its build. */
    const char *producer, *producer_root, *build_log;
    /* --only: the tests to run (all when none is given). */
    const char **only;
    size_t nonly;
    Test *tests;
    size_t ntests;
    /* Where the judge writes (private) and where the results go (--out). */
    char *work_dir, *report_dir, *tap_path, *log_path, *budget_path;
    char *cache_dir; /* the producers' shader cache, shared by the lab's runs */
    enum run_kind kind;
    /* The binary's wait status, why exec failed, whether Criterion wrote its
     * TAP report, how many reported tests the rubric lacks. */
    int status, exec_errno, reported, unknown;
    Buf log; /* the binary's stdout and stderr */
    double score, max, extra_max; /* max: the lab's points without the extra ones */
    int passed, failed;
    double seconds; /* the wall time of its tests (the judge and its producers) */
} Lab;

static struct {
    const char *out, *title, *summary, *producer_cache;
    double timeout;
    enum { EXPECT_NONE, EXPECT_FULL, EXPECT_BELOW, EXPECT_ZERO } expect;
    Lab *labs;
    size_t nlabs;
} cfg = {NULL, "shadelab", NULL, NULL, 300, EXPECT_NONE, NULL, 0};

static Test *find_test(Lab *lab, const char *name) {
    for (size_t i = 0; i < lab->ntests; i++)
        if (!strcmp(lab->tests[i].name, name)) return &lab->tests[i];
    return NULL;
}

/* Records one result that Criterion gave; why is the reason for a failure. */
static void record(Lab *lab, const char *name, int ok, const char *why) {
    Test *t = find_test(lab, name);
    if (!t) {
        fprintf(stderr, "shadelab_grade: error: %s has no entry for %s: add one\n", lab->rubric, name);
        lab->unknown++;
        return;
    }
    t->reported++;
    if (ok) return;
    t->failed = 1;
    if (t->output.len) buf_add(&t->output, "\n");
    buf_add(&t->output, why);
}

/* ------------------------------------------------------------ arguments and rubrics */

#define IDENT_CHARS "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_"

/* Whether the n characters at s make a C identifier, as Criterion's suite and test names are. */
static int is_ident(const char *s, size_t n) { return n && !(*s >= '0' && *s <= '9') && strspn(s, IDENT_CHARS) >= n; }

static void add_lab(const char *name, const char *binary, const char *rubric) {
    /* The name becomes a directory under --out and a label in JSON and XML. */
    if (strspn(name, IDENT_CHARS "-.") != strlen(name))
        die("lab name \"%s\" may only hold letters, digits, '_', '-' and '.'", name);
    if (!*name || *name == '.') die("lab name \"%s\" must not be empty or start with '.'", name);
    for (size_t k = 0; k < cfg.nlabs; k++)
        if (!strcmp(cfg.labs[k].name, name)) die("lab %s is given twice: pass each --lab once", name);
    cfg.labs = xrealloc(cfg.labs, (cfg.nlabs + 1) * sizeof *cfg.labs);
    cfg.labs[cfg.nlabs++] = (Lab){.name = name, .binary = binary, .rubric = rubric};
}

static void parse_args(int argc, char **argv) {
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        char *end;
        if (!strcmp(a, "-h") || !strcmp(a, "--help")) puts(usage), exit(0);
        if (!strcmp(a, "--lab")) {
            if (argc - i - 1 < 3) die("--lab needs three values: NAME BINARY RUBRIC");
            add_lab(argv[i + 1], argv[i + 2], argv[i + 3]);
            i += 3;
            continue;
        }
        if (!strcmp(a, "--producer") || !strcmp(a, "--producer-root") || !strcmp(a, "--build-log")) {
            if (!cfg.nlabs) die("%s belongs to a lab: give it after --lab NAME BINARY RUBRIC", a);
            if (!v || *v != '/') die("%s needs an absolute path\n%s", a, usage);
            Lab *lab = &cfg.labs[cfg.nlabs - 1];
            *(!strcmp(a, "--producer")    ? &lab->producer
              : !strcmp(a, "--build-log") ? &lab->build_log
                                          : &lab->producer_root) = v;
            i++;
            continue;
        }
        if (!strcmp(a, "--only")) {
            if (!cfg.nlabs) die("--only belongs to a lab: give it after --lab NAME BINARY RUBRIC");
            const char *sep = v ? strstr(v, "::") : NULL;
            if (!sep || !is_ident(v, (size_t)(sep - v)) || !is_ident(sep + 2, strlen(sep + 2)))
                die("--only takes a test as suite::test, not \"%s\"", v ? v : "");
            Lab *lab = &cfg.labs[cfg.nlabs - 1];
            lab->only = xrealloc(lab->only, (lab->nonly + 1) * sizeof *lab->only);
            lab->only[lab->nonly++] = v;
            i++;
            continue;
        }
        if (strcmp(a, "--out") && strcmp(a, "--timeout") && strcmp(a, "--expect") && strcmp(a, "--title") &&
            strcmp(a, "--summary") && strcmp(a, "--producer-cache"))
            die("unknown argument \"%s\"\n%s", a, usage);
        if (!v) die("%s needs a value\n%s", a, usage);
        i++;
        if (!strcmp(a, "--out"))
            cfg.out = v;
        else if (!strcmp(a, "--title"))
            cfg.title = v;
        else if (!strcmp(a, "--summary"))
            cfg.summary = v;
        else if (!strcmp(a, "--producer-cache") && *v != '/')
            die("--producer-cache needs an absolute path");
        else if (!strcmp(a, "--producer-cache"))
            cfg.producer_cache = v;
        else if (!strcmp(a, "--expect") && !strcmp(v, "full"))
            cfg.expect = EXPECT_FULL;
        else if (!strcmp(a, "--expect") && !strcmp(v, "below"))
            cfg.expect = EXPECT_BELOW;
        else if (!strcmp(a, "--expect") && !strcmp(v, "zero"))
            cfg.expect = EXPECT_ZERO;
        else if (!strcmp(a, "--expect"))
            die("--expect takes full, below or zero, not \"%s\"", v);
        else if (cfg.timeout = strtod(v, &end), end == v || *end || !(cfg.timeout > 0 && cfg.timeout <= 86400))
            die("--timeout takes a number of seconds (at most 86400), not \"%s\"", v);
    }
    if (!cfg.out || !*cfg.out) die("--out DIR is required\n%s", usage);
    if (cfg.nlabs == 0) die("give at least one --lab NAME BINARY RUBRIC\n%s", usage);
}

/* Rubric lines are `suite::test | points | hint`; '#' starts a comment line.
 * Points written `+N` are extra (the lab's "going further" task): earned
 * like any others, but not part of the lab's maximum, so a lab is out of
 * the sum of its other tests and a stretch task can only add. */
static void load_rubric(Lab *lab) {
    FILE *f = fopen(lab->rubric, "r");
    if (!f) die("cannot read the rubric of lab %s, %s: %s", lab->name, lab->rubric, strerror(errno));
    char *line = NULL;
    size_t cap = 0;
    for (int lineno = 1; getline(&line, &cap, f) != -1; lineno++) {
        char *s = trim(line), *end;
        if (!*s || *s == '#') continue;
        char *bar1 = strchr(s, '|'), *bar2 = bar1 ? strchr(bar1 + 1, '|') : NULL; /* a hint may hold '|' */
        if (!bar1) die("%s:%d: expected `suite::test | points | hint`, got \"%s\"", lab->rubric, lineno, s);
        *bar1 = '\0';
        if (bar2) *bar2 = '\0';
        char *name = trim(s), *pts = trim(bar1 + 1), *hint = bar2 ? trim(bar2 + 1) : "";
        const char *sep = strstr(name, "::");
        if (!sep || !is_ident(name, (size_t)(sep - name)) || !is_ident(sep + 2, strlen(sep + 2)))
            die("%s:%d: \"%s\" is not a test name: write suite::test, as in Criterion's Test(suite, test)", lab->rubric,
                lineno, name);
        int extra = *pts == '+';
        double p = strtod(pts + extra, &end);
        if (end == pts + extra || *end || !(p > 0 && p <= 1e6))
            die("%s:%d: points \"%s\" must be a positive number such as 2 or 0.5 (or +2 for extra points)", lab->rubric,
                lineno, pts);
        if (find_test(lab, name)) die("%s:%d: %s is listed twice: keep one line per test", lab->rubric, lineno, name);
        lab->tests = xrealloc(lab->tests, (lab->ntests + 1) * sizeof *lab->tests);
        lab->tests[lab->ntests++] = (Test){.name = xasprintf("%s", name),
                                           .points = p,
                                           .extra = extra,
                                           .hint = xasprintf("%s", hint),
                                           .prefix = xasprintf("%.*s__%s", (int)(sep - name), name, sep + 2)};
    }
    if (ferror(f)) die("cannot read %s: %s", lab->rubric, strerror(errno));
    free(line), fclose(f);
    if (!lab->ntests) die("%s lists no tests: add lines of the form `suite::test | points | hint`", lab->rubric);
    for (size_t k = 0; k < lab->nonly; k++)
        if (!find_test(lab, lab->only[k])) die("--only %s: %s has no such test", lab->only[k], lab->rubric);
    for (size_t i = 0; lab->nonly && i < lab->ntests; i++) {
        lab->tests[i].unselected = 1;
        for (size_t k = 0; k < lab->nonly; k++)
            if (!strcmp(lab->tests[i].name, lab->only[k])) lab->tests[i].unselected = 0;
    }
}

/* ------------------------------------------------------------ report files */

/* The test a report file belongs to: the longest test prefix the name starts
 * with, followed by a separator, so render__quad_big_x.png is quad_big's. */
static Test *file_owner(Lab *lab, const char *file) {
    Test *best = NULL;
    size_t best_len = 0;
    for (size_t i = 0; i < lab->ntests; i++) {
        size_t n = strlen(lab->tests[i].prefix);
        if (n > best_len && !strncmp(file, lab->tests[i].prefix, n) && strchr("_.-", file[n]))
            best = &lab->tests[i], best_len = n;
    }
    return best;
}

static int cmp_str(const void *a, const void *b) { return strcmp(*(char *const *)a, *(char *const *)b); }

enum scan_mode { SCAN_REMOVE, SCAN_LIST, SCAN_COPY };

static void copy_file(const char *from, const char *to) {
    FILE *in = fopen(from, "rb"), *out = in ? fopen(to, "wb") : NULL;
    char buf[65536];
    size_t k;
    while (in && out && (k = fread(buf, 1, sizeof buf, in)) > 0)
        if (fwrite(buf, 1, k, out) != k) break;
    if ((in && !out) || (out && (ferror(in) || fclose(out) != 0))) die("cannot copy %s to %s", from, to);
    if (in) fclose(in);
}

/* The report files of the rubric's tests. SCAN_REMOVE deletes those in
 * --out (stale ones from an earlier run would pass for this run's);
 * SCAN_LIST lists those the judge wrote this run, under the names they will
 * have in --out; SCAN_COPY copies them there. */
static void scan_report_dir(Lab *lab, enum scan_mode mode) {
    const char *dir = mode == SCAN_REMOVE ? lab->report_dir : lab->work_dir;
    DIR *d = opendir(dir);
    if (!d) die("cannot open %s: %s", dir, strerror(errno));
    char **names = NULL;
    size_t n = 0;
    for (struct dirent *e; (e = readdir(d));)
        if (e->d_name[0] != '.' && file_owner(lab, e->d_name)) {
            names = xrealloc(names, (n + 1) * sizeof *names);
            names[n++] = xasprintf("%s", e->d_name);
        }
    closedir(d);
    if (n) qsort(names, n, sizeof *names, cmp_str);
    for (size_t i = 0; i < n; i++) {
        char *path = xasprintf("%s/%s", dir, names[i]), *final = xasprintf("%s/%s", lab->report_dir, names[i]);
        Buf *img = &file_owner(lab, names[i])->images;
        if (mode == SCAN_REMOVE)
            unlink(path);
        else if (mode == SCAN_COPY)
            copy_file(path, final);
        else
            buf_printf(img, "%s%s", img->len ? ", " : "", final);
        free(path), free(final), free(names[i]);
    }
    free(names);
}

/* ------------------------------------------------------------ running a lab */

/* Runs the lab's binary in a process group of its own, capturing its output,
 * and kills the whole group (the runner and Criterion's test workers) once
 * the lab's time is up. */
static void run_lab(Lab *lab) {
    if (access(lab->binary, F_OK) != 0)
        die("the judge %s of lab %s does not exist: build the kit", lab->binary, lab->name);
    if (lab->producer && access(lab->producer, F_OK) != 0) {
        lab->kind = RUN_MISSING;
        return;
    }
    /* -j2: two tests at a time.  --tap=FILE: the per-test report; Criterion
     * 2.4.1's JSON writer does not escape messages and its XML one splits
     * them, while TAP keeps them verbatim.  --verbose: a [PASS] line per test
     * in the log, the fallback when the binary is killed before it writes
     * the report.  -S: file names without directories in messages. */
    char *tap_opt = xasprintf("--tap=%s", lab->tap_path);
    /* --only: Criterion's filter is a glob over suite/test; @(a|b) takes either. */
    Buf filter = {0};
    for (size_t k = 0; k < lab->nonly; k++) {
        const char *sep = strstr(lab->only[k], "::");
        buf_printf(&filter, "%s%.*s/%s", k ? "|" : "--filter=@(", (int)(sep - lab->only[k]), lab->only[k], sep + 2);
    }
    if (lab->nonly) buf_add(&filter, ")");
    char *args[] = {(char *)lab->binary, "-j2", "--verbose", "--color=never", "-S", tap_opt,
                    lab->nonly ? filter.s : NULL, NULL};
    int out[2], err[2];
    if (pipe(out) != 0 || pipe(err) != 0) die("cannot create a pipe: %s", strerror(errno));
    fcntl(out[0], F_SETFD, FD_CLOEXEC), fcntl(err[0], F_SETFD, FD_CLOEXEC);
    fcntl(err[1], F_SETFD, FD_CLOEXEC); /* closed by exec: EOF on err[0] means exec worked */
    fflush(stdout), fflush(stderr);
    pid_t pid = fork();
    if (pid < 0) die("cannot fork: %s", strerror(errno));
    if (pid == 0) {
        setpgid(0, 0);
        int null = open("/dev/null", O_RDONLY); /* a test reading stdin must not hang */
        if (null > 0) dup2(null, 0), close(null);
        dup2(out[1], 1), dup2(out[1], 2), close(out[1]);
        setenv("SHADELAB_REPORT_DIR", lab->work_dir, 1);
        /* Where the report images end up (copied from the work dir after
         * the run): what failure messages name. */
        setenv("SHADELAB_REPORT_SHOWN_DIR", lab->report_dir, 1);
        if (lab->producer) setenv("SHADELAB_PRODUCER", lab->producer, 1);
        if (lab->producer_root) setenv("SHADELAB_PRODUCER_ROOT", lab->producer_root, 1);
        setenv("SHADELAB_BUDGET_FILE", lab->budget_path, 1);
        if (lab->cache_dir) setenv("SHADELAB_PRODUCER_CACHE", lab->cache_dir, 1);
        /* Criterion reads these too: inherited, they would skip tests or reroute reports. */
        unsetenv("CRITERION_TEST_PATTERN"), unsetenv("CRITERION_FAIL_FAST"), unsetenv("CRITERION_OUTPUTS");
        execv(lab->binary, args);
        int e = errno;
        _exit(write(err[1], &e, sizeof e) < 0 ? 126 : 127);
    }
    setpgid(pid, pid); /* in the parent too, so that no kill can precede the child's call */
    close(out[1]), close(err[1]), free(tap_opt), buf_free(&filter);
    int e = 0;
    ssize_t n;
    while ((n = read(err[0], &e, sizeof e)) < 0 && errno == EINTR) {
    }
    close(err[0]);
    if (n == (ssize_t)sizeof e) {
        waitpid(pid, NULL, 0), close(out[0]);
        lab->kind = RUN_EXEC_FAILED, lab->exec_errno = e;
        return;
    }

    lab->kind = RUN_DONE;
    double deadline = now() + cfg.timeout, drain_until = 0;
    int exited = 0, reading = 1, truncated = 0;
    for (;;) {
        pid_t w = exited ? 0 : waitpid(pid, &lab->status, WNOHANG);
        if (w == pid || (w < 0 && errno != EINTR)) { /* < 0: reaped elsewhere, so gone */
            exited = 1;
            kill(-pid, SIGKILL); /* workers the runner left behind */
            drain_until = now() + DRAIN_SECONDS;
        } else if (!exited && lab->kind != RUN_KILLED && now() >= deadline)
            kill(-pid, SIGKILL), lab->kind = RUN_KILLED;
        /* A process that left the group may hold the pipe open: stop anyway. */
        if (exited && (!reading || now() >= drain_until)) break;
        struct pollfd p = {.fd = reading ? out[0] : -1, .events = POLLIN};
        if (poll(&p, 1, 50) <= 0 || !reading) continue;
        char chunk[8192];
        ssize_t k = read(out[0], chunk, sizeof chunk);
        if (k == 0 || (k < 0 && errno != EINTR))
            reading = 0;
        else if (k > 0 && !truncated && lab->log.len + (size_t)k <= LOG_CAP)
            buf_addn(&lab->log, chunk, (size_t)k);
        else if (k > 0 && !truncated)
            buf_add(&lab->log, "\n[shadelab_grade: dropped the rest]\n"), truncated = 1;
    }
    close(out[0]);
}

/* Reads Criterion's TAP report.  A failed test looks like
 *     not ok - suite::test  (0.00s)
 *       - file.c:12: |+
 *           Assertion failed: first line of the message
 *           further lines
 *       ...
 * listing the assertions newest first; crashes and timeouts take one line. */
static int parse_tap(Lab *lab) {
    FILE *f = fopen(lab->tap_path, "r");
    if (!f) return 0;
    char *line = NULL, *pending = NULL; /* the failed test whose block is being read */
    size_t cap = 0;
    Buf msgs = {0}, item = {0};
    int item_lines = 0;
    for (int more = 1; more;) {
        if ((more = getline(&line, &cap, f) != -1)) line[strcspn(line, "\n")] = '\0';
        int ok = more && !strncmp(line, "ok - ", 5), nok = more && !strncmp(line, "not ok - ", 9);
        int item_start = more && pending && !strncmp(line, "  - ", 4);
        int block_end = ok || nok || !more || !strcmp(line, "  ...");
        if (item.len && (item_start || block_end)) { /* put it in front: the order they ran in */
            if (msgs.len) buf_add(&item, "\n");
            buf_add(&item, str(&msgs));
            buf_free(&msgs);
            msgs = item, item = (Buf){0};
        }
        if (pending && block_end) {
            record(lab, pending, 0,
                   msgs.len ? str(&msgs) : "failed without an assertion message (did the test call exit()?)");
            free(pending), pending = NULL, buf_free(&msgs);
        }
        if (ok || nok) {
            char *name = line + (ok ? 5 : 9), *rest = name + strcspn(name, " "), *why = NULL;
            if (*rest) *rest++ = '\0';
            char *skip = strstr(rest, "# SKIP");
            if (ok && skip)
                why = xasprintf("skipped: %s", trim(skip + 6));
            else if (nok && !strncmp(rest, "unexpected signal after ", 24))
                why = xasprintf("crashed (killed by a signal such as SIGSEGV, after %s)", rest + 24);
            else if (nok && !strncmp(rest, "timed out", 9))
                why = xasprintf("timed out%s", rest + 9);
            else if (nok)
                pending = xasprintf("%s", name);
            if (ok || why) record(lab, name, ok && !why, why);
            free(why);
        } else if (item_start) {
            size_t len = strlen(line);
            if (len >= 8 && !strcmp(line + len - 4, ": |+")) line[len - 4] = '\0';
            buf_add(&item, line + 4);
            item_lines = 0;
        } else if (more && item.len && !strncmp(line, "      ", 6)) {
            const char *text = line + 6;
            if (item_lines++ > 0)
                buf_printf(&item, "\n%s", text);
            else {
                if (!strncmp(text, "Assertion failed: ", 18)) text += 18;
                buf_printf(&item, ": %s", strcmp(text, "(null)") ? text : "assertion failed");
            }
        }
    }
    free(line), fclose(f);
    return 1;
}

/* Without a TAP report (the binary was killed or died early) the verbose log
 * still has one "[PASS] suite::test: ..." line per finished test. */
static void parse_log(Lab *lab) {
    for (const char *p = str(&lab->log); *p;) {
        size_t len = strcspn(p, "\n");
        char *line = xasprintf("%.*s", (int)len, p), *name = line + 7, *sep;
        p += len + (p[len] == '\n');
        int pass = !strncmp(line, "[PASS] ", 7), skip = !strncmp(line, "[SKIP] ", 7);
        if ((pass || skip || !strncmp(line, "[FAIL] ", 7)) && (sep = strstr(name, "::"))) {
            char *end = sep + 2 + strcspn(sep + 2, ":"), *why;
            const char *rest = *end ? trim(end + 1) : "";
            *end = '\0';
            if (skip)
                why = xasprintf("skipped: %s", rest);
            else if (strstr(rest, "CRASH"))
                why = xasprintf("crashed (killed by a signal such as SIGSEGV)");
            else if (strstr(rest, "Timed out"))
                why = xasprintf("timed out");
            else
                why = xasprintf("failed (Criterion wrote no report, so the message is only in %s)", lab->log_path);
            record(lab, name, pass, why);
            free(why);
        }
        free(line);
    }
}

/* The last lines of the binary's output, for when it gave no report. */
static const char *log_tail(const Lab *lab) {
    const char *s = str(&lab->log), *p = s + strlen(s);
    while (p > s && p[-1] == '\n') p--;
    for (int lines = 0; p > s; p--)
        if (p[-1] == '\n' && ++lines == TAIL_LINES) break;
    return *p ? p : "(it printed nothing)";
}

/* Why the lab did not build: the compiler's first errors, from the log. */
static void build_failure(const Lab *lab, Buf *out) {
    buf_add(out, "the lab did not build");
    FILE *f = lab->build_log ? fopen(lab->build_log, "r") : NULL;
    if (!f) {
        buf_add(out, ": see the build log");
        return;
    }
    buf_printf(out, " (the whole log: %s):", lab->build_log);
    char *line = NULL;
    size_t cap = 0;
    int shown = 0;
    while (shown < 8 && getline(&line, &cap, f) != -1)
        if (strstr(line, "error") || strstr(line, "Error") || strstr(line, "undefined reference"))
            buf_printf(out, "\n  %s", trim(line)), shown++;
    if (!shown) buf_add(out, " (no compiler error in it: the build was stopped, see the log)");
    free(line), fclose(f);
}

/* Turns the results of a lab into scores and the text shown per test. */
static void finish_lab(Lab *lab) {
    Buf not_run = {0};
    int st = lab->status, ran = lab->kind == RUN_DONE || lab->kind == RUN_KILLED;
    if (lab->kind == RUN_MISSING)
        build_failure(lab, &not_run);
    else if (lab->kind == RUN_EXEC_FAILED)
        buf_printf(&not_run, "the lab did not build: cannot run %s: %s", lab->binary, strerror(lab->exec_errno));
    else if (lab->kind == RUN_KILLED)
        buf_printf(&not_run, "timed out (the lab ran past the grader's limit of %g s and was stopped)", cfg.timeout);
    else if (lab->reported)
        buf_add(&not_run, "did not run (the test binary has no such test)");
    else
        buf_printf(&not_run, "did not run: %s %s %d without writing Criterion's report; the end of its output:\n%s",
                   lab->binary, WIFSIGNALED(st) ? "was killed by signal" : "exited with status",
                   WIFSIGNALED(st) ? WTERMSIG(st) : WEXITSTATUS(st), log_tail(lab));
    while (not_run.len && not_run.s[not_run.len - 1] == '\n') not_run.s[--not_run.len] = '\0';
    if (ran) scan_report_dir(lab, SCAN_LIST);
    for (size_t i = 0; i < lab->ntests; i++) {
        Test *t = &lab->tests[i];
        Buf *o = &t->output;
        if (t->extra)
            lab->extra_max += t->points;
        else
            lab->max += t->points;
        if (t->unselected) {
            buf_free(o), t->failed = 1;
            continue;
        }
        if ((t->failed = !t->reported || t->failed)) {
            if (!t->reported) buf_add(o, str(&not_run));
            if (ran && *t->hint) buf_printf(o, "\nhint: %s", t->hint); /* no hint helps a lab that did not build */
        }
        if (t->images.len) buf_printf(o, "%simages: %s", o->len ? "\n" : "", str(&t->images));
        sanitize(o);
        if (t->failed)
            lab->failed++;
        else
            lab->passed++, lab->score += t->points;
    }
    buf_free(&not_run);
}

/* ------------------------------------------------------------ outputs */

static void print_lab(const Lab *lab) {
    int width = 0;
    for (size_t i = 0; i < lab->ntests; i++)
        if ((int)strlen(lab->tests[i].name) > width) width = (int)strlen(lab->tests[i].name);
    printf("\n%s\n", lab->name);
    for (size_t i = 0; i < lab->ntests; i++) {
        const Test *t = &lab->tests[i];
        printf("  %s  %-*s  %.10g/%s%.10g\n", t->unselected ? "----" : t->failed ? "FAIL" : "PASS", width, t->name,
               t->failed ? 0 : t->points, t->extra ? "+" : "", t->points);
        for (const char *p = str(&t->output); t->failed && *p;) {
            size_t len = strcspn(p, "\n");
            printf("        %.*s\n", (int)len, p);
            p += len + (p[len] == '\n');
        }
    }
    char extra[64] = "";
    if (lab->extra_max > 0) snprintf(extra, sizeof extra, ", up to %.10g extra for going further", lab->extra_max);
    printf("  %s: %.10g / %.10g%s (%d passed, %d failed%s; tests ran %.1f s)\n", lab->name, lab->score, lab->max, extra,
           lab->passed, lab->failed, lab->nonly ? "; the others were not run: --only" : "", lab->seconds);
}

/* --summary: a line per test, tab-separated, for scripts (the known-bug
 * check): lab, test, pass|fail|unselected, points earned, points, and the
 * text shown (reason and hint) with newlines as \n and tabs as spaces. */
static void write_summary(void) {
    FILE *f = fopen(cfg.summary, "w");
    if (!f) die("cannot write %s: %s", cfg.summary, strerror(errno));
    for (size_t l = 0; l < cfg.nlabs; l++)
        for (size_t i = 0; i < cfg.labs[l].ntests; i++) {
            const Test *t = &cfg.labs[l].tests[i];
            fprintf(f, "%s\t%s\t%s\t%.10g\t%.10g\t", cfg.labs[l].name, t->name,
                    t->unselected ? "unselected" : t->failed ? "fail" : "pass", t->failed ? 0 : t->points, t->points);
            for (const char *p = str(&t->output); *p; p++)
                if (*p == '\n')
                    fputs("\\n", f);
                else
                    fputc(*p == '\t' ? ' ' : *p, f);
            fputc('\n', f);
        }
    if (ferror(f) | (fclose(f) != 0)) die("cannot write %s", cfg.summary);
}

static void json_str(FILE *f, const char *s) {
    fputc('"', f);
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\')
            fprintf(f, "\\%c", c);
        else if (c == '\n')
            fputs("\\n", f);
        else if (c == '\t')
            fputs("\\t", f);
        else if (c < 0x20)
            fprintf(f, "\\u%04x", c);
        else
            fputc(c, f);
    }
    fputc('"', f);
}

/* Text has been through sanitize(), so only markup and, in attributes, the
 * whitespace that XML parsers would normalize need escaping. */
static void xml_str(FILE *f, const char *s, int attr) {
    for (; *s; s++) {
        if (*s == '&')
            fputs("&amp;", f);
        else if (*s == '<')
            fputs("&lt;", f);
        else if (*s == '>')
            fputs("&gt;", f);
        else if (attr && *s == '"')
            fputs("&quot;", f);
        else if (attr && *s == '\n')
            fputs("&#10;", f);
        else if (attr && *s == '\t')
            fputs("&#9;", f);
        else
            fputc(*s, f);
    }
}

static FILE *open_out(const char *name, char **path) {
    FILE *f = fopen(*path = xasprintf("%s/%s", cfg.out, name), "w");
    if (!f) die("cannot write %s: %s", *path, strerror(errno));
    return f;
}

static void close_out(FILE *f, char *path) {
    int bad = ferror(f);
    if (fclose(f) != 0 || bad) die("cannot write %s", path);
    free(path);
}

/* Gradescope's results.json. */
static void write_json(double total) {
    char *path;
    FILE *f = open_out("results.json", &path);
    double seconds = 0;
    for (size_t l = 0; l < cfg.nlabs; l++) seconds += cfg.labs[l].seconds;
    fprintf(f, "{\n  \"score\": %.10g,\n  \"execution_time\": %.0f,\n  \"stdout_visibility\": \"visible\",\n  \"tests\": [",
            total, seconds);
    const char *sep = "\n";
    for (size_t l = 0; l < cfg.nlabs; l++)
        for (size_t i = 0; i < cfg.labs[l].ntests; i++, sep = ",\n") {
            const Test *t = &cfg.labs[l].tests[i];
            /* Extra points are a score above a maximum of 0: Gradescope's extra credit. */
            char *name = xasprintf("%s: %s%s", cfg.labs[l].name, t->name, t->extra ? " (going further, extra)" : "");
            fprintf(f, "%s    {\"name\": ", sep), json_str(f, name);
            fprintf(f, ", \"score\": %.10g, \"max_score\": %.10g, \"status\": \"%s\", \"output\": ",
                    t->failed ? 0 : t->points, t->extra ? 0 : t->points, t->failed ? "failed" : "passed");
            json_str(f, str(&t->output)), fputs(", \"visibility\": \"visible\"}", f);
            free(name);
        }
    fputs("\n  ]\n}\n", f);
    close_out(f, path);
}

static void write_junit(int passed, int failed) {
    char *path;
    FILE *f = open_out("junit.xml", &path);
    Buf title = {0};
    buf_add(&title, cfg.title), sanitize(&title);
    fputs("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"", f), xml_str(f, str(&title), 1);
    fprintf(f, "\" tests=\"%d\" failures=\"%d\">\n", passed + failed, failed);
    for (size_t l = 0; l < cfg.nlabs; l++) {
        const Lab *lab = &cfg.labs[l]; /* lab and test names were checked: nothing to escape */
        fprintf(f, "  <testsuite name=\"%s\" tests=\"%zu\" failures=\"%d\" time=\"%.1f\">\n", lab->name, lab->ntests,
                lab->failed, lab->seconds);
        for (size_t i = 0; i < lab->ntests; i++) {
            const Test *t = &lab->tests[i];
            const char *out = str(&t->output);
            fprintf(f, "    <testcase classname=\"%s\" name=\"%s\"", lab->name, t->name);
            if (!t->failed) {
                fputs("/>\n", f);
                continue;
            }
            char *first = xasprintf("%.*s", (int)strcspn(out, "\n"), out); /* the reason */
            fputs(">\n      <failure message=\"", f), xml_str(f, first, 1), fputs("\">", f);
            xml_str(f, out, 0), fputs("</failure>\n    </testcase>\n", f);
            free(first);
        }
        fputs("  </testsuite>\n", f);
    }
    fputs("</testsuites>\n", f);
    buf_free(&title);
    close_out(f, path);
}

/* ------------------------------------------------------------ main */

int sandbox_main(int argc, char **argv);

/* Removes the private work directory (nothing in it is a symlink or a
 * directory the judge did not make, but be careful anyway). */
static void remove_dir(const char *path) {
    DIR *d = opendir(path);
    for (struct dirent *e; d && (e = readdir(d));) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
        char *sub = xasprintf("%s/%s", path, e->d_name);
        struct stat st;
        if (lstat(sub, &st) == 0 && S_ISDIR(st.st_mode))
            remove_dir(sub);
        else
            unlink(sub);
        free(sub);
    }
    if (d) closedir(d);
    rmdir(path);
}

/* The shader cache the producers of one lab share: compiling the lab's
 * shaders once instead of in every run saves about a third of their time.
 * Only the producers of this lab and this submission use it (the judge's
 * own rendering never reads it), so what one of them writes can mislead
 * only the others of the same submission. As root the runs have users of
 * their own, so the directory is writable by all (sticky); it lies in a
 * directory of ours that others may pass through but not list, under a name
 * nobody can guess. NULL when it cannot be made: then there is no cache. */
static char *make_cache_dir(void) {
    const char *tmp = getenv("TMPDIR");
    char *parent = xasprintf("%s/shadelab-cache-%lu", tmp && *tmp == '/' ? tmp : "/tmp", (unsigned long)geteuid());
    struct stat st;
    char *dir = NULL;
    if ((mkdir(parent, 0711) == 0 || errno == EEXIST) && lstat(parent, &st) == 0 && S_ISDIR(st.st_mode) &&
        st.st_uid == geteuid() && chmod(parent, 0711) == 0) {
        dir = xasprintf("%s/lab-XXXXXX", parent);
        if (!mkdtemp(dir) || chmod(dir, geteuid() == 0 ? 01777 : 0700) != 0) free(dir), dir = NULL;
    }
    free(parent);
    return dir;
}

static void write_text(const char *path, const char *text) {
    FILE *f = fopen(path, "w");
    if (!f || fputs(text, f) < 0 || fclose(f) != 0) die("cannot write %s: %s", path, strerror(errno));
}

int main(int argc, char **argv) {
    signal(SIGCHLD, SIG_DFL); /* an inherited SIG_IGN would reap the binaries before we see them */
    if (argc > 1 && !strcmp(argv[1], "sandbox")) return sandbox_main(argc, argv);
    /* The grader holds verdicts: nothing of its user may trace it, and the
     * orphans of what it runs (a judge killed at the lab's time limit, the
     * producers it left) become its children, to be killed. */
    prctl(PR_SET_DUMPABLE, 0);
    prctl(PR_SET_CHILD_SUBREAPER, 1);
    parse_args(argc, argv);
    for (size_t l = 0; l < cfg.nlabs; l++) load_rubric(&cfg.labs[l]); /* all, before anything runs */
    mkdir_p(cfg.out);
    /* Results of an earlier run must not survive a grader error in this one. */
    for (const char *const *o = (const char *const[]){"results.json", "junit.xml", NULL}; *o; o++) {
        char *path = xasprintf("%s/%s", cfg.out, *o);
        if (unlink(path) != 0 && errno != ENOENT) die("cannot remove %s: %s", path, strerror(errno));
        free(path);
    }
    printf("%s\n", cfg.title);
    /* The judges write here; --out gets the results once every process of
     * the run is gone. */
    const char *tmp = getenv("TMPDIR");
    char *work = xasprintf("%s/shadelab-grade-XXXXXX", tmp && *tmp == '/' ? tmp : "/tmp");
    if (!mkdtemp(work)) die("cannot create a private directory %s: %s", work, strerror(errno));

    int passed = 0, failed = 0, status = 0;
    double score = 0, max = 0;
    for (size_t l = 0; l < cfg.nlabs; l++) {
        Lab *lab = &cfg.labs[l];
        lab->work_dir = xasprintf("%s/%s", work, lab->name);
        lab->report_dir = xasprintf("%s/%s", cfg.out, lab->name);
        lab->tap_path = xasprintf("%s/%s.tap", work, lab->name);
        lab->log_path = xasprintf("%s/%s.log", cfg.out, lab->name);
        lab->budget_path = xasprintf("%s/%s.budget", work, lab->name);
        mkdir_p(lab->work_dir);
        mkdir_p(lab->report_dir);
        scan_report_dir(lab, SCAN_REMOVE);
        lab->cache_dir = cfg.producer_cache ? xasprintf("%s", cfg.producer_cache) : make_cache_dir();
        double start = now();
        run_lab(lab);
        lab->seconds = now() - start;
        /* Nothing of the lab may outlive it: the producers' users, and
         * whatever reached this process as an orphan. */
        sandbox_sweep_all();
        sandbox_kill_children();
        if (lab->cache_dir && !cfg.producer_cache) remove_dir(lab->cache_dir);
        if ((lab->kind == RUN_DONE || lab->kind == RUN_KILLED) && !(lab->reported = parse_tap(lab))) parse_log(lab);
        for (size_t i = 0; i < lab->ntests; i++) /* what Criterion said of the tests it was told to skip */
            if (lab->tests[i].unselected) lab->tests[i].failed = 0, buf_free(&lab->tests[i].output);
        if (lab->unknown)
            die("%d test(s) of lab %s are missing from %s (see above)", lab->unknown, lab->name, lab->rubric);
        finish_lab(lab);
        print_lab(lab);
        passed += lab->passed, failed += lab->failed, score += lab->score, max += lab->max;
    }
    for (size_t l = 0; l < cfg.nlabs; l++) {
        Lab *lab = &cfg.labs[l];
        scan_report_dir(lab, SCAN_COPY);
        write_text(lab->log_path, str(&lab->log));
        char *tap = xasprintf("%s/%s.tap", cfg.out, lab->name);
        unlink(tap);
        if (access(lab->tap_path, F_OK) == 0) copy_file(lab->tap_path, tap);
        free(tap);
    }
    remove_dir(work);
    write_json(score);
    write_junit(passed, failed);
    if (cfg.summary) write_summary();

    for (size_t l = 0; l < cfg.nlabs; l++) {
        const Lab *lab = &cfg.labs[l];
        const char *want = cfg.expect == EXPECT_FULL && lab->failed      ? "full marks"
                           : cfg.expect == EXPECT_BELOW && !lab->failed  ? "less than full marks"
                           : cfg.expect == EXPECT_ZERO && lab->score > 0 ? "no points"
                                                                         : NULL;
        if (want) printf("expected %s, but %s scored %.10g / %.10g\n", want, lab->name, lab->score, lab->max);
        if (want) status = 1;
    }
    double seconds = 0;
    for (size_t l = 0; l < cfg.nlabs; l++) seconds += cfg.labs[l].seconds;
    printf("\nscore: %.10g / %.10g\n", score, max);
    printf("tests ran %.1f s\n", seconds);
    printf("%d passed, %d failed\n", passed, failed);
    return status;
}
