cmake_minimum_required(VERSION 3.25)
project(vfcview VERSION 0.1.0 LANGUAGES C CXX)

# Every library, culler and benchmark is built with the same flags: comparisons between cullers
# are only meaningful when no variant gets a different optimisation level.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Only as the top-level project: a parent project chooses its own build type and tooling.
if(PROJECT_IS_TOP_LEVEL)
    set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
    if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
        set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
    endif()
endif()

option(VFC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VFC_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ON)
# The culling core (math, scene hierarchy, cullers) builds and tests without GL, GLFW or tinygltf,
# for embedding the cullers elsewhere.
option(VFC_CORE_ONLY "Build only the GL-free culling core and its tests" OFF)

# The fuzz tree (docs/testing.md "Fuzzing"): every library instrumented for libFuzzer and built
# with AddressSanitizer + UBSan; only the fuzz targets and their tests are built there.
option(VFC_FUZZ "Build the libFuzzer targets (clang), with AddressSanitizer + UBSan" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(VFC_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "VFC_FUZZ needs clang (libFuzzer): configure with the fuzz preset")
    endif()
    add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-omit-frame-pointer
                        -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
elseif(VFC_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()

find_package(glm CONFIG REQUIRED)
include(GNUInstallDirs)

# Tests by default only as the top-level project (BUILD_TESTING, from CTest, turns them off).
if(PROJECT_IS_TOP_LEVEL)
    include(CTest)
endif()
include(src/package/core_library.cmake)
add_subdirectory(src/math)
add_subdirectory(src/scene)
add_subdirectory(src/cull)
add_subdirectory(src/package)
if(NOT VFC_CORE_ONLY)
    add_subdirectory(third_party)
    add_subdirectory(src/scene/builtin)
    add_subdirectory(src/scene/gltf)
    add_subdirectory(src/scene/loader)
    add_subdirectory(src/camera)
    add_subdirectory(src/draw)
    add_subdirectory(src/gl)
    add_subdirectory(src/occlusion)
    add_subdirectory(third_party/imgui)
    add_subdirectory(src/ui)
    add_subdirectory(src/app)
endif()
if(PROJECT_IS_TOP_LEVEL AND BUILD_TESTING)
    add_subdirectory(tests)
endif()
