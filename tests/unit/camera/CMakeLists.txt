add_executable(vfc_camera_tests
    controller_test.cpp
    path_generator_test.cpp
    path_io_test.cpp
    path_sampling_test.cpp)
target_link_libraries(vfc_camera_tests PRIVATE vfc_camera GTest::gtest_main)
gtest_discover_tests(vfc_camera_tests DISCOVERY_TIMEOUT 60)

# The gen-path subcommand end to end: exit codes, one-line errors, files written.
if(TARGET vfcview)
    add_test(NAME cli.gen_path
             COMMAND ${CMAKE_COMMAND} -DVFCVIEW=$<TARGET_FILE:vfcview> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/gen_path_cli
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/gen_path_cli.cmake)
endif()
