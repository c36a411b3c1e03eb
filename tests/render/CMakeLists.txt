# Headless image tests (OSMesa / EGL on Mesa llvmpipe): ctest label "gl". Small frames, few of
# them, so the whole set stays quick on a 2-core VM. Mesa's own leaks are suppressed for
# LeakSanitizer (tests/lsan.supp, Mesa libraries only).
set(vfc_gl_test_env "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp")
add_executable(vfc_render_tests
    capture_test.cpp
    context_render_test.cpp
    default_view_test.cpp
    frame_writer_test.cpp
    render_helpers.cpp
    test_scene.cpp)
target_link_libraries(vfc_render_tests PRIVATE vfc_headless vfc_export vfc_gl vfc_scene GTest::gtest_main)
find_package(nlohmann_json 3 CONFIG REQUIRED)
target_link_libraries(vfc_render_tests PRIVATE nlohmann_json::nlohmann_json)
gtest_discover_tests(vfc_render_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS gl TIMEOUT 300 ENVIRONMENT "${vfc_gl_test_env}")

# The command line: bad inputs exit 2 with one line on stderr, before any frame is rendered.
set(cli_dir ${CMAKE_CURRENT_BINARY_DIR}/cli)
file(MAKE_DIRECTORY ${cli_dir})
file(WRITE ${cli_dir}/not-a-folder "x")
file(WRITE ${cli_dir}/malformed.csv "t,px,py,pz,qx,qy,qz,qw\n0,1,2,3\n")
function(vfc_cli_test name rc stderr_regex)
    add_test(NAME ${name}
             COMMAND ${CMAKE_COMMAND} -DVFCVIEW=$<TARGET_FILE:vfcview> "-DARGS=${ARGN}" -DEXPECT_RC=${rc}
                     "-DEXPECT_STDERR=${stderr_regex}" -DWORKDIR=${cli_dir} -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_cli.cmake)
    set_tests_properties(${name} PROPERTIES LABELS gl TIMEOUT 120 ENVIRONMENT "${vfc_gl_test_env}")
endfunction()
vfc_cli_test(cli_headless_bad_resolution 2 "^vfcview: --resolution must be WxH.*, not '12x' "
             factory --headless --resolution 12x)
vfc_cli_test(cli_headless_zero_resolution 2 "^vfcview: --resolution must be WxH.*, not '0x10' "
             factory --headless --resolution 0x10)
vfc_cli_test(cli_headless_unknown_culler 2 "^vfcview: unknown culler 'nope'"
             factory --headless --culler nope)
vfc_cli_test(cli_headless_unknown_culler_option 2 "^vfcview: culler 'vfc-aabb': .*zz"
             factory --headless --culler vfc-aabb:zz)
vfc_cli_test(cli_headless_unknown_backend 2 "^vfcview: --backend must be auto, osmesa or egl, not 'vulkan'"
             factory --headless --backend vulkan)
vfc_cli_test(cli_headless_missing_path 2 "^vfcview: .*no-such-path\\.csv"
             factory --headless --camera-path no-such-path.csv)
vfc_cli_test(cli_headless_malformed_path 2 "^vfcview: .*malformed\\.csv:2"
             factory --headless --camera-path malformed.csv)
vfc_cli_test(cli_headless_unwritable_output 2 "^vfcview: cannot .*not-a-folder"
             factory --headless --output not-a-folder/{frame}.png)
vfc_cli_test(cli_headless_unwritable_timings 2 "^vfcview: cannot .*not-a-folder"
             factory --headless --timings not-a-folder/t.csv)

# With the built-in scenes (factory_cullers_agree.sh says what it checks).
if(TARGET vfc_builtin)
    add_test(NAME cli_headless_factory_cullers_agree
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/factory_cullers_agree.sh $<TARGET_FILE:vfcview> ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(cli_headless_factory_cullers_agree PROPERTIES LABELS gl TIMEOUT 300
                         ENVIRONMENT "${vfc_gl_test_env}")
    # Every culler configuration on every factory case, and the committed baseline frames. Slow
    # under the sanitizers and adds nothing there (the capture path is covered above): nosan.
    foreach(scene factory cell shopfloor)
        add_test(NAME cli_headless_${scene}_all_cullers_agree
                 COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/builtin_cullers_agree.sh $<TARGET_FILE:vfcview> ${scene}
                         ${CMAKE_CURRENT_BINARY_DIR}/agree ${CMAKE_CURRENT_SOURCE_DIR}/baselines)
        set_tests_properties(cli_headless_${scene}_all_cullers_agree PROPERTIES LABELS "gl;nosan" TIMEOUT 600
                             ENVIRONMENT "${vfc_gl_test_env}")
    endforeach()
    # The million-node city the same way, on 2 frames: minutes on software GL, so a soak test
    # (ctest -L soak).
    add_test(NAME cli_headless_city_all_cullers_agree
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/builtin_cullers_agree.sh $<TARGET_FILE:vfcview> city
                     ${CMAKE_CURRENT_BINARY_DIR}/agree ${CMAKE_CURRENT_SOURCE_DIR}/baselines)
    set_tests_properties(cli_headless_city_all_cullers_agree PROPERTIES LABELS "gl;nosan;soak" TIMEOUT 3600
                         ENVIRONMENT "${vfc_gl_test_env};VFC_AGREE_FRAMES=2;VFC_AGREE_TIMEOUT=1200")
    # --hud draws the overlay into frames; without it frames show the scene only.
    add_test(NAME cli_headless_hud
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/hud_test.sh $<TARGET_FILE:vfcview> ${CMAKE_CURRENT_BINARY_DIR}/hud)
    set_tests_properties(cli_headless_hud PROPERTIES LABELS gl TIMEOUT 300 ENVIRONMENT "${vfc_gl_test_env}")
    # No arguments and no display: a headless capture of the default scene that says so.
    add_test(NAME cli_no_display_default_capture
             COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY ${CMAKE_COMMAND} -DVFCVIEW=$<TARGET_FILE:vfcview>
                     -DEXPECT_RC=0 "-DEXPECT_STDOUT=no display found; rendered a headless capture of 'factory' to out/vfcview-default.png"
                     -DWORKDIR=${cli_dir} -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_cli.cmake)
    set_tests_properties(cli_no_display_default_capture PROPERTIES LABELS gl TIMEOUT 120
                         ENVIRONMENT "${vfc_gl_test_env}")
endif()
