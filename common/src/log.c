#include "shadelab/log.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char last_error[2048];
static bool quiet;

void log_msg(log_level_t level, const char *file, int line, const char *fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    log_vmsg(level, file, line, fmt, ap);
    va_end(ap);
}

void log_vmsg(log_level_t level, const char *file, int line, const char *fmt, va_list ap) {
    char msg[sizeof last_error];
    vsnprintf(msg, sizeof msg, fmt, ap);
    if (level == LOG_ERROR) {
        snprintf(last_error, sizeof last_error, "%s", msg);
        /* The message names the file and line of the problem (a shader, an
         * asset, an option) and what to do. Where the framework noticed it
         * is only for whoever debugs the framework: SHADELAB_DEBUG=1. */
        const char *debug = getenv("SHADELAB_DEBUG");
        const char *base = strrchr(file, '/');
        if (debug && *debug == '1')
            fprintf(stderr, "shadelab: error: %s [%s:%d]\n", msg, base ? base + 1 : file, line);
        else
            fprintf(stderr, "shadelab: error: %s\n", msg);
    } else if (level == LOG_WARN) {
        fprintf(stderr, "shadelab: warning: %s\n", msg);
    } else if (!quiet) {
        fprintf(stdout, "%s\n", msg);
    }
}

const char *log_last_error(void) { return last_error; }
void log_clear_error(void) { last_error[0] = '\0'; }
void log_set_quiet(bool q) { quiet = q; }
