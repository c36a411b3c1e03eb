# The tests mirror src/: tests/<folder> tests src/<folder>. Every test is declared through the
# functions below, so that its name, labels and environment follow one rule (docs/testing.md):
#   - a GoogleTest binary is vfc_<folder>_tests ('/' as '_'), its tests keep their Suite.Test names;
#   - any other test is <folder>.<what> ('/' as '.');
#   - labels: unit (needs nothing: no GL context, no vfcview run), cli (runs vfcview end to end),
#     gl (makes a GL context), viewer (the window under Xvfb), soak (minutes; left out of CI),
#     fuzz (the libFuzzer runs, in the fuzz tree only), and nosan where the sanitizer tree leaves
#     a test out. tests.labels fails on a test without one.
find_package(GTest REQUIRED)
include(GoogleTest)

set(VFC_TESTS_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(VFC_TEST_LABELS unit cli gl viewer soak fuzz)

# The current folder under tests/ with '/' replaced by `separator` ("app.headless", "app_headless").
function(vfc_test_folder out separator)
    file(RELATIVE_PATH folder ${VFC_TESTS_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
    if(folder STREQUAL "")
        set(folder tests)
    endif()
    string(REPLACE "/" "${separator}" folder "${folder}")
    set(${out} ${folder} PARENT_SCOPE)
endfunction()

# The environment that follows from a test's labels. Mesa's own leaks are suppressed for
# LeakSanitizer in the GL tests (lsan.supp, Mesa libraries only). The windowed viewer runs with
# leak checking off under the sanitizers: Mesa's GLX driver is unloaded at exit, so its leaks
# arrive as "<unknown module>" and cannot be suppressed by name; memory errors and UB are still
# checked there.
function(vfc_test_environment out)
    set(env)
    if("viewer" IN_LIST ARGN)
        if(VFC_SANITIZE)
            set(env "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
        endif()
    elseif("gl" IN_LIST ARGN)
        # Quiet about the suppressions it used: their table on stderr would break the tests that
        # hold a failing run to one line of stderr.
        set(env "LSAN_OPTIONS=suppressions=${VFC_TESTS_DIR}/lsan.supp:print_suppressions=0")
    endif()
    set(${out} "${env}" PARENT_SCOPE)
endfunction()

# vfc_gtest([PART name] [GL] SOURCES ... LIBRARIES ... [DEFINITIONS ...] [LABELS ...] [TIMEOUT s])
# One GoogleTest binary for this folder, vfc_<folder>[_<PART>]_tests, labelled unit, or gl when
# its tests make a GL context, plus LABELS.
function(vfc_gtest)
    cmake_parse_arguments(PARSE_ARGV 0 arg "GL" "PART;TIMEOUT" "SOURCES;LIBRARIES;DEFINITIONS;LABELS")
    vfc_test_folder(folder _)
    set(target vfc_${folder})
    if(arg_PART)
        string(APPEND target _${arg_PART})
    endif()
    string(APPEND target _tests)
    add_executable(${target} ${arg_SOURCES})
    # Support headers are included by their folder under tests/ ("math/frustum_test_support.h").
    target_include_directories(${target} PRIVATE ${VFC_TESTS_DIR})
    target_link_libraries(${target} PRIVATE ${arg_LIBRARIES} GTest::gtest_main)
    if(arg_DEFINITIONS)
        target_compile_definitions(${target} PRIVATE ${arg_DEFINITIONS})
    endif()
    if(arg_GL)
        set(labels gl ${arg_LABELS})
    else()
        set(labels unit ${arg_LABELS})
    endif()
    vfc_test_environment(env ${labels})
    set(properties "LABELS [==[${labels}]==]")
    if(arg_TIMEOUT)
        string(APPEND properties " TIMEOUT ${arg_TIMEOUT}")
    endif()
    if(env)
        string(APPEND properties " ENVIRONMENT [==[${env}]==]")
    endif()
    # gtest_discover_tests(PROPERTIES) splits list values (LABELS "unit;soak" would become two
    # properties), so the properties are set by a script ctest reads after the discovered tests,
    # from the list of their names that discovery leaves in ${target}_TESTS.
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60)
    set(script ${CMAKE_CURRENT_BINARY_DIR}/${target}_properties.cmake)
    file(WRITE ${script} "if(DEFINED ${target}_TESTS)\n"
                         "    set_tests_properties(\${${target}_TESTS} PROPERTIES ${properties})\n"
                         "endif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${script})
endfunction()

# vfc_test_properties(NAME LABELS ... [TIMEOUT s] [ENVIRONMENT ...]): labels, timeout (ctest's
# default without one) and the environment those labels need, for a test added with add_test.
function(vfc_test_properties name)
    cmake_parse_arguments(PARSE_ARGV 1 arg "" "TIMEOUT" "LABELS;ENVIRONMENT")
    vfc_test_environment(env ${arg_LABELS})
    list(APPEND env ${arg_ENVIRONMENT})
    set_tests_properties(${name} PROPERTIES LABELS "${arg_LABELS}")
    if(arg_TIMEOUT)
        set_tests_properties(${name} PROPERTIES TIMEOUT ${arg_TIMEOUT})
    endif()
    if(env)
        set_tests_properties(${name} PROPERTIES ENVIRONMENT "${env}")
    endif()
endfunction()

# vfc_cli_test(WHAT [LABELS ...] [TIMEOUT s] COMMAND ...): a run of vfcview end to end (usually a
# script), named <folder>.<WHAT>, labelled cli plus LABELS. COMMAND must not hold list values.
function(vfc_cli_test what)
    cmake_parse_arguments(PARSE_ARGV 1 arg "" "TIMEOUT" "LABELS;COMMAND")
    vfc_test_folder(folder .)
    add_test(NAME ${folder}.${what} COMMAND ${arg_COMMAND})
    vfc_test_properties(${folder}.${what} LABELS cli ${arg_LABELS} TIMEOUT ${arg_TIMEOUT})
endfunction()

# vfc_expect_cli(WHAT RC rc [STDERR regex] [STDOUT regex] [LABELS ...] [TIMEOUT s] [ENV VAR=value...] [ARGS ...]):
# vfcview ARGS, without a display, in <build folder>/work, must exit with rc, print at most one
# line on stderr matching STDERR and print stdout matching STDOUT (app/cli/expect_cli.cmake), with
# the ENV variables set.
function(vfc_expect_cli what)
    cmake_parse_arguments(PARSE_ARGV 1 arg "" "RC;STDERR;STDOUT;TIMEOUT" "LABELS;ARGS;ENV")
    if(NOT arg_TIMEOUT)
        set(arg_TIMEOUT 120)
    endif()
    set(expect)
    foreach(stream STDERR STDOUT)
        if(arg_${stream} MATCHES ";")
            message(FATAL_ERROR "vfc_expect_cli(${what}): a ';' in ${stream} splits the argument; match it with '.'")
        endif()
        if(DEFINED arg_${stream})
            list(APPEND expect "-DEXPECT_${stream}=${arg_${stream}}")
        endif()
    endforeach()
    set(work ${CMAKE_CURRENT_BINARY_DIR}/work)
    file(MAKE_DIRECTORY ${work})
    vfc_test_folder(folder .)
    add_test(NAME ${folder}.${what}
             COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY ${arg_ENV} ${CMAKE_COMMAND} -DVFCVIEW=$<TARGET_FILE:vfcview>
                     "-DARGS=${arg_ARGS}" -DEXPECT_RC=${arg_RC} ${expect} -DWORKDIR=${work}
                     -P ${VFC_TESTS_DIR}/app/cli/expect_cli.cmake)
    vfc_test_properties(${folder}.${what} LABELS cli ${arg_LABELS} TIMEOUT ${arg_TIMEOUT})
endfunction()

# vfc_image_test(NAME n SCENE s CULLERS spec... | all [REFERENCE png THRESHOLD fraction]
#                [FRAMES n] [SEED n] [RESOLUTION WxH] [FRAME_TIMEOUT s] [LABELS ...] [TIMEOUT s])
# A generated path through a built-in scene rendered headless with culling `none` and with every
# culler in CULLERS ("all": every registry entry and option combination) must give identical
# pixels, and frame 0 must match REFERENCE (a path relative to this folder) on all but THRESHOLD
# of its pixels (app/headless/image_test.sh). Everything is written in the build tree.
function(vfc_image_test)
    cmake_parse_arguments(PARSE_ARGV 0 arg "ANIMATE"
                          "NAME;SCENE;REFERENCE;THRESHOLD;FRAMES;SEED;RESOLUTION;FRAME_TIMEOUT;TIMEOUT"
                          "CULLERS;OCCLUSION;LABELS")
    # Defaults: small and few frames, the suite runs on two cores.
    foreach(default FRAMES=4 SEED=5 RESOLUTION=256x144 FRAME_TIMEOUT=60 TIMEOUT=300 THRESHOLD=0)
        string(REPLACE "=" ";" default ${default})
        list(GET default 0 key)
        if(NOT DEFINED arg_${key})
            list(GET default 1 arg_${key})
        endif()
    endforeach()
    set(reference -)
    if(arg_REFERENCE)
        set(reference ${CMAKE_CURRENT_SOURCE_DIR}/${arg_REFERENCE})
    endif()
    string(REPLACE ";" " " cullers "${arg_CULLERS}")
    set(occluders -)
    if(arg_OCCLUSION)
        string(REPLACE ";" " " occluders "${arg_OCCLUSION}")
    endif()
    set(motion -)
    if(arg_ANIMATE)
        set(motion animate)
    endif()
    vfc_test_folder(folder .)
    add_test(NAME ${folder}.${arg_NAME}
             COMMAND sh ${VFC_TESTS_DIR}/app/headless/image_test.sh $<TARGET_FILE:vfcview>
                     ${CMAKE_CURRENT_BINARY_DIR}/images/${arg_NAME} ${arg_SCENE} "${cullers}" ${arg_FRAMES}
                     ${arg_SEED} ${arg_RESOLUTION} ${arg_FRAME_TIMEOUT} ${reference} ${arg_THRESHOLD} "${occluders}" ${motion})
    vfc_test_properties(${folder}.${arg_NAME} LABELS cli gl ${arg_LABELS} TIMEOUT ${arg_TIMEOUT})
endfunction()

# The GL-free core (also with -DVFC_CORE_ONLY=ON).
add_subdirectory(math)
add_subdirectory(scene)
add_subdirectory(cull)
add_subdirectory(package)
if(NOT VFC_CORE_ONLY)
    add_subdirectory(scene/builtin)
    add_subdirectory(scene/gltf)
    add_subdirectory(camera)
    add_subdirectory(draw)
    add_subdirectory(gl)
    add_subdirectory(ui)
    add_subdirectory(app/common)
    add_subdirectory(app/cli)
    add_subdirectory(app/headless)
    add_subdirectory(app/export)
    add_subdirectory(app/gen_path)
    add_subdirectory(app/bench)
    add_subdirectory(app/viewer)
    # After app/viewer: its glTF test uses the viewer tests' image comparison tool.
    add_subdirectory(occlusion)
    add_subdirectory(soak)
endif()
if(VFC_BUILD_BENCHMARKS)
    add_subdirectory(microbench)
endif()
if(VFC_FUZZ)
    add_subdirectory(fuzz)
endif()

# Every test carries one of the labels above. `ctest -N` only lists (it runs nothing, so the check
# cannot recurse into itself or wait on another test); it reads this build tree's test files.
add_test(NAME tests.labels
         COMMAND ${CMAKE_COMMAND} -DCTEST=${CMAKE_CTEST_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 "-DLABELS=${VFC_TEST_LABELS}" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_labels.cmake)
vfc_test_properties(tests.labels LABELS unit TIMEOUT 60)
