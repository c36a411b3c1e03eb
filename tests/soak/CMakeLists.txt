# Long runs, label soak (`ctest -L soak`): the resident set of the headless capture and of the
# viewer must not grow over a 10,000-frame street walk through the city with occlusion culling
# (issue 11); each prints its peak. Minutes each on software GL, so never in the default run.
set(work ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${work})
set(walk ${work}/city-walk-10000.csv)
add_test(NAME soak.city_walk_path COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/soak_paths.sh $<TARGET_FILE:vfcview> ${walk} 10000)
vfc_test_properties(soak.city_walk_path LABELS cli soak nosan TIMEOUT 300)
set_tests_properties(soak.city_walk_path PROPERTIES FIXTURES_SETUP city_walk)
foreach(occluder hiz chc++)
    string(REPLACE "+" "p" id ${occluder})
    add_test(NAME soak.capture_rss_${id}
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/rss_soak_test.sh capture-${occluder} 16
                     $<TARGET_FILE:vfcview> city --headless --backend osmesa --camera-path ${walk} --resolution 320x180
                     --occlusion ${occluder} --culler simd-aabb --frame-timeout 600 --quiet)
    vfc_test_properties(soak.capture_rss_${id} LABELS cli gl soak nosan TIMEOUT 5400)
    set_tests_properties(soak.capture_rss_${id} PROPERTIES FIXTURES_REQUIRED city_walk)
endforeach()
find_program(VFC_SOAK_XVFB_RUN xvfb-run)
if(VFC_SOAK_XVFB_RUN)
    add_test(NAME soak.viewer_rss_hiz
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/rss_soak_test.sh viewer-hiz 16 ${VFC_SOAK_XVFB_RUN} -a
                     -s "-screen 0 640x400x24" $<TARGET_FILE:vfcview> city --camera-path ${walk} --step-path
                     --frames 10000 --resolution 640x360 --occlusion hiz --culler simd-aabb --no-vsync)
    vfc_test_properties(soak.viewer_rss_hiz LABELS gl viewer soak nosan TIMEOUT 5400)
    set_tests_properties(soak.viewer_rss_hiz PROPERTIES FIXTURES_REQUIRED city_walk)
endif()
