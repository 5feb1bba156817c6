# Unit tests of common/ (no student code), one Criterion program.
file(GLOB framework_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.c")
# The tests of lab 08's answers (test_env_reference.c) need them: a handout
# without them leaves those tests out.
if(NOT TARGET shadelab_env)
    list(FILTER framework_tests EXCLUDE REGEX "test_env_reference\\.c$")
endif()
# Lab 11's answers likewise (test_sh_reference.c).
if(NOT TARGET shadelab_sh)
    list(FILTER framework_tests EXCLUDE REGEX "test_sh_reference\\.c$")
endif()
add_executable(test_framework ${framework_tests})
target_compile_definitions(test_framework PRIVATE
    SHADELAB_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    SHADELAB_ROOT_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(test_framework PRIVATE shadelab_common PkgConfig::CRITERION)
if(TARGET shadelab_env)
    target_link_libraries(test_framework PRIVATE shadelab_env)
endif()
if(TARGET shadelab_sh)
    target_link_libraries(test_framework PRIVATE shadelab_sh)
endif()
set_target_properties(test_framework PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tests")
