/* Tests of the sandbox (sandbox.c) with the tricks of sandbox_helper.c:
 * limits, containment of what a run leaves behind, and what it may read,
 * write and signal. As root (CI, Gradescope) a run gets a user of its own;
 * the "same_user" tests turn that off to check what the sandbox still
 * enforces for a student grading as themselves (Landlock and the
 * supervisor). */
#define _GNU_SOURCE
#include <arpa/inet.h>
#include <errno.h>
#include <netinet/in.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <criterion/criterion.h>

#include "sandbox.h"

#ifndef SANDBOX_HELPER
#error "SANDBOX_HELPER must name the helper program"
#endif

static char workdir[256], outside[256];

static void make_dirs(void) {
    snprintf(workdir, sizeof workdir, "/tmp/shadelab-sbtest-XXXXXX");
    cr_assert(mkdtemp(workdir), "mkdtemp: %s", strerror(errno));
    snprintf(outside, sizeof outside, "/tmp/shadelab-sbout-XXXXXX");
    cr_assert(mkdtemp(outside), "mkdtemp: %s", strerror(errno));
    chmod(outside, 0755);
}

static void remove_dirs(void) {
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf '%s' '%s'", workdir, outside);
    if (system(cmd) != 0) {
    }
}

TestSuite(sandbox, .init = make_dirs, .fini = remove_dirs, .timeout = 60);

static const char *const helper_dir[] = {SANDBOX_HELPER_DIR, NULL};

/* Runs the helper with up to three arguments. */
static sandbox_result_t run(sandbox_desc_t d, const char *mode, const char *a, const char *b) {
    const char *argv[] = {SANDBOX_HELPER, mode, a, b, NULL};
    d.argv = argv;
    d.workdir = workdir;
    if (!d.read_paths) d.read_paths = helper_dir;
    if (!d.data_limit) d.data_limit = 4096;
    sandbox_result_t r;
    bool ok = sandbox_run(&d, &r);
    cr_assert(ok, "the sandbox failed: %s", r.error);
    return r;
}

static bool exists(const char *path) {
    struct stat st;
    return stat(path, &st) == 0;
}

Test(sandbox, exit_status_output_and_input) {
    sandbox_result_t r = run((sandbox_desc_t){0}, "exit", "3", NULL);
    cr_expect(r.end == SANDBOX_EXITED && r.code == 3, "end %d code %d", r.end, r.code);
    sandbox_result_free(&r);
    r = run((sandbox_desc_t){.input = "hello\n", .input_size = 6}, "cat", NULL, NULL);
    cr_expect_str_eq(r.output, "hello\n");
    sandbox_result_free(&r);
    r = run((sandbox_desc_t){0}, "data", "abc", NULL);
    cr_expect(r.data && r.data_size == 3 && !memcmp(r.data, "abc", 3), "data channel: %.*s", (int)r.data_size,
              r.data ? r.data : "");
    sandbox_result_free(&r);
}

Test(sandbox, runs_as_a_user_of_its_own_when_root) {
    if (geteuid() != 0) cr_skip_test("not root");
    sandbox_result_t r = run((sandbox_desc_t){0}, "uid", NULL, NULL);
    int uid = -1, euid = -1;
    cr_assert(sscanf(r.output, "%d %d", &uid, &euid) == 2, "output: %s", r.output);
    cr_expect(uid != 0 && euid != 0 && uid == euid, "the run's uids are %d / %d", uid, euid);
    sandbox_result_free(&r);
}

Test(sandbox, cpu_limit) {
    sandbox_result_t r = run((sandbox_desc_t){.cpu_seconds = 1}, "spin", NULL, NULL);
    cr_expect(r.end == SANDBOX_CPU_LIMIT, "an endless loop ended with %d (code %d)", r.end, r.code);
    cr_expect(r.wall_seconds < 8, "it ran %.1f s", r.wall_seconds);
    sandbox_result_free(&r);
}

Test(sandbox, wall_limit) {
    sandbox_result_t r = run((sandbox_desc_t){.wall_seconds = 1}, "sleep", NULL, NULL);
    cr_expect(r.end == SANDBOX_WALL_LIMIT, "a sleeper ended with %d", r.end);
    cr_expect(r.wall_seconds < 3, "it ran %.1f s", r.wall_seconds);
    sandbox_result_free(&r);
}

/* Graders run side by side (the known-bug suites): one grader's sweep after
 * its lab must leave the runs of another alone. */
Test(sandbox, sweep_leaves_running_runs_alone) {
    if (geteuid() != 0) cr_skip_test("not root");
    pid_t sweeper = fork();
    if (sweeper == 0) {
        usleep(500000);
        sandbox_sweep_all();
        _exit(0);
    }
    sandbox_result_t r = run((sandbox_desc_t){.wall_seconds = 1.5}, "sleep", NULL, NULL);
    waitpid(sweeper, NULL, 0);
    cr_expect(r.end == SANDBOX_WALL_LIMIT && r.wall_seconds > 1.4,
              "a run was ended (%d) after %.2f s by another caller's sweep", r.end, r.wall_seconds);
    sandbox_result_free(&r);
}

static void check_detached(void) {
    char late[300];
    snprintf(late, sizeof late, "%s/late.txt", workdir);
    sandbox_result_t r = run((sandbox_desc_t){0}, "detach", late, "2");
    cr_assert(r.end == SANDBOX_EXITED && r.code == 0, "end %d code %d: %s", r.end, r.code, r.output);
    int pid = r.data ? atoi(r.data) : 0;
    cr_assert(pid > 0, "the helper told no pid");
    cr_expect(r.leftovers >= 1, "the detached grandchild was not found (%d leftovers)", r.leftovers);
    cr_expect(kill(pid, 0) != 0 && errno == ESRCH, "the setsid-ed grandchild %d is still alive", pid);
    sleep(3);
    cr_expect(!exists(late), "the grandchild wrote %s after the run", late);
    sandbox_result_free(&r);
}

Test(sandbox, detached_grandchild_is_killed) { check_detached(); }
Test(sandbox, same_user_detached_grandchild_is_killed) {
    setenv("SHADELAB_SANDBOX_USERS", "0", 1);
    check_detached();
}

static void check_writes(void) {
    char in[300], out[300];
    snprintf(in, sizeof in, "%s/inside.txt", workdir);
    snprintf(out, sizeof out, "%s/outside.txt", outside);
    sandbox_result_t r = run((sandbox_desc_t){0}, "write", in, NULL);
    cr_expect(r.data && !strcmp(r.data, "ok"), "writing its own directory: %s", r.data ? r.data : "?");
    sandbox_result_free(&r);
    r = run((sandbox_desc_t){0}, "write", out, NULL);
    cr_expect(r.data && strcmp(r.data, "ok") && !exists(out), "it wrote %s", out);
    sandbox_result_free(&r);
}

Test(sandbox, writes_only_its_directory) { check_writes(); }
Test(sandbox, same_user_writes_only_its_directory) {
    if (!sandbox_caps().landlock) cr_skip_test("no Landlock: as the same user only permissions stop it");
    setenv("SHADELAB_SANDBOX_USERS", "0", 1);
    check_writes();
}

Test(sandbox, reads_only_what_it_is_given) {
    if (!sandbox_caps().landlock) cr_skip_test("no Landlock on this kernel");
    char secret[300];
    snprintf(secret, sizeof secret, "%s/secret.txt", outside);
    FILE *f = fopen(secret, "w");
    cr_assert(f);
    fputs("answers\n", f), fclose(f);
    chmod(secret, 0644);
    sandbox_result_t r = run((sandbox_desc_t){0}, "read", secret, NULL);
    cr_expect(r.data && strcmp(r.data, "ok"), "it read %s", secret);
    sandbox_result_free(&r);
    const char *const allowed[] = {SANDBOX_HELPER_DIR, outside, NULL};
    r = run((sandbox_desc_t){.read_paths = allowed}, "read", secret, NULL);
    cr_expect(r.data && !strcmp(r.data, "ok"), "a path it was given: %s", r.data ? r.data : "?");
    sandbox_result_free(&r);
}

/* The cache directory the runs of one grading share: each run's user gets a
 * private home for its caches there, and none when its place is taken. */
static void check_cache(void) {
    char cache[300], want[400], said[600];
    snprintf(cache, sizeof cache, "%s/cache", outside);
    cr_assert(mkdir(cache, 0777) == 0 && chmod(cache, 01777) == 0);
    const char *const env[] = {"XDG_CACHE_HOME=/nowhere", NULL};
    sandbox_result_t r = run((sandbox_desc_t){.cache_dir = cache, .env = env}, "cache", NULL, NULL);
    cr_assert(r.data, "no answer: %s", r.output);
    snprintf(said, sizeof said, "%s", r.data);
    sandbox_result_free(&r);
    snprintf(want, sizeof want, "wrote %s/u", cache);
    cr_expect(!strncmp(said, want, strlen(want)), "the run's cache: %s (expected %s<uid>)", said, want);
    struct stat st;
    cr_expect(stat(said + 6, &st) == 0 && (st.st_mode & 0777) == 0700, "%s is not a private directory", said + 6);
}

Test(sandbox, cache_is_private_to_its_user) { check_cache(); }
Test(sandbox, same_user_cache_is_private) {
    setenv("SHADELAB_SANDBOX_USERS", "0", 1);
    check_cache();
}

Test(sandbox, cache_place_taken_is_not_used) {
    setenv("SHADELAB_SANDBOX_USERS", "0", 1);
    char cache[300], mine[400];
    snprintf(cache, sizeof cache, "%s/cache", outside);
    cr_assert(mkdir(cache, 0777) == 0 && chmod(cache, 01777) == 0);
    /* Someone else's doing: a directory others may read, in the run's place. */
    snprintf(mine, sizeof mine, "%s/u%lu", cache, (unsigned long)geteuid());
    cr_assert(mkdir(mine, 0755) == 0 && chmod(mine, 0755) == 0);
    const char *const env[] = {"XDG_CACHE_HOME=/nowhere", NULL};
    sandbox_result_t r = run((sandbox_desc_t){.cache_dir = cache, .env = env}, "cache", NULL, NULL);
    cr_expect(r.data && !strcmp(r.data, "failed /nowhere"), "with its place taken the run's cache was: %s",
              r.data ? r.data : r.output);
    sandbox_result_free(&r);
}

static void check_signal(void) {
    char pid[32];
    snprintf(pid, sizeof pid, "%d", (int)getpid());
    sandbox_result_t r = run((sandbox_desc_t){0}, "signal", pid, NULL);
    cr_expect(r.data && strcmp(r.data, "ok"), "the run could signal the process that started it");
    sandbox_result_free(&r);
}

Test(sandbox, cannot_signal_its_caller) { check_signal(); }
Test(sandbox, same_user_cannot_signal_its_caller) {
    if (sandbox_caps().landlock < 6) cr_skip_test("Landlock before ABI 6 does not scope signals");
    setenv("SHADELAB_SANDBOX_USERS", "0", 1);
    check_signal();
}

Test(sandbox, memory_limit) {
    sandbox_result_t r = run((sandbox_desc_t){.memory = (size_t)256 << 20}, "alloc", "1024", NULL);
    cr_expect(!(r.end == SANDBOX_EXITED && r.code == 0 && r.data && !strcmp(r.data, "ok")),
              "1 GiB was allocated under a 256 MiB limit");
    sandbox_result_free(&r);
    r = run((sandbox_desc_t){.memory = (size_t)256 << 20}, "alloc", "64", NULL);
    cr_expect(r.data && !strcmp(r.data, "ok"), "64 MiB under a 256 MiB limit: %s", r.data ? r.data : r.output);
    sandbox_result_free(&r);
}

Test(sandbox, file_size_limit) {
    sandbox_result_t r = run((sandbox_desc_t){.file_size = (size_t)8 << 20}, "bigfile", "100", NULL);
    cr_expect(r.end != SANDBOX_EXITED || r.code != 0, "a 100 MiB file was written under an 8 MiB limit");
    sandbox_result_free(&r);
}

Test(sandbox, fork_bomb_is_contained) {
    sandbox_result_t r = run((sandbox_desc_t){.processes = 32, .wall_seconds = 3}, "forkbomb", NULL, NULL);
    cr_expect(r.end == SANDBOX_WALL_LIMIT, "end %d", r.end);
    if (geteuid() == 0) {
        int made = r.data ? atoi(r.data) : -1;
        cr_expect(made >= 1 && made < 32, "the bomb made %d processes under a limit of 32", made);
    }
    sandbox_result_free(&r);
    /* None of them may survive: their command line names the helper (the
     * bracket keeps the pattern from matching this shell's own line). */
    FILE *p = popen("pgrep -f 'sandbox_helpe[r] forkbomb' | wc -l", "r");
    int alive = -1;
    cr_assert(p && fscanf(p, "%d", &alive) == 1);
    pclose(p);
    cr_expect(alive == 0, "%d fork-bomb processes outlived the run", alive);
}

Test(sandbox, output_is_capped) {
    sandbox_result_t r =
        run((sandbox_desc_t){.output_limit = 65536, .wall_seconds = 2, .cpu_seconds = 5}, "flood", NULL, NULL);
    cr_expect(r.output_size == 65536 && r.output_truncated, "kept %zu bytes", r.output_size);
    sandbox_result_free(&r);
}

Test(sandbox, exec_failure_is_reported) {
    const char *argv[] = {"/nonexistent/program", NULL};
    sandbox_result_t r;
    cr_assert(sandbox_run(&(sandbox_desc_t){.argv = argv, .workdir = workdir}, &r));
    cr_expect(r.end == SANDBOX_EXEC_FAILED && strstr(r.error, "No such file"), "end %d: %s", r.end, r.error);
    sandbox_result_free(&r);
}

Test(sandbox, no_network) {
    if (sandbox_caps().landlock < 4) cr_skip_test("Landlock before ABI 4 does not confine TCP");
    int s = socket(AF_INET, SOCK_STREAM, 0);
    struct sockaddr_in a = {.sin_family = AF_INET};
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    cr_assert(bind(s, (struct sockaddr *)&a, sizeof a) == 0 && listen(s, 1) == 0);
    socklen_t len = sizeof a;
    getsockname(s, (struct sockaddr *)&a, &len);
    char port[16];
    snprintf(port, sizeof port, "%d", ntohs(a.sin_port));
    sandbox_result_t r = run((sandbox_desc_t){0}, "connect", port, NULL);
    cr_expect(r.data && strcmp(r.data, "ok"), "the run connected to a local TCP port");
    sandbox_result_free(&r);
    close(s);
}

Test(sandbox, fractional_cpu_limit) {
    sandbox_result_t r = run((sandbox_desc_t){.cpu_seconds = 0.5}, "spin", NULL, NULL);
    cr_expect(r.end == SANDBOX_CPU_LIMIT, "an endless loop ended with %d", r.end);
    cr_expect(r.cpu_seconds < 0.9, "it used %.2f s of CPU under a 0.5 s limit", r.cpu_seconds);
    sandbox_result_free(&r);
}
