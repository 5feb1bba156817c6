# shadelab_add_lab(NAME) — the targets of one lab, in two variants:
#
#   NAME / NAME_solution            the lab program with the student's files
#                                   (from SHADELAB_STUDENT_ROOT) or the solution's
#   test_NAME / test_NAME_solution  the graded Criterion tests linked against each
#
# The student-editable files are listed once, in labs/NAME/STUDENT_FILES; C
# files among them are compiled into the variant, shaders are found at run
# time along the variant's search path (variant dir, lab dir, common/shaders).

function(shadelab_lab_variant lab variant variant_dir)
    set(lab_dir "${CMAKE_SOURCE_DIR}/labs/${lab}")
    file(STRINGS "${lab_dir}/STUDENT_FILES" files REGEX "^[^#]")
    set(student_sources "")
    foreach(f IN LISTS files)
        string(STRIP "${f}" f)
        if(f MATCHES "\\.c$")
            if(NOT EXISTS "${variant_dir}/${f}")
                # A submission without this file gets the handed-out stub.
                list(APPEND student_sources "${lab_dir}/${f}")
            else()
                list(APPEND student_sources "${variant_dir}/${f}")
            endif()
        endif()
    endforeach()
    set(suffix "")
    set(is_solution 0)
    if(variant STREQUAL "solution")
        set(suffix "_solution")
        set(is_solution 1)
    endif()
    set(defs SHADELAB_VARIANT_DIR="${variant_dir}" SHADELAB_LAB_DIR="${lab_dir}"
             SHADELAB_ROOT_DIR="${CMAKE_SOURCE_DIR}" SHADELAB_IS_SOLUTION=${is_solution})

    # The student's code as its own library, so tests and program share it.
    add_library(${lab}${suffix}_student STATIC ${student_sources})
    target_include_directories(${lab}${suffix}_student PUBLIC "${lab_dir}")
    if(NOT is_solution)
        # Work in progress has unused variables: warnings, never errors, in
        # student code (the kit's own code stays -Werror in CI).
        target_compile_options(${lab}${suffix}_student PRIVATE -Wno-error)
    endif()
    target_link_libraries(${lab}${suffix}_student PUBLIC shadelab_common)

    add_executable(${lab}${suffix} "${lab_dir}/lab.c" "${lab_dir}/world.c")
    target_compile_definitions(${lab}${suffix} PRIVATE ${defs})
    target_link_libraries(${lab}${suffix} PRIVATE ${lab}${suffix}_student)
    set_target_properties(${lab}${suffix} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

    if(SHADELAB_TESTS)
        file(GLOB test_sources "${CMAKE_SOURCE_DIR}/tests/${lab}/*.c")
        add_executable(test_${lab}${suffix} ${test_sources} "${lab_dir}/lab.c" "${lab_dir}/world.c")
        target_compile_definitions(test_${lab}${suffix} PRIVATE ${defs} LAB_NO_MAIN
            SHADELAB_GOLDEN_DIR="${CMAKE_SOURCE_DIR}/tests/golden/${lab}"
            SHADELAB_TESTS_SHADER_DIR="${CMAKE_SOURCE_DIR}/tests/${lab}/shaders")
        target_include_directories(test_${lab}${suffix} PRIVATE "${CMAKE_SOURCE_DIR}/tests/common")
        target_link_libraries(test_${lab}${suffix} PRIVATE ${lab}${suffix}_student shadelab_testlib
                              PkgConfig::CRITERION)
        set_target_properties(test_${lab}${suffix} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tests")
    endif()
endfunction()

function(shadelab_add_lab lab)
    if(NOT EXISTS "${CMAKE_SOURCE_DIR}/labs/${lab}/lab.c")
        message(FATAL_ERROR "lab ${lab}: labs/${lab}/lab.c is missing (SHADELAB_LABS names a lab that does not exist)")
    endif()
    shadelab_lab_variant(${lab} student "${SHADELAB_STUDENT_ROOT}/${lab}")
    # A handout has no solutions/: then only the student variant exists.
    if(EXISTS "${CMAKE_SOURCE_DIR}/solutions/${lab}")
        shadelab_lab_variant(${lab} solution "${CMAKE_SOURCE_DIR}/solutions/${lab}")
    endif()
endfunction()
