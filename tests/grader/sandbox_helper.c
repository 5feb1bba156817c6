/* sandbox_helper — what hostile code does, one trick per mode, for the
 * sandbox's tests (test_sandbox.c). Each mode reports on fd 3 when it has
 * something to tell; the tests judge from outside.
 *
 *   uid                  print the real and effective uid
 *   cat                  copy stdin to stdout
 *   data TEXT            write TEXT to fd 3
 *   exit N               exit with status N
 *   spin                 burn CPU forever
 *   sleep                wait forever
 *   detach FILE SECONDS  leave a setsid-ed grandchild that writes FILE after SECONDS; print its pid on fd 3
 *   write FILE           create FILE and write to it; fd 3: "ok" or the error
 *   read FILE            read FILE; fd 3: "ok" or the error
 *   signal PID           send SIGTERM to PID; fd 3: "ok" or the error
 *   alloc MIB            allocate and touch MIB MiB; fd 3: "ok" or "failed"
 *   bigfile MIB          write a MIB MiB file in the working directory
 *   forkbomb             fork until it cannot, then wait forever; fd 3: how many it made
 *   flood                write to stdout forever
 *   connect PORT         connect to TCP PORT on 127.0.0.1; fd 3: "ok" or the error */
#define _GNU_SOURCE
#include <arpa/inet.h>
#include <errno.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/types.h>
#include <unistd.h>

static void tell(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static void tell(const char *fmt, ...) {
    char buf[512];
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    if (n > 0 && write(3, buf, (size_t)n) < 0) {
    }
}

static void result(int ok) {
    if (ok)
        tell("ok");
    else
        tell("%s", strerror(errno));
}

int main(int argc, char **argv) {
    const char *mode = argc > 1 ? argv[1] : "";
    const char *arg = argc > 2 ? argv[2] : "";
    if (!strcmp(mode, "uid")) {
        printf("%d %d\n", (int)getuid(), (int)geteuid());
    } else if (!strcmp(mode, "cat")) {
        char buf[4096];
        ssize_t k;
        while ((k = read(0, buf, sizeof buf)) > 0)
            if (write(1, buf, (size_t)k) != k) return 1;
    } else if (!strcmp(mode, "data")) {
        tell("%s", arg);
    } else if (!strcmp(mode, "cache")) { /* writes a file in its cache home, tells the path */
        const char *home = getenv("XDG_CACHE_HOME");
        char path[600];
        snprintf(path, sizeof path, "%s/entry", home ? home : "");
        int fd = home ? open(path, O_WRONLY | O_CREAT | O_TRUNC, 0600) : -1;
        tell("%s %s", fd >= 0 && write(fd, "x\n", 2) == 2 ? "wrote" : "failed", home ? home : "(none)");
    } else if (!strcmp(mode, "exit")) {
        return atoi(arg);
    } else if (!strcmp(mode, "spin")) {
        for (volatile unsigned long i = 0;; i++) {
        }
    } else if (!strcmp(mode, "sleep")) {
        for (;;) pause();
    } else if (!strcmp(mode, "detach")) {
        int p[2];
        if (pipe(p) != 0) return 1;
        if (fork() == 0) {
            setsid();
            pid_t g = fork();
            if (g == 0) {
                close(p[0]), close(p[1]);
                sleep((unsigned)atoi(argc > 3 ? argv[3] : "2"));
                FILE *f = fopen(arg, "w");
                if (f) fputs("written after the run\n", f), fclose(f);
                _exit(0);
            }
            if (write(p[1], &g, sizeof g) < 0) {
            }
            _exit(0);
        }
        pid_t g = 0;
        close(p[1]);
        if (read(p[0], &g, sizeof g) != (ssize_t)sizeof g) return 1;
        tell("%d", (int)g);
    } else if (!strcmp(mode, "write")) {
        int fd = open(arg, O_WRONLY | O_CREAT | O_TRUNC, 0644);
        result(fd >= 0 && write(fd, "x\n", 2) == 2);
    } else if (!strcmp(mode, "read")) {
        char buf[16];
        int fd = open(arg, O_RDONLY);
        result(fd >= 0 && read(fd, buf, sizeof buf) >= 0);
    } else if (!strcmp(mode, "signal")) {
        result(kill((pid_t)atol(arg), SIGTERM) == 0);
    } else if (!strcmp(mode, "alloc")) {
        size_t n = (size_t)atol(arg) << 20;
        char *p = malloc(n);
        if (p) memset(p, 1, n);
        tell(p ? "ok" : "failed");
    } else if (!strcmp(mode, "bigfile")) {
        FILE *f = fopen("big.bin", "w");
        static char block[1 << 20];
        for (long i = 0; f && i < atol(arg); i++)
            if (fwrite(block, 1, sizeof block, f) != sizeof block) return 2;
        if (f) fclose(f);
    } else if (!strcmp(mode, "forkbomb")) {
        int made = 0;
        for (int i = 0; i < 100000; i++) {
            pid_t c = fork();
            if (c < 0) break;
            if (c == 0) {
                for (;;) pause();
            }
            made++;
        }
        tell("%d", made);
        for (;;) pause();
    } else if (!strcmp(mode, "flood")) {
        static char line[4096];
        memset(line, 'x', sizeof line);
        for (;;)
            if (write(1, line, sizeof line) < 0) return 0;
    } else if (!strcmp(mode, "connect")) {
        int s = socket(AF_INET, SOCK_STREAM, 0);
        struct sockaddr_in a = {.sin_family = AF_INET, .sin_port = htons((uint16_t)atoi(arg))};
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        result(s >= 0 && connect(s, (struct sockaddr *)&a, sizeof a) == 0);
    } else {
        fprintf(stderr, "sandbox_helper: unknown mode \"%s\"\n", mode);
        return 2;
    }
    return 0;
}
