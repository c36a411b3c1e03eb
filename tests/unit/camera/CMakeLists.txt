add_executable(vfc_camera_tests
    controller_test.cpp
    path_generator_test.cpp
    path_io_test.cpp
    path_sampling_test.cpp)
target_link_libraries(vfc_camera_tests PRIVATE vfc_camera GTest::gtest_main)
gtest_discover_tests(vfc_camera_tests DISCOVERY_TIMEOUT 60)
