# Unit tests of common/ (no student code), one Criterion program.
file(GLOB framework_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.c")
add_executable(test_framework ${framework_tests})
target_compile_definitions(test_framework PRIVATE
    SHADELAB_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    SHADELAB_ROOT_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(test_framework PRIVATE shadelab_common PkgConfig::CRITERION)
set_target_properties(test_framework PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tests")
