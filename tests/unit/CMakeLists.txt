add_executable(vfc_unit_tests
    bounds_test.cpp
    cull_paths_test.cpp
    frustum_test.cpp
    registry_test.cpp
    temporal_coherence_test.cpp
    vfc_frame_test.cpp
    cull_random_pairs_test.cpp)
target_link_libraries(vfc_unit_tests PRIVATE vfc_cull GTest::gtest_main)
gtest_discover_tests(vfc_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
