# Long runs, label soak (`ctest -L soak`): the resident set of the headless capture and of the
# viewer must not grow over 10,000 frames of a street walk through the city with occlusion culling
# (a 2,000-frame walk played five times: what a frame needs is reached on the first lap);
# over 100,000 frames of a factory walk with two cullers and hiz (within 2 %); nor in the viewer
# over 10,000 factory frames that switch culler, options, hierarchy, compare culler and occlusion
# every 100 frames and reload the scene every 1,000. Each prints its peak. Minutes to an hour each
# on software GL, so never in the default run.
set(work ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${work})
set(walk ${work}/city-walk-10000.csv)
add_test(NAME soak.city_walk_path
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/soak_paths.sh $<TARGET_FILE:vfcview> ${walk} 10000 city 2000)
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

# 10^5 factory frames: two cullers behind hiz, the watchdog armed (a frame over 60 s fails).
set(factory_walk ${work}/factory-walk-100000.csv)
add_test(NAME soak.factory_walk_path
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/soak_paths.sh $<TARGET_FILE:vfcview> ${factory_walk} 100000 factory)
vfc_test_properties(soak.factory_walk_path LABELS cli soak nosan TIMEOUT 300)
set_tests_properties(soak.factory_walk_path PROPERTIES FIXTURES_SETUP factory_walk)
add_test(NAME soak.capture_rss_factory_100k
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/rss_soak_test.sh capture-factory-100k 2%
                 $<TARGET_FILE:vfcview> factory --headless --backend osmesa --camera-path ${factory_walk}
                 --resolution 160x90 --culler vfc-aabb:pc,mask,np --culler simd-aabb --occlusion hiz
                 --frame-timeout 60 --quiet)
vfc_test_properties(soak.capture_rss_factory_100k LABELS cli gl soak nosan TIMEOUT 10800)
set_tests_properties(soak.capture_rss_factory_100k PROPERTIES FIXTURES_REQUIRED factory_walk)
# The viewer switching everything: RSS flat here; in the sanitizer tree (where `ctest -L soak`
# runs it too) LeakSanitizer checks the exit.
if(VFC_SOAK_XVFB_RUN)
    set(script ${work}/viewer-switching-10000.vfcs)
    add_test(NAME soak.viewer_switching_script
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/viewer_switching_script.sh ${script} 10000 factory)
    vfc_test_properties(soak.viewer_switching_script LABELS cli soak TIMEOUT 60)
    set_tests_properties(soak.viewer_switching_script PROPERTIES FIXTURES_SETUP viewer_switching)
    add_test(NAME soak.viewer_rss_switching
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/rss_soak_test.sh viewer-switching 16 ${VFC_SOAK_XVFB_RUN} -a
                     -s "-screen 0 640x400x24" $<TARGET_FILE:vfcview> factory --script ${script}
                     --resolution 640x360 --no-vsync)
    vfc_test_properties(soak.viewer_rss_switching LABELS gl viewer soak TIMEOUT 7200)
    set_tests_properties(soak.viewer_rss_switching PROPERTIES FIXTURES_REQUIRED viewer_switching)
endif()
# The memory soaks judge a process's high-water mark, which depends on what else runs: beside the
# capture soak the viewer's once reached 372 MiB in its first fifth and 405 in its last (a "growth"
# of 32), alone 406 and 406. `ctest -j` therefore runs each of them alone.
set_tests_properties(soak.capture_rss_hiz soak.capture_rss_chcpp soak.capture_rss_factory_100k PROPERTIES RUN_SERIAL TRUE)
if(VFC_SOAK_XVFB_RUN)
    set_tests_properties(soak.viewer_rss_hiz soak.viewer_rss_switching PROPERTIES RUN_SERIAL TRUE)
endif()
