# OpenGL layer: contexts (GLFW window | OSMesa | EGL), the loader, shaders, the scene renderer,
# readback and image files. GL is called only through glad's function pointers, loaded from the
# current context's get-proc-address: libGL and libOSMesa in one binary bind direct calls to the
# wrong library (docs/toolchain.md), so nothing here links libGL.
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED COMPONENTS EGL)
find_package(glfw3 3.3 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

# glad 2 loader for GL 4.5 core, generated at build time from Debian's python3-glad (offline:
# --reproducible uses the packaged gl.xml). One extension: ARB_indirect_parameters, the draw count
# read from a buffer that GPU-driven culling uses where the context has it (checked at run time).
# Debian's python3-glad belongs to the system interpreter; a python3 found earlier on PATH (pyenv,
# a virtualenv) may lack it. Each candidate is asked to import glad and to name its real
# executable, which the build then calls: a shim could resolve to another interpreter later.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
find_program(VFC_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
set(VFC_GLAD_PYTHON "")
foreach(candidate IN ITEMS ${Python3_EXECUTABLE} ${VFC_SYSTEM_PYTHON3})
    # From this source folder: run from a build tree, `import glad` would find the generated
    # glad/ folder there instead of the module.
    execute_process(COMMAND ${candidate} -c "import glad, sys; print(sys.executable)" RESULT_VARIABLE glad_rc
                    OUTPUT_VARIABLE glad_python OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET
                    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    if(glad_rc EQUAL 0 AND EXISTS "${glad_python}")
        set(VFC_GLAD_PYTHON ${glad_python})
        break()
    endif()
endforeach()
if(NOT VFC_GLAD_PYTHON)
    message(FATAL_ERROR "no python3 with the glad module (${Python3_EXECUTABLE}): install python3-glad")
endif()
set(VFC_GLAD_DIR ${CMAKE_BINARY_DIR}/glad)
add_custom_command(
    OUTPUT ${VFC_GLAD_DIR}/src/gl.c ${VFC_GLAD_DIR}/include/glad/gl.h
    COMMAND ${VFC_GLAD_PYTHON} -m glad --quiet --api gl:core=4.5 --extensions=GL_ARB_indirect_parameters --out-path ${VFC_GLAD_DIR}
            --reproducible c
    COMMENT "Generating the glad GL 4.5 core loader"
    VERBATIM)
add_library(vfc_glad STATIC ${VFC_GLAD_DIR}/src/gl.c)
target_include_directories(vfc_glad SYSTEM PUBLIC ${VFC_GLAD_DIR}/include)
# Generated code: our warning flags are not its business.
target_compile_options(vfc_glad PRIVATE -w)
set_target_properties(vfc_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Shaders are embedded at build time, so the binary does not depend on the working directory.
file(GLOB VFC_SHADER_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.glsl)
set(VFC_EMBEDDED_SHADERS ${CMAKE_BINARY_DIR}/generated/gl/embedded_shaders.inc)
add_custom_command(
    OUTPUT ${VFC_EMBEDDED_SHADERS}
    COMMAND ${CMAKE_COMMAND} -DOUT=${VFC_EMBEDDED_SHADERS} "-DFILES=${VFC_SHADER_FILES}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
    DEPENDS ${VFC_SHADER_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
    COMMENT "Embedding shaders/*.glsl"
    VERBATIM)

add_library(vfc_gl STATIC
    egl_context.cpp
    gl_context.cpp
    gl_loader.cpp
    gpu_culler.cpp
    gpu_scan.cpp
    glfw_context.cpp
    gpu_timer.cpp
    image_file.cpp
    box_queries.cpp
    depth_pass.cpp
    depth_seed.cpp
    item_id_render.cpp
    osmesa_context.cpp
    readback.cpp
    render_target.cpp
    indirect_submitter.cpp
    renderer.cpp
    scene_gpu.cpp
    stream_buffer.cpp
    submit_caps.cpp
    shader_program.cpp
    shader_sources.cpp
    ${VFC_EMBEDDED_SHADERS})
target_include_directories(vfc_gl PUBLIC ${PROJECT_SOURCE_DIR}/src PRIVATE ${CMAKE_BINARY_DIR}/generated)
# libOSMesa is opened at run time (dlopen) rather than linked: GPU servers have no OSMesa, and a
# hard dependency would stop the binary from starting there even for --backend egl. Its header
# comes from pkg-config.
target_include_directories(vfc_gl PRIVATE ${OSMESA_INCLUDE_DIRS} ${OPENGL_EGL_INCLUDE_DIRS})
target_link_libraries(vfc_gl
    PUBLIC vfc_scene vfc_draw_core vfc_glad
    # libEGL alone: OpenGL::EGL would also pull in glvnd's libOpenGL, which nothing here calls.
    PRIVATE ${OPENGL_egl_LIBRARY} glfw ${CMAKE_DL_LIBS}
    # stb_image / stb_image_write: their implementations live in vfc_tinygltf's one TU
    # (third_party/tinygltf_impl.cpp), so they are defined exactly once in the binary.
    vfc_tinygltf)
