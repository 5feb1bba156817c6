# The grader links no student code: it runs the judges (the graded test
# programs, built from the kit alone) and, through the sandbox, the
# submission's build and its lab processes.
add_library(shadelab_sandbox STATIC sandbox.c)
target_include_directories(shadelab_sandbox PUBLIC .)
target_link_libraries(shadelab_sandbox PUBLIC m)
add_executable(shadelab_grade grader.c sandbox_cli.c)
target_link_libraries(shadelab_grade PRIVATE shadelab_sandbox)
set_target_properties(shadelab_grade PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

if(SHADELAB_TESTS)
    add_executable(sandbox_helper sandbox_helper.c)
    set_target_properties(sandbox_helper PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tests/sandbox")
    # The grader's parts: the sandbox, and the record streams judges read.
    add_executable(test_grader test_sandbox.c test_wire.c "${CMAKE_SOURCE_DIR}/tests/common/wire.c")
    target_include_directories(test_grader PRIVATE "${CMAKE_SOURCE_DIR}/tests/common")
    target_link_libraries(test_grader PRIVATE shadelab_sandbox shadelab_common PkgConfig::CRITERION)
    target_compile_definitions(test_grader PRIVATE
        SANDBOX_HELPER="$<TARGET_FILE:sandbox_helper>" SANDBOX_HELPER_DIR="$<TARGET_FILE_DIR:sandbox_helper>")
    add_dependencies(test_grader sandbox_helper)
    set_target_properties(test_grader PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tests")
endif()
