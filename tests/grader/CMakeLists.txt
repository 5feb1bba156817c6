# The grader links no student code: it runs the graded test programs.
add_executable(shadelab_grade grader.c)
set_target_properties(shadelab_grade PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
