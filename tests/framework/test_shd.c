/* Shader files: #include resolution along the search path, include-once,
 * and mapping of driver error lines back to the original files. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <criterion/criterion.h>

#include "shadelab/log.h"
#include "shadelab/shd.h"

static char root[256], variant[300], lab[300], common[300];

static void write_file(const char *dir, const char *name, const char *text) {
    char path[600];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "w");
    cr_assert(f);
    fputs(text, f);
    fclose(f);
}

static void setup(void) {
    snprintf(root, sizeof root, "/tmp/shadelab_shd_XXXXXX");
    cr_assert(mkdtemp(root));
    snprintf(variant, sizeof variant, "%s/variant", root);
    snprintf(lab, sizeof lab, "%s/lab", root);
    snprintf(common, sizeof common, "%s/common", root);
    mkdir(variant, 0755);
    mkdir(lab, 0755);
    mkdir(common, 0755);
    write_file(lab, "main.frag",
               "#version 330 core\n#include \"shadow.glsl\"\n#include \"util.glsl\"\nvoid main() {}\n");
    write_file(lab, "shadow.glsl", "float lab_version;\n");
    write_file(variant, "shadow.glsl", "// student\nfloat variant_version;\n#include \"util.glsl\"\n");
    write_file(common, "util.glsl", "float util;\n");
    write_file(lab, "broken.frag", "#version 330 core\n#include \"missing.glsl\"\n");
    write_file(lab, "cycle_a.glsl", "#include \"cycle_b.glsl\"\nfloat a;\n");
    write_file(lab, "cycle_b.glsl", "#include \"cycle_a.glsl\"\nfloat b;\n");
    write_file(lab, "cycle.frag", "#version 330 core\n#include \"cycle_a.glsl\"\n");
}

TestSuite(shd, .init = setup);

Test(shd, variant_overrides_lab) {
    const char *dirs[SHD_MAX_DIRS] = {variant, lab, common};
    shd_source_t src;
    cr_assert(shd_preprocess("main.frag", dirs, NULL, &src), "%s", log_last_error());
    cr_expect(strstr(src.text, "variant_version") != NULL, "the variant's shadow.glsl should win:\n%s", src.text);
    cr_expect(strstr(src.text, "lab_version") == NULL);
    cr_expect_eq(src.file_count, 3, "main, shadow, util (once): got %d", src.file_count);
    /* util.glsl is included twice but expanded once. */
    cr_expect(strstr(strstr(src.text, "float util;") + 1, "float util;") == NULL, "util.glsl expanded twice");
    shd_source_free(&src);
}

Test(shd, version_stays_first_and_defines_follow) {
    const char *dirs[SHD_MAX_DIRS] = {variant, lab, common};
    shd_source_t src;
    cr_assert(shd_preprocess("main.frag", dirs, "#define FOO 1\n", &src));
    cr_expect(strncmp(src.text, "#version 330 core\n#define FOO 1\n", 32) == 0, "%s", src.text);
    cr_expect(strstr(src.text, "#line") == NULL, "no #line directives: %s", src.text);
    shd_source_free(&src);
}

Test(shd, missing_include_names_file_and_line) {
    const char *dirs[SHD_MAX_DIRS] = {variant, lab, common};
    shd_source_t src;
    log_clear_error();
    cr_expect(!shd_preprocess("broken.frag", dirs, NULL, &src));
    cr_expect(strstr(log_last_error(), "broken.frag:2: cannot find include \"missing.glsl\"") != NULL, "%s",
              log_last_error());
}

Test(shd, missing_file) {
    const char *dirs[SHD_MAX_DIRS] = {variant, lab, common};
    shd_source_t src;
    log_clear_error();
    cr_expect(!shd_preprocess("nope.frag", dirs, NULL, &src));
    cr_expect(strstr(log_last_error(), "cannot find shader \"nope.frag\"") != NULL);
}

Test(shd, include_cycle_terminates) {
    const char *dirs[SHD_MAX_DIRS] = {lab};
    shd_source_t src;
    cr_assert(shd_preprocess("cycle.frag", dirs, NULL, &src));
    cr_expect(strstr(src.text, "float a;") && strstr(src.text, "float b;"));
    shd_source_free(&src);
}

/* The line of the expanded text that holds `needle` (1-based). */
static int line_of(const shd_source_t *src, const char *needle) {
    const char *hit = strstr(src->text, needle);
    cr_assert(hit, "%s not in the expanded text", needle);
    int line = 1;
    for (const char *p = src->text; p < hit; p++) line += *p == '\n';
    return line;
}

Test(shd, error_lines_map_to_original_files) {
    const char *dirs[SHD_MAX_DIRS] = {variant, lab, common};
    shd_source_t src;
    cr_assert(shd_preprocess("main.frag", dirs, "#define A 1\n#define B 2\n", &src));
    int variant_line = line_of(&src, "float variant_version;"), main_line = line_of(&src, "void main()");
    int util_line = line_of(&src, "float util;");
    char log[512], out[2048], want[700];
    /* Mesa's form; the source-string number is 0 whatever the file. */
    snprintf(log, sizeof log, "0:%d(7): error: `x' undeclared\n0:%d(3): error: syntax error\n", variant_line,
             main_line);
    shd_map_log(&src, log, out, sizeof out);
    snprintf(want, sizeof want, "%s/shadow.glsl:2: error: `x' undeclared", variant);
    cr_expect(strstr(out, want) != NULL, "want %s, got:\n%s", want, out);
    snprintf(want, sizeof want, "%s/main.frag:4: error: syntax error", lab);
    cr_expect(strstr(out, want) != NULL, "want %s, got:\n%s", want, out);
    /* NVIDIA's form. */
    snprintf(log, sizeof log, "0(%d) : error C0000: syntax error\n", util_line);
    shd_map_log(&src, log, out, sizeof out);
    snprintf(want, sizeof want, "%s/util.glsl:1: error C0000", common);
    cr_expect(strstr(out, want) != NULL, "want %s, got:\n%s", want, out);
    /* Lines without a location pass through. */
    shd_map_log(&src, "warning: something\n", out, sizeof out);
    cr_expect(strstr(out, "warning: something") != NULL);
    shd_source_free(&src);
}
