# The image module: OpenImageIO and its ~250 libraries, loaded by img.c on the
# first image read, write or comparison instead of at every program start.
add_library(shadelab_image MODULE src/image.cpp)
target_include_directories(shadelab_image PRIVATE include src)
target_link_libraries(shadelab_image PRIVATE PkgConfig::OIIO)
set_target_properties(shadelab_image PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden
                      LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")

add_library(shadelab_common STATIC
    src/app.c src/cam.c src/ctx.c src/ctx_osmesa.c src/dbg.c src/env.c src/gl.c src/img.c src/light.c src/log.c src/mesh.c
    src/par.c src/rt.c src/scene.c src/shadow.c src/shd.c src/tex.c src/volume.c
    src/gltf.cpp src/ui.cpp
    ${CMAKE_BINARY_DIR}/generated/gl_loader.c)
target_include_directories(shadelab_common PUBLIC include ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(shadelab_common PUBLIC ${SHADELAB_COMMON_PUBLIC_LIBS} PRIVATE ${SHADELAB_COMMON_PRIVATE_LIBS})
target_compile_definitions(shadelab_common PUBLIC GLFW_INCLUDE_NONE
    PRIVATE SHADELAB_IMAGE_PLUGIN_PATH="$<TARGET_FILE:shadelab_image>")
add_dependencies(shadelab_common shadelab_image)
if(OSMESA_FOUND)
    target_compile_definitions(shadelab_common PRIVATE SHADELAB_HAVE_OSMESA)
endif()
if(EGL_FOUND)
    target_compile_definitions(shadelab_common PRIVATE SHADELAB_HAVE_EGL)
endif()
# Staging builds of graded submissions link the framework prebuilt: it
# lands where the launcher copies it from. A lab's answer library (below)
# lands apart, named after the lab it answers, so that staging that lab
# can leave it out.
set_target_properties(shadelab_common PROPERTIES ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/prebuilt")

# The kit's own shadow-volume steps (adjacency, silhouettes, extrusion, the
# z-pass passes). Lab 06's students write these themselves, so its handout
# variant does not link this library; its solution and later labs do.
# A handout leaves the file out (it holds lab 06's answers): then there is
# no such library, and no lab 06 solution either.
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/src/volume_reference.c")
    add_library(shadelab_volume STATIC src/volume_reference.c)
    target_link_libraries(shadelab_volume PUBLIC shadelab_common)
    set_target_properties(shadelab_volume PROPERTIES ARCHIVE_OUTPUT_DIRECTORY
                          "${CMAKE_BINARY_DIR}/prebuilt/answers/06_shadow_volumes")
endif()

# The kit's environment-map mappings, face selection and conversion (C here,
# GLSL in shaders/env_map.glsl): lab 08's answers, on the same terms.
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/src/env_reference.c")
    add_library(shadelab_env STATIC src/env_reference.c)
    target_link_libraries(shadelab_env PUBLIC shadelab_common)
    set_target_properties(shadelab_env PROPERTIES ARCHIVE_OUTPUT_DIRECTORY
                          "${CMAKE_BINARY_DIR}/prebuilt/answers/08_environment_maps")
endif()
