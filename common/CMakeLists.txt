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

# shadelab_answer_library(NAME SOURCE LAB) — a lab's exercise solved by the
# kit (DESIGN, "Answers in the framework"), for the labs after it: LAB's
# handout variant does not link it, its solution does. It lands apart,
# named after LAB, so that staging LAB leaves it out; a handout leaves
# SOURCE out (./lab handout), and then there is no such library and no
# solution of LAB either.
function(shadelab_answer_library name source lab)
    if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${source}")
        add_library(${name} STATIC ${source})
        target_link_libraries(${name} PUBLIC shadelab_common)
        set_target_properties(${name} PROPERTIES ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/prebuilt/answers/${lab}")
    endif()
endfunction()

# The shadow-volume steps (adjacency, silhouettes, extrusion, the z-pass passes).
shadelab_answer_library(shadelab_volume src/volume_reference.c 06_shadow_volumes)
# The environment-map mappings, face selection and conversion (their GLSL:
# shaders/env_map_reference.glsl, which shaders reach through env_map.glsl).
shadelab_answer_library(shadelab_env src/env_reference.c 08_environment_maps)
