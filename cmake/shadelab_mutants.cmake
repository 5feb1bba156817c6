# Known bugs and correct variants of each lab (tests/NAME/mutants/*.patch,
# format in tests/grader/README.md, "Known bugs"): for each, the solution's
# student files with the patch applied, in build/mutants/NAME/STEM/, and its
# producer, build/tests/mutants/NAME/produce_NAME__STEM. Only the patched
# student files are compiled; the lab's own objects are the solution's.
# Target shadelab_mutants builds them all (./lab test does); nothing else
# depends on them.
find_program(SHADELAB_PATCH patch)
add_custom_target(shadelab_mutants)

function(shadelab_add_mutants lab)
    file(GLOB patches CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/tests/${lab}/mutants/*.patch")
    if(NOT patches)
        return()
    endif()
    if(NOT SHADELAB_PATCH)
        message(FATAL_ERROR "tests/${lab}/mutants needs the program patch: install the package patch (./lab deps)")
    endif()
    set(lab_dir "${CMAKE_SOURCE_DIR}/labs/${lab}")
    set(solution_dir "${CMAKE_SOURCE_DIR}/solutions/${lab}")
    shadelab_student_files(${lab} "${solution_dir}" names paths)
    set(inputs "${lab_dir}/STUDENT_FILES" ${paths})
    foreach(patch IN LISTS patches)
        get_filename_component(stem "${patch}" NAME_WE)
        if(NOT stem MATCHES "^(bug|variant)_[A-Za-z0-9_]+$")
            message(FATAL_ERROR "${patch}: a known bug is named bug_NAME.patch and a correct variant "
                                "variant_NAME.patch (letters, digits and _)")
        endif()
        set(out "${CMAKE_BINARY_DIR}/mutants/${lab}/${stem}")
        set(outputs "")
        set(c_sources "")
        foreach(f IN LISTS names)
            list(APPEND outputs "${out}/${f}")
            if(f MATCHES "\\.c$")
                list(APPEND c_sources "${out}/${f}")
            endif()
        endforeach()
        # A base patch (`# base: FILE` in the header) is applied first.
        file(STRINGS "${patch}" base REGEX "^# base:")
        set(deps "${patch}")
        if(base)
            string(REGEX REPLACE "^# base:[ \t]*" "" base "${base}")
            string(STRIP "${base}" base)
            list(APPEND deps "${CMAKE_SOURCE_DIR}/tests/${lab}/mutants/${base}")
        endif()
        add_custom_command(OUTPUT ${outputs}
            COMMAND "${CMAKE_COMMAND}" -DPATCH_PROGRAM=${SHADELAB_PATCH} -DLAB_DIR=${lab_dir}
                    -DSOLUTION_DIR=${solution_dir} -DMUTANT=${patch} -DOUT=${out}
                    -P "${CMAKE_SOURCE_DIR}/cmake/apply_mutant.cmake"
            DEPENDS ${deps} ${inputs} "${CMAKE_SOURCE_DIR}/cmake/apply_mutant.cmake"
            COMMENT "Applying tests/${lab}/mutants/${stem}.patch" VERBATIM)
        shadelab_lab_variant(${lab} "__${stem}" "${out}" OFF "${c_sources}" NO_PROGRAM EXCLUDE_FROM_ALL
                             PRODUCER_DIR "${CMAKE_BINARY_DIR}/tests/mutants/${lab}")
        # The shaders are read at run time: the producer needs them in place too.
        add_custom_target(${lab}__${stem}_files DEPENDS ${outputs})
        add_dependencies(produce_${lab}__${stem} ${lab}__${stem}_files)
        add_dependencies(shadelab_mutants produce_${lab}__${stem})
    endforeach()
endfunction()
