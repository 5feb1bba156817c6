/* A temporary directory per test (Criterion runs each test in its own
 * process), removed afterwards. */
#ifndef SHADELAB_TEST_TMPDIR_H
#define SHADELAB_TEST_TMPDIR_H

#include <ftw.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <criterion/criterion.h>

static char tmpdir[64];

static int tmpdir_rm_entry(const char *path, const struct stat *sb, int flag, struct FTW *ftw) {
    (void)sb, (void)flag, (void)ftw;
    return remove(path);
}

static inline void tmpdir_create(const char *prefix) {
    snprintf(tmpdir, sizeof tmpdir, "/tmp/%s_XXXXXX", prefix);
    cr_assert_not_null(mkdtemp(tmpdir), "cannot create a temp dir under /tmp");
}

static inline void tmpdir_remove(void) { nftw(tmpdir, tmpdir_rm_entry, 8, FTW_DEPTH | FTW_PHYS); }

/* tmpdir/name in a static buffer (valid until the next call). */
static inline const char *tmp_path(const char *name) {
    static char buf[256];
    snprintf(buf, sizeof buf, "%s/%s", tmpdir, name);
    return buf;
}

#endif
