# shadelab_add_lab(NAME) — the targets of one lab, in two variants:
#
#   NAME / NAME_solution            the lab program with the student's files
#                                   (from SHADELAB_STUDENT_ROOT) or the solution's
#   produce_NAME / produce_NAME_solution  the producers of the graded tests,
#                                   built with each variant's files
#   test_NAME                       the judge: the graded Criterion tests with the
#                                   lab's world alone (no student code)
#
# The student-editable files are listed once, in labs/NAME/STUDENT_FILES; C
# files among them are compiled into the variant, shaders are found at run
# time along the variant's search path (variant dir, lab dir, common/shaders).

# Answers: a lab's exercise solved by the kit, as a library that the labs
# after it build on (DESIGN, "Answers in the framework"). For each, the lab
# it answers (whose solution it is, and whose student build never links it)
# and the labs that use it. A tree without the library (a handout of the lab
# it answers) skips the labs that use it.
set(SHADELAB_ANSWER_LIBS shadelab_volume)
set(SHADELAB_ANSWER_OF_shadelab_volume 06_shadow_volumes)
set(SHADELAB_USES_07_shadow_volumes_zfail shadelab_volume)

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
    target_link_libraries(${lab}${suffix}_student PUBLIC shadelab_common ${SHADELAB_USES_${lab}})
    foreach(answer IN LISTS SHADELAB_ANSWER_LIBS)
        if(is_solution AND TARGET ${answer} AND SHADELAB_ANSWER_OF_${answer} STREQUAL lab)
            target_link_libraries(${lab}${suffix}_student PUBLIC ${answer})
        endif()
    endforeach()

    add_executable(${lab}${suffix} "${lab_dir}/lab.c" "${lab_dir}/world.c")
    target_compile_definitions(${lab}${suffix} PRIVATE ${defs})
    target_link_libraries(${lab}${suffix} PRIVATE ${lab}${suffix}_student)
    set_target_properties(${lab}${suffix} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

    if(SHADELAB_TESTS)
        # The producer: the lab and the student's files, run by the judge in
        # the sandbox (tests/common/producer.h).
        # cases*.c: what both halves build alike (test meshes, references).
        file(GLOB produce_sources "${CMAKE_SOURCE_DIR}/tests/${lab}/produce*.c" "${CMAKE_SOURCE_DIR}/tests/${lab}/cases*.c")
        add_executable(produce_${lab}${suffix} ${produce_sources} "${lab_dir}/lab.c" "${lab_dir}/world.c")
        target_compile_definitions(produce_${lab}${suffix} PRIVATE ${defs} LAB_NO_MAIN)
        target_link_libraries(produce_${lab}${suffix} PRIVATE ${lab}${suffix}_student shadelab_producerlib)
        set_target_properties(produce_${lab}${suffix} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tests")
    endif()
endfunction()

# The judge of a lab's graded tests: its tests/NN/test_*.c and its world,
# from the kit alone — no lab passes, no student code — whichever
# submission it grades (the producer it runs is the submission's).
function(shadelab_add_judge lab)
    set(lab_dir "${CMAKE_SOURCE_DIR}/labs/${lab}")
    file(GLOB judge_sources "${CMAKE_SOURCE_DIR}/tests/${lab}/test_*.c" "${CMAKE_SOURCE_DIR}/tests/${lab}/cases*.c")
    add_executable(test_${lab} ${judge_sources} "${lab_dir}/world.c")
    target_compile_definitions(test_${lab} PRIVATE SHADELAB_LAB_DIR="${lab_dir}" SHADELAB_ROOT_DIR="${CMAKE_SOURCE_DIR}"
        SHADELAB_GOLDEN_DIR="${CMAKE_SOURCE_DIR}/tests/golden/${lab}")
    target_include_directories(test_${lab} PRIVATE "${lab_dir}")
    target_link_libraries(test_${lab} PRIVATE shadelab_judgelib ${SHADELAB_USES_${lab}})
    set_target_properties(test_${lab} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tests")
endfunction()

function(shadelab_add_lab lab)
    if(NOT EXISTS "${CMAKE_SOURCE_DIR}/labs/${lab}/lab.c")
        message(FATAL_ERROR "lab ${lab}: labs/${lab}/lab.c is missing (SHADELAB_LABS names a lab that does not exist)")
    endif()
    foreach(answer IN LISTS SHADELAB_USES_${lab})
        if(NOT TARGET ${answer})
            message(STATUS "lab ${lab} skipped: it builds on ${SHADELAB_ANSWER_OF_${answer}}'s answers, which this "
                           "tree does not hold (./lab handout DIR --with-lab06-answers keeps them)")
            return()
        endif()
    endforeach()
    shadelab_lab_variant(${lab} student "${SHADELAB_STUDENT_ROOT}/${lab}")
    if(SHADELAB_TESTS AND NOT SHADELAB_STAGE)
        shadelab_add_judge(${lab})
    endif()
    # A handout has no solutions/: then only the student variant exists.
    if(EXISTS "${CMAKE_SOURCE_DIR}/solutions/${lab}")
        shadelab_lab_variant(${lab} solution "${CMAKE_SOURCE_DIR}/solutions/${lab}")
    endif()
endfunction()
