cmake_minimum_required(VERSION 3.20)
project(shadelab VERSION 0.1 LANGUAGES C CXX)

# ---- options ---------------------------------------------------------------
option(SHADELAB_WERROR "Treat warnings as errors (CI)" OFF)
option(SHADELAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SHADELAB_TESTS "Build the framework tests and the graded tests" ON)
# Where the student-editable files come from. The grader points this at a
# staging copy of a submission; everything else always comes from the tree.
set(SHADELAB_STUDENT_ROOT "${CMAKE_SOURCE_DIR}/labs" CACHE PATH "Directory holding NN_topic/ student files")
# The labs, in order. Each has labs/NN_topic, solutions/NN_topic, tests/NN_topic.
set(SHADELAB_LABS 01_shadow_mapping 02_shadow_bias 03_cube_shadow_maps 04_perspective_aliasing 05_pcf
    06_shadow_volumes 07_shadow_volumes_zfail 08_environment_maps 09_reflection_mapping 10_refraction
    11_irradiance_maps CACHE STRING "Labs to build")

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

# Tables of parameters/views/presets leave trailing fields zero on purpose
# (zero means "default"), so missing initialisers are not warned about.
add_compile_options(-Wall -Wextra -Wno-missing-field-initializers)
add_compile_definitions(_POSIX_C_SOURCE=200809L)
if(SHADELAB_WERROR)
    add_compile_options(-Werror)
endif()
if(SHADELAB_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/shadelab_deps.cmake)

include(cmake/gl_loader.cmake)
shadelab_generate_gl_loader("${CMAKE_BINARY_DIR}/generated")

# The labs' functions and the answer libraries' table (common/ builds those).
include(cmake/shadelab_lab.cmake)
add_subdirectory(common)
add_subdirectory(tests/grader)
if(SHADELAB_TESTS)
    add_subdirectory(tests/common)
endif()
if(SHADELAB_TESTS)
    add_subdirectory(tests/framework)
endif()

if(SHADELAB_TESTS)
    include(cmake/shadelab_mutants.cmake)
endif()
foreach(lab IN LISTS SHADELAB_LABS)
    shadelab_add_lab(${lab})
endforeach()
