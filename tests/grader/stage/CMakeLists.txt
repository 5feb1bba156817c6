# The staging build of a graded submission: one lab's producer, built from a
# staging tree that holds what a handout holds for that lab plus the
# submission's files — no solutions, no other lab's tests, and none of the
# kit's answers for this lab — with the framework library prebuilt by the
# kit. ./lab grade makes the tree (stage_tree in the launcher) and runs this
# build in the sandbox as graded code, since it compiles the student's files:
#
#   cmake -S STAGE -B STAGE/build -DSHADELAB_LAB=NN_topic && cmake --build STAGE/build --target produce_NN_topic
cmake_minimum_required(VERSION 3.20)
project(shadelab_stage LANGUAGES C CXX)

if(NOT SHADELAB_LAB)
    message(FATAL_ERROR "give -DSHADELAB_LAB=NN_topic: the lab whose producer to build")
endif()
set(SHADELAB_STAGE ON)
set(SHADELAB_TESTS ON)
set(SHADELAB_STUDENT_ROOT "${CMAKE_SOURCE_DIR}/labs")
set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_CXX_STANDARD 17)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
add_compile_options(-Wall -Wextra -Wno-missing-field-initializers)
add_compile_definitions(_POSIX_C_SOURCE=200809L)

include(cmake/shadelab_deps.cmake)

# The framework, prebuilt (it holds C++: link as C++).
add_library(shadelab_common STATIC IMPORTED)
set_target_properties(shadelab_common PROPERTIES
    IMPORTED_LOCATION "${CMAKE_SOURCE_DIR}/prebuilt/libshadelab_common.a"
    IMPORTED_LINK_INTERFACE_LANGUAGES CXX
    INTERFACE_INCLUDE_DIRECTORIES "${CMAKE_SOURCE_DIR}/common/include;${CMAKE_SOURCE_DIR}/prebuilt/generated"
    INTERFACE_COMPILE_DEFINITIONS GLFW_INCLUDE_NONE
    INTERFACE_LINK_LIBRARIES "${SHADELAB_COMMON_PUBLIC_LIBS};${SHADELAB_COMMON_PRIVATE_LIBS}")
# Other labs' answers this lab builds on, where the tree holds them.
include(cmake/shadelab_lab.cmake)
foreach(answer IN LISTS SHADELAB_ANSWER_LIBS)
    set(lib "${CMAKE_SOURCE_DIR}/prebuilt/answers/${SHADELAB_ANSWER_OF_${answer}}/lib${answer}.a")
    if(EXISTS "${lib}")
        add_library(${answer} STATIC IMPORTED)
        set_target_properties(${answer} PROPERTIES IMPORTED_LOCATION "${lib}"
            INTERFACE_LINK_LIBRARIES "${SHADELAB_ANSWER_DEPENDS_${answer}};shadelab_common")
    endif()
endforeach()

add_library(shadelab_producerlib STATIC tests/common/producer.c tests/common/wire.c tests/common/glstate.c)
target_include_directories(shadelab_producerlib PUBLIC tests/common)
target_link_libraries(shadelab_producerlib PUBLIC shadelab_common)

shadelab_add_lab(${SHADELAB_LAB})
