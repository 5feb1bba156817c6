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
    cr_expect(strncmp(src.text, "#version 330 core\n#define FOO 1\n#line 2 0\n", 40) == 0, "%s", src.text);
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

Test(shd, error_lines_map_to_original_files) {
    const char *dirs[SHD_MAX_DIRS] = {variant, lab, common};
    shd_source_t src;
    cr_assert(shd_preprocess("main.frag", dirs, NULL, &src));
    /* File 1 is the variant's shadow.glsl: its line 2 holds variant_version. */
    char out[2048];
    shd_map_log(&src, "0:4(3): error: syntax error\n1:2(7): error: `x' undeclared\n", out, sizeof out);
    char want[700];
    snprintf(want, sizeof want, "%s/shadow.glsl:2: error: `x' undeclared", variant);
    cr_expect(strstr(out, want) != NULL, "got:\n%s", out);
    snprintf(want, sizeof want, "%s/main.frag:4: error: syntax error", lab);
    cr_expect(strstr(out, want) != NULL, "got:\n%s", out);
    /* NVIDIA's form. */
    shd_map_log(&src, "2(1) : error C0000: syntax error\n", out, sizeof out);
    snprintf(want, sizeof want, "%s/util.glsl:1: error C0000", common);
    cr_expect(strstr(out, want) != NULL, "got:\n%s", out);
    shd_source_free(&src);
}

Test(shd, line_directives_number_each_file) {
    const char *dirs[SHD_MAX_DIRS] = {variant, lab, common};
    shd_source_t src;
    cr_assert(shd_preprocess("main.frag", dirs, NULL, &src));
    cr_expect(strstr(src.text, "#line 1 1\n// student\n") != NULL, "%s", src.text);
    cr_expect(strstr(src.text, "#line 3 0\n") != NULL, "main.frag resumes at line 3 after its include:\n%s", src.text);
    shd_source_free(&src);
}
