# Shared machinery of the graded tests, in two halves that never meet in one
# process: the judges' (oracles, comparisons, report images, running the
# producer in the sandbox) and the producers' (the producer program's main,
# the common cases, GL state recording). See judge.h and producer.h.
add_library(shadelab_judgelib STATIC judge.c oracle.c wire.c glstate.c stencil_sim.c)
target_include_directories(shadelab_judgelib PUBLIC .)
target_link_libraries(shadelab_judgelib PUBLIC shadelab_common shadelab_sandbox PkgConfig::CRITERION)

add_library(shadelab_producerlib STATIC producer.c wire.c glstate.c)
target_include_directories(shadelab_producerlib PUBLIC .)
target_link_libraries(shadelab_producerlib PUBLIC shadelab_common)
