/* par — lab parameters declared as data.
 *
 * A lab lists its parameters once (name, type, default, range, help); the
 * same table drives the UI widgets, the `--set name=value` option, the help
 * text, `--list`, and the tests. Values are read by name. */
#ifndef SHADELAB_PAR_H
#define SHADELAB_PAR_H

#include <stdbool.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum par_type_t { PAR_FLOAT = 0, PAR_INT, PAR_BOOL, PAR_ENUM, PAR_VEC3 } par_type_t;

#define PAR_MAX       48
#define PAR_MAX_ITEMS 8

typedef struct par_def_t {
    const char *name;
    par_type_t type;
    float def;                        /* FLOAT, INT, BOOL (0/1), ENUM (item index) */
    float min, max;                   /* FLOAT/INT/VEC3 range; both 0 = unbounded */
    const char *help;                 /* one line: what it means and its unit */
    const char *items[PAR_MAX_ITEMS]; /* ENUM item names */
    float def3[3];                    /* VEC3 default */
    int key;                          /* optional key (GLFW key code, e.g. 'B') that toggles/cycles it */
} par_def_t;

typedef struct par_set_t {
    const par_def_t *defs;
    int count;
    float values[PAR_MAX][3];
    unsigned generation; /* incremented on every change: labs rebuild what depends on it */
} par_set_t;

/* Validates the table (unique names, sane ranges, defaults inside them) and
 * sets every value to its default. */
bool par_init(par_set_t *set, const par_def_t *defs, int count);

int par_find(const par_set_t *set, const char *name); /* index or -1 */

/* Parses "name=value". Unknown names, malformed or out-of-range values log a
 * message that lists what is allowed, and return false (the value is kept). */
bool par_set_string(par_set_t *set, const char *assignment);

float par_f(const par_set_t *set, const char *name);
int par_i(const par_set_t *set, const char *name); /* INT, BOOL, ENUM */
bool par_b(const par_set_t *set, const char *name);
const float *par_v3(const par_set_t *set, const char *name);

/* Sets a value by index, clamped to the range (UI and keys). */
void par_set_value(par_set_t *set, int index, const float v[3]);

/* "name  type  default  [range]  help" lines for --list and the README. */
void par_describe(const par_set_t *set, char *out, int size);

/* Formats the value of parameter `index` as --set would take it. */
void par_format(const par_set_t *set, int index, char *out, int size);

#ifdef __cplusplus
}
#endif
#endif
