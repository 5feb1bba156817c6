/* log — one place for diagnostics.
 *
 * Every failure in the framework is reported as "file:line: what went wrong"
 * followed by how to fix it, and then returned to the caller as a status.
 * The framework never calls exit(). */
#ifndef SHADELAB_LOG_H
#define SHADELAB_LOG_H

#include <stdarg.h>
#include <stdbool.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum log_level_t { LOG_INFO, LOG_WARN, LOG_ERROR } log_level_t;

/* Prints "shadelab: error: <msg>" (with the source position for errors) to
 * stderr and keeps a copy as the last error (see log_last_error). */
void log_msg(log_level_t level, const char *file, int line, const char *fmt, ...) __attribute__((format(printf, 4, 5)));
void log_vmsg(log_level_t level, const char *file, int line, const char *fmt, va_list ap);

/* The text of the most recent LOG_ERROR message ("" when none). Tests use it to
 * check that a failure said the right thing; the UI shows it on screen. */
const char *log_last_error(void);
void log_clear_error(void);

/* When quiet, LOG_INFO messages are not printed (errors always are). */
void log_set_quiet(bool quiet);

#define log_info(...)  log_msg(LOG_INFO, __FILE__, __LINE__, __VA_ARGS__)
#define log_warn(...)  log_msg(LOG_WARN, __FILE__, __LINE__, __VA_ARGS__)
#define log_error(...) log_msg(LOG_ERROR, __FILE__, __LINE__, __VA_ARGS__)

#ifdef __cplusplus
}
#endif
#endif
