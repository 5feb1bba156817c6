/* Parameters: parsing of --set values, ranges, and their error messages. */
#include <string.h>

#include <criterion/criterion.h>

#include "shadelab/log.h"
#include "shadelab/par.h"

static const par_def_t defs[] = {
    {"bias", PAR_FLOAT, .def = 0.005f, .min = 0.0f, .max = 0.05f, .help = "depth offset"},
    {"size", PAR_INT, .def = 3, .min = 1, .max = 7},
    {"pcf", PAR_BOOL, .def = 1},
    {"method", PAR_ENUM, .def = 0, .items = {"uniform", "cascades", "lispsm"}},
    {"pos", PAR_VEC3, .def3 = {1, 2, 3}, .min = -10, .max = 10},
};

static par_set_t set;
static void setup(void) { cr_assert(par_init(&set, defs, 5)); }

TestSuite(par, .init = setup);

Test(par, defaults) {
    cr_expect_float_eq(par_f(&set, "bias"), 0.005f, 1e-9f);
    cr_expect_eq(par_i(&set, "size"), 3);
    cr_expect(par_b(&set, "pcf"));
    cr_expect_eq(par_i(&set, "method"), 0);
    cr_expect_float_eq(par_v3(&set, "pos")[2], 3.0f, 1e-9f);
}

Test(par, valid_assignments) {
    cr_expect(par_set_string(&set, "bias=0.01"));
    cr_expect_float_eq(par_f(&set, "bias"), 0.01f, 1e-7f);
    cr_expect(par_set_string(&set, "size=5"));
    cr_expect_eq(par_i(&set, "size"), 5);
    cr_expect(par_set_string(&set, "pcf=off"));
    cr_expect(!par_b(&set, "pcf"));
    cr_expect(par_set_string(&set, "method=lispsm"));
    cr_expect_eq(par_i(&set, "method"), 2);
    cr_expect(par_set_string(&set, "pos=-1,0.5,4"));
    cr_expect_float_eq(par_v3(&set, "pos")[0], -1.0f, 1e-7f);
}

static void expect_refused(const char *assignment, const char *must_mention) {
    log_clear_error();
    cr_expect(!par_set_string(&set, assignment), "\"%s\" was accepted", assignment);
    cr_expect(strstr(log_last_error(), must_mention) != NULL, "the message for \"%s\" should mention \"%s\": %s",
              assignment, must_mention, log_last_error());
}

Test(par, unknown_name_lists_the_parameters) { expect_refused("biass=1", "bias, size, pcf, method, pos"); }
Test(par, out_of_range_gives_the_range) { expect_refused("bias=0.5", "0..0.05"); }
Test(par, malformed_number) { expect_refused("bias=fast", "not a valid float"); }
Test(par, fractional_int) { expect_refused("size=2.5", "not a valid int"); }
Test(par, bad_enum_lists_items) { expect_refused("method=magic", "uniform|cascades|lispsm"); }
Test(par, bad_bool) { expect_refused("pcf=maybe", "on|off"); }
Test(par, bad_vec3) { expect_refused("pos=1,2", "X,Y,Z"); }
Test(par, vec3_range) { expect_refused("pos=1,2,30", "out of range"); }
Test(par, missing_equals) { expect_refused("bias", "NAME=VALUE"); }

Test(par, refused_value_is_kept) {
    par_set_string(&set, "bias=0.5");
    cr_expect_float_eq(par_f(&set, "bias"), 0.005f, 1e-9f);
}

Test(par, set_value_clamps_and_counts_changes) {
    unsigned g = set.generation;
    par_set_value(&set, 0, (float[3]){1.0f, 0, 0});
    cr_expect_float_eq(par_f(&set, "bias"), 0.05f, 1e-9f);
    cr_expect_neq(set.generation, g);
}

Test(par, table_errors) {
    static const par_def_t dup[] = {{"a", PAR_FLOAT}, {"a", PAR_INT}};
    static const par_def_t bad_default[] = {{"a", PAR_FLOAT, .def = 2, .min = 0, .max = 1}};
    static const par_def_t empty_enum[] = {{"a", PAR_ENUM}};
    par_set_t s;
    cr_expect(!par_init(&s, dup, 2));
    cr_expect(!par_init(&s, bad_default, 1));
    cr_expect(!par_init(&s, empty_enum, 1));
}

Test(par, describe_lists_every_parameter) {
    char text[4096];
    par_describe(&set, text, sizeof text);
    for (int i = 0; i < 5; i++) cr_expect(strstr(text, defs[i].name), "%s missing from: %s", defs[i].name, text);
    cr_expect(strstr(text, "depth offset"));
}
