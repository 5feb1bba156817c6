#include "shadelab/log.h"

#include <stdio.h>
#include <string.h>

static char last_error[2048];
static bool quiet;

void log_msg(log_level_t level, const char *file, int line, const char *fmt, ...) {
    char msg[sizeof last_error];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (level == LOG_ERROR) {
        snprintf(last_error, sizeof last_error, "%s", msg);
        /* file:line of the framework's source (its base name) says where it
         * was noticed; the message itself says what to fix. */
        const char *base = strrchr(file, '/');
        fprintf(stderr, "%s:%d: error: %s\n", base ? base + 1 : file, line, msg);
    } else if (level == LOG_WARN) {
        fprintf(stderr, "shadelab: warning: %s\n", msg);
    } else if (!quiet) {
        fprintf(stdout, "%s\n", msg);
    }
}

const char *log_last_error(void) { return last_error; }
void log_clear_error(void) { last_error[0] = '\0'; }
void log_set_quiet(bool q) { quiet = q; }
