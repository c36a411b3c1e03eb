# The interactive viewer under Xvfb (run_viewer_test.sh starts it with xvfb-run): ctest label "gl".
# Small windows, few frames.
add_executable(vfc_image_compare image_compare_tool.cpp)
target_link_libraries(vfc_image_compare PRIVATE vfc_headless vfc_gl)
add_executable(vfc_ui_check ui_check_tool.cpp)
target_link_libraries(vfc_ui_check PRIVATE vfc_headless vfc_gl vfc_ui)
find_program(VFC_XVFB_RUN xvfb-run)
if(VFC_XVFB_RUN)
    foreach(case frames script baseline bad_script_line no_display culling_identical cutaway plots viewport scene_aspect)
        add_test(NAME viewer_${case}
                 COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_viewer_test.sh ${case} $<TARGET_FILE:vfcview>
                         $<TARGET_FILE:vfc_image_compare> ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}
                         $<TARGET_FILE:vfc_ui_check>)
        set_tests_properties(viewer_${case} PROPERTIES LABELS gl TIMEOUT 300)
        # Under the sanitizers, leak checking is off for the windowed viewer only: Mesa's GLX
        # driver module allocates for the display's lifetime and is unloaded at exit, so its
        # leaks arrive as "<unknown module>" and cannot be suppressed by name. AddressSanitizer's
        # memory-error checks and UBSan still run; the headless tests keep leak checking.
        if(VFC_SANITIZE)
            set_tests_properties(viewer_${case} PROPERTIES
                                 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
        endif()
    endforeach()
else()
    message(STATUS "xvfb-run not found: the viewer tests are skipped (third_party/install-deps.sh installs xvfb)")
endif()

# Viewer, headless capture and bench report the same per-frame counters (needs the viewer, so Xvfb).
if(VFC_XVFB_RUN)
    add_test(NAME viewer_counters_agree
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/counters_agree_test.sh $<TARGET_FILE:vfcview> ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(viewer_counters_agree PROPERTIES LABELS gl TIMEOUT 300)
    if(VFC_SANITIZE)
        set_tests_properties(viewer_counters_agree PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
    endif()
endif()
