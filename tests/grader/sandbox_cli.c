/* shadelab_grade sandbox — the sandbox from the command line, for the
 * launcher's steps that run untrusted code (building a submission):
 *
 *   shadelab_grade sandbox [--cpu S] [--wall S] [--memory MIB] [--processes N]
 *                          [--file-size MIB] [--read PATH]... [--write PATH]...
 *                          [--env NAME=VALUE]... [--output-limit BYTES] [--quiet]
 *                          --workdir DIR -- PROGRAM [ARGS...]
 *
 * The program's stdout and stderr come out on stdout. The exit status is the
 * program's, 128 + N when signal N killed it, 124 when it ran out of time,
 * and 125 when it could not be started (a message on stderr says which,
 * unless --quiet). */
#define _GNU_SOURCE
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "sandbox.h"

int sandbox_main(int argc, char **argv);

static int usage(const char *why) {
    fprintf(stderr,
            "shadelab_grade sandbox: %s\nusage: shadelab_grade sandbox [--cpu S] [--wall S] [--memory MIB] "
            "[--processes N] [--file-size MIB] [--read PATH]... [--write PATH]... [--env NAME=VALUE]... "
            "[--output-limit BYTES] [--quiet] --workdir DIR -- PROGRAM [ARGS...]\n",
            why);
    return 125;
}

static bool number(const char *s, double lo, double hi, double *out) {
    char *end;
    double v = s ? strtod(s, &end) : 0;
    if (!s || end == s || *end || !(v >= lo && v <= hi)) return false;
    *out = v;
    return true;
}

int sandbox_main(int argc, char **argv) {
    const char **reads = calloc((size_t)argc + 1, sizeof *reads), **writes = calloc((size_t)argc + 1, sizeof *writes);
    const char **env = calloc((size_t)argc + 1, sizeof *env);
    int nr = 0, nw = 0, ne = 0, i = 2;
    bool quiet = false;
    sandbox_desc_t d = {0};
    for (; i < argc && strcmp(argv[i], "--"); i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        double x;
        if (!strcmp(a, "--quiet")) {
            quiet = true;
            continue;
        }
        if (!v) return usage("an option needs a value");
        i++;
        if (!strcmp(a, "--read"))
            reads[nr++] = v;
        else if (!strcmp(a, "--write"))
            writes[nw++] = v;
        else if (!strcmp(a, "--env") && strchr(v, '='))
            env[ne++] = v;
        else if (!strcmp(a, "--workdir"))
            d.workdir = v;
        else if (!strcmp(a, "--cpu") && number(v, 0.1, 86400, &x))
            d.cpu_seconds = x;
        else if (!strcmp(a, "--wall") && number(v, 0.1, 86400, &x))
            d.wall_seconds = x;
        else if (!strcmp(a, "--memory") && number(v, 16, 1 << 20, &x))
            d.memory = (size_t)x << 20;
        else if (!strcmp(a, "--file-size") && number(v, 1, 1 << 20, &x))
            d.file_size = (size_t)x << 20;
        else if (!strcmp(a, "--processes") && number(v, 1, 100000, &x))
            d.processes = (int)x;
        else if (!strcmp(a, "--output-limit") && number(v, 1, 1e12, &x))
            d.output_limit = (size_t)x;
        else
            return usage("unknown option or bad value");
    }
    if (i + 1 >= argc || !d.workdir) return usage("give --workdir DIR and -- PROGRAM");
    d.argv = (const char *const *)argv + i + 1;
    d.read_paths = reads, d.write_paths = writes, d.env = env;
    sandbox_result_t r;
    if (!sandbox_run(&d, &r)) {
        fprintf(stderr, "shadelab_grade sandbox: %s\n", r.error);
        return 125;
    }
    fwrite(r.output, 1, r.output_size, stdout);
    if (r.output_truncated) printf("\n[the output was cut here]\n");
    fflush(stdout);
    char why[600];
    sandbox_describe_end(&r, &d, why, sizeof why);
    int status = r.end == SANDBOX_EXITED                                     ? r.code
                 : r.end == SANDBOX_SIGNALED                                 ? 128 + r.code
                 : r.end == SANDBOX_CPU_LIMIT || r.end == SANDBOX_WALL_LIMIT ? 124
                                                                             : 125;
    if (!quiet && status != 0) fprintf(stderr, "shadelab_grade sandbox: %s %s\n", d.argv[0], why);
    sandbox_result_free(&r);
    return status;
}
