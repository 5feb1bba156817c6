#include "shadelab/par.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "shadelab/log.h"

static const char *type_name(par_type_t t) {
    switch (t) {
    case PAR_FLOAT: return "float";
    case PAR_INT: return "int";
    case PAR_BOOL: return "bool";
    case PAR_ENUM: return "enum";
    case PAR_VEC3: return "vec3";
    }
    return "?";
}

static bool has_range(const par_def_t *d) { return d->min != 0.0f || d->max != 0.0f; }

static void range_text(const par_def_t *d, char *out, int size) {
    out[0] = '\0';
    if (d->type == PAR_ENUM) {
        int used = 0;
        for (int i = 0; i < PAR_MAX_ITEMS && d->items[i] && used < size; i++)
            used += snprintf(out + used, (size_t)(size - used), "%s%s", i ? "|" : "", d->items[i]);
    } else if (d->type == PAR_BOOL) {
        snprintf(out, (size_t)size, "on|off");
    } else if (has_range(d)) {
        snprintf(out, (size_t)size, "%g..%g", d->min, d->max);
    }
}

bool par_init(par_set_t *s, const par_def_t *defs, int count) {
    memset(s, 0, sizeof *s);
    if (count < 0 || count > PAR_MAX) {
        log_error("a lab declares %d parameters; at most %d are supported", count, PAR_MAX);
        return false;
    }
    s->defs = defs;
    s->count = count;
    for (int i = 0; i < count; i++) {
        const par_def_t *d = &defs[i];
        if (!d->name || !*d->name) {
            log_error("parameter %d has no name", i);
            return false;
        }
        for (int j = 0; j < i; j++)
            if (strcmp(defs[j].name, d->name) == 0) {
                log_error("parameter \"%s\" is declared twice", d->name);
                return false;
            }
        if (d->type == PAR_ENUM && !d->items[0]) {
            log_error("enum parameter \"%s\" has no items", d->name);
            return false;
        }
        if (d->type == PAR_VEC3)
            memcpy(s->values[i], d->def3, sizeof d->def3);
        else
            s->values[i][0] = d->def;
        if ((d->type == PAR_FLOAT || d->type == PAR_INT) && has_range(d) && (d->def < d->min || d->def > d->max)) {
            log_error("parameter \"%s\": default %g is outside its range %g..%g", d->name, d->def, d->min, d->max);
            return false;
        }
    }
    return true;
}

int par_find(const par_set_t *s, const char *name) {
    for (int i = 0; i < s->count; i++)
        if (strcmp(s->defs[i].name, name) == 0) return i;
    return -1;
}

static int must_find(const par_set_t *s, const char *name) {
    int i = par_find(s, name);
    if (i < 0) log_error("internal: the lab reads parameter \"%s\", which it does not declare", name);
    return i;
}

static bool parse_number(const char *text, float *out) {
    char *end;
    errno = 0;
    double v = strtod(text, &end);
    while (*end == ' ') end++;
    if (end == text || *end || errno || !isfinite(v)) return false;
    *out = (float)v;
    return true;
}

bool par_set_string(par_set_t *s, const char *assignment) {
    const char *eq = strchr(assignment, '=');
    char name[64];
    if (!eq || eq == assignment || (size_t)(eq - assignment) >= sizeof name) {
        log_error("--set \"%s\": expected NAME=VALUE, e.g. --set bias=0.005", assignment);
        return false;
    }
    snprintf(name, sizeof name, "%.*s", (int)(eq - assignment), assignment);
    const char *text = eq + 1;
    int i = par_find(s, name);
    if (i < 0) {
        char names[1024] = "";
        int used = 0;
        for (int k = 0; k < s->count && used < (int)sizeof names; k++)
            used += snprintf(names + used, sizeof names - (size_t)used, "%s%s", k ? ", " : "", s->defs[k].name);
        log_error("--set %s: unknown parameter \"%s\"; this lab has: %s (see --list)", assignment, name,
                  s->count ? names : "none");
        return false;
    }
    const par_def_t *d = &s->defs[i];
    char range[256];
    range_text(d, range, sizeof range);
    float v[3] = {0};
    bool ok = true;
    switch (d->type) {
    case PAR_FLOAT:
    case PAR_INT: ok = parse_number(text, &v[0]) && (d->type == PAR_FLOAT || v[0] == floorf(v[0])); break;
    case PAR_BOOL:
        if (!strcasecmp(text, "on") || !strcasecmp(text, "true") || !strcmp(text, "1"))
            v[0] = 1.0f;
        else if (!strcasecmp(text, "off") || !strcasecmp(text, "false") || !strcmp(text, "0"))
            v[0] = 0.0f;
        else
            ok = false;
        break;
    case PAR_ENUM:
        ok = false;
        for (int k = 0; k < PAR_MAX_ITEMS && d->items[k]; k++)
            if (!strcasecmp(text, d->items[k])) {
                v[0] = (float)k;
                ok = true;
            }
        break;
    case PAR_VEC3: ok = sscanf(text, "%f,%f,%f", &v[0], &v[1], &v[2]) == 3; break;
    }
    if (!ok) {
        log_error("--set %s: \"%s\" is not a valid %s for %s (allowed: %s)", assignment, text, type_name(d->type), name,
                  d->type == PAR_VEC3 ? "X,Y,Z" : (range[0] ? range : "a number"));
        return false;
    }
    if ((d->type == PAR_FLOAT || d->type == PAR_INT || d->type == PAR_VEC3) && has_range(d)) {
        for (int c = 0; c < (d->type == PAR_VEC3 ? 3 : 1); c++)
            if (v[c] < d->min || v[c] > d->max) {
                log_error("--set %s: %g is out of range for %s (allowed: %g..%g)", assignment, v[c], name, d->min,
                          d->max);
                return false;
            }
    }
    memcpy(s->values[i], v, sizeof v);
    s->generation++;
    return true;
}

float par_f(const par_set_t *s, const char *name) {
    int i = must_find(s, name);
    return i < 0 ? 0.0f : s->values[i][0];
}

int par_i(const par_set_t *s, const char *name) { return (int)lroundf(par_f(s, name)); }
bool par_b(const par_set_t *s, const char *name) { return par_f(s, name) != 0.0f; }

const float *par_v3(const par_set_t *s, const char *name) {
    static const float zero[3];
    int i = must_find(s, name);
    return i < 0 ? zero : s->values[i];
}

void par_set_value(par_set_t *s, int i, const float v[3]) {
    if (i < 0 || i >= s->count) return;
    const par_def_t *d = &s->defs[i];
    float nv[3] = {v[0], v[1], v[2]};
    int n = d->type == PAR_VEC3 ? 3 : 1;
    for (int c = 0; c < n; c++) {
        if (has_range(d)) nv[c] = fminf(fmaxf(nv[c], d->min), d->max);
        if (d->type == PAR_INT || d->type == PAR_ENUM || d->type == PAR_BOOL) nv[c] = roundf(nv[c]);
    }
    if (memcmp(nv, s->values[i], sizeof nv) != 0) {
        memcpy(s->values[i], nv, sizeof nv);
        s->generation++;
    }
}

void par_format(const par_set_t *s, int i, char *out, int size) {
    const par_def_t *d = &s->defs[i];
    const float *v = s->values[i];
    switch (d->type) {
    case PAR_FLOAT: snprintf(out, (size_t)size, "%g", v[0]); break;
    case PAR_INT: snprintf(out, (size_t)size, "%d", (int)v[0]); break;
    case PAR_BOOL: snprintf(out, (size_t)size, "%s", v[0] != 0.0f ? "on" : "off"); break;
    case PAR_ENUM: snprintf(out, (size_t)size, "%s", d->items[(int)v[0]] ? d->items[(int)v[0]] : "?"); break;
    case PAR_VEC3: snprintf(out, (size_t)size, "%g,%g,%g", v[0], v[1], v[2]); break;
    }
}

void par_describe(const par_set_t *s, char *out, int size) {
    int used = 0;
    out[0] = '\0';
    for (int i = 0; i < s->count && used < size; i++) {
        char value[64], range[256];
        par_format(s, i, value, sizeof value);
        range_text(&s->defs[i], range, sizeof range);
        used += snprintf(out + used, (size_t)(size - used), "  %-18s %-5s = %-10s %-24s %s\n", s->defs[i].name,
                         type_name(s->defs[i].type), value, range, s->defs[i].help ? s->defs[i].help : "");
    }
}
