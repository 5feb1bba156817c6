# The kit's dependencies, all Debian packages (see README): found once here
# for the main build and for the staging builds of graded submissions
# (tests/grader/stage/CMakeLists.txt).
find_package(PkgConfig REQUIRED)
find_package(glfw3 3.3 REQUIRED)
# OpenImageIO through pkg-config: Debian 12's CMake package config names
# /usr/include/opencv4 as an include directory, which exists only with OpenCV.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(TinyGLTF REQUIRED)
find_package(embree 3 REQUIRED)
pkg_check_modules(CGLM REQUIRED IMPORTED_TARGET cglm)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
pkg_check_modules(EGL IMPORTED_TARGET egl)
if(SHADELAB_TESTS AND NOT SHADELAB_STAGE)
    pkg_check_modules(CRITERION REQUIRED IMPORTED_TARGET criterion)
endif()
if(NOT OSMESA_FOUND AND NOT EGL_FOUND)
    message(FATAL_ERROR "Neither OSMesa (libosmesa6-dev) nor EGL (libegl-dev) was found: headless rendering needs one")
endif()

# What a program linking the framework library needs besides it (the
# library's own target says so in the main build; a staging build, which
# links the library prebuilt, declares it with these).
set(THREADS_PREFER_PTHREAD_FLAG ON)
find_package(Threads REQUIRED) # task.c's workers
set(SHADELAB_COMMON_PUBLIC_LIBS PkgConfig::CGLM m ${CMAKE_DL_LIBS} Threads::Threads)
set(SHADELAB_COMMON_PRIVATE_LIBS glfw TinyGLTF::TinyGLTF embree PkgConfig::IMGUI)
if(OSMESA_FOUND)
    list(APPEND SHADELAB_COMMON_PRIVATE_LIBS PkgConfig::OSMESA)
endif()
if(EGL_FOUND)
    list(APPEND SHADELAB_COMMON_PRIVATE_LIBS PkgConfig::EGL)
endif()
