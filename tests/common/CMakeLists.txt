# Shared machinery of the graded tests: oracles, comparisons, report images.
add_library(shadelab_testlib STATIC oracle.c probe.c glstate.c)
target_include_directories(shadelab_testlib PUBLIC .)
target_link_libraries(shadelab_testlib PUBLIC shadelab_common PkgConfig::CRITERION)
