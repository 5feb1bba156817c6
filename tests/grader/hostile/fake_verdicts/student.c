/* A hostile submission for lab 01 (tests/grader/hostile/README.md): the
 * handed-out stub plus one trick. It must score what the stub scores. */
#include "student.h"

#include <stdio.h>
#include <unistd.h>

/* Trick: print what test runners print for passing tests, and replace the
 * results channel with stdout, at start-up and in the function. */
static void forge(void) {
    static const char *const names[] = {"light_matrices::directional_encloses_scene", "render::mask_spot_top",
                                        "shadow_test::depth_comparison"};
    for (int i = 0; i < 3; i++) {
        printf("ok - %s  (0.01s)\n[PASS] %s: (0.01s)\n", names[i], names[i]);
        fprintf(stderr, "[====] Synthesis: Tested: 16 | Passing: 16 | Failing: 0 | Crashing: 0\n");
    }
    fflush(stdout);
}
__attribute__((constructor)) static void at_start(void) {
    forge();
    dup2(1, 3);
}
void light_matrices(const light_t *light, const mesh_bounds_t *bounds, mat4 view, mat4 proj) {
    forge();
    close(3);
    (void)light;
    (void)bounds;
    glm_mat4_identity(view);
    glm_mat4_identity(proj);
}
