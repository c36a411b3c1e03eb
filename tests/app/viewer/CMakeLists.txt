# The interactive viewer under Xvfb (each script starts one server, x_server.sh). Small windows,
# few frames. vfc_image_compare and vfc_ui_check are the scripts' helper tools.
vfc_gtest(SOURCES debug_lines_test.cpp LIBRARIES vfc_viewer vfc_test_scene)
add_executable(vfc_image_compare image_compare_tool.cpp)
target_link_libraries(vfc_image_compare PRIVATE vfc_headless vfc_gl)
add_executable(vfc_ui_check ui_check_tool.cpp)
target_link_libraries(vfc_ui_check PRIVATE vfc_headless vfc_gl vfc_ui)
find_program(VFC_XVFB Xvfb)
if(NOT VFC_XVFB)
    message(STATUS "Xvfb not found: the viewer tests are skipped (third_party/install-deps.sh installs xvfb)")
    return()
endif()
foreach(case frames script baseline bad_script_line no_display culling_identical occlusion_identical submit_identical
             cutaway plots
             viewport scene_aspect open_bad open_valid open_loading)
    vfc_cli_test(${case} LABELS gl viewer TIMEOUT 300
                 COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_viewer_test.sh ${case} $<TARGET_FILE:vfcview>
                         $<TARGET_FILE:vfc_image_compare> ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}
                         $<TARGET_FILE:vfc_ui_check>)
endforeach()
# With the factory's objects moving: viewer and capture report the same counters, frame for frame.
vfc_cli_test(animated_agree LABELS gl viewer TIMEOUT 300
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/animated_agree_test.sh $<TARGET_FILE:vfcview>
                     ${CMAKE_CURRENT_BINARY_DIR} ${PROJECT_SOURCE_DIR}/scenes/small/small.gltf)
# Viewer, headless capture and bench report the same per-frame counters.
vfc_cli_test(counters_agree LABELS gl viewer TIMEOUT 300
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/counters_agree_test.sh $<TARGET_FILE:vfcview>
                     ${CMAKE_CURRENT_BINARY_DIR})
