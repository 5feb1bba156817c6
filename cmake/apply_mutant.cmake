# cmake -DPATCH_PROGRAM=patch -DLAB_DIR=labs/NN -DSOLUTION_DIR=solutions/NN -DMUTANT=FILE.patch -DOUT=DIR
#       -P apply_mutant.cmake
# Writes the student files of a known bug or variant into OUT: the solution's
# (the stub's where the solution has none), then the patch named in MUTANT's
# `# base:` line, if any, then MUTANT. A patch may change only the lab's
# student files (labs/NN/STUDENT_FILES): the grader takes nothing else.
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
file(STRINGS "${LAB_DIR}/STUDENT_FILES" files REGEX "^[^#]")
set(names "")
foreach(f IN LISTS files)
    string(STRIP "${f}" f)
    list(APPEND names "${f}")
    set(from "${SOLUTION_DIR}/${f}")
    if(NOT EXISTS "${from}")
        set(from "${LAB_DIR}/${f}")
    endif()
    get_filename_component(dir "${OUT}/${f}" DIRECTORY)
    file(MAKE_DIRECTORY "${dir}")
    configure_file("${from}" "${OUT}/${f}" COPYONLY)
endforeach()

function(apply patch)
    if(NOT EXISTS "${patch}")
        message(FATAL_ERROR "${MUTANT}: its base ${patch} does not exist")
    endif()
    execute_process(COMMAND "${PATCH_PROGRAM}" -p1 --batch --forward --no-backup-if-mismatch --reject-file=-
                            -d "${OUT}" -i "${patch}"
                    RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE log)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "${patch} does not apply to the solution's files any more (the solution changed?): "
                            "remake it against solutions/ (diff -u, paths a/FILE and b/FILE).\n${log}")
    endif()
endfunction()

file(STRINGS "${MUTANT}" base REGEX "^# base:")
if(base)
    string(REGEX REPLACE "^# base:[ \t]*" "" base "${base}")
    string(STRIP "${base}" base)
    get_filename_component(mutants_dir "${MUTANT}" DIRECTORY)
    apply("${mutants_dir}/${base}")
endif()
apply("${MUTANT}")

file(GLOB_RECURSE made RELATIVE "${OUT}" "${OUT}/*")
foreach(f IN LISTS made)
    list(FIND names "${f}" i)
    if(i LESS 0)
        message(FATAL_ERROR "${MUTANT} makes ${f}, which is not one of the lab's student files "
                            "(${LAB_DIR}/STUDENT_FILES): the grader would never see it")
    endif()
endforeach()
