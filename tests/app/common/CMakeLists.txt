# What every command shares: output file templates, writing result files, what the binary was built from.
# VFC_TEST_BUILD_TYPE: the build type the tests were configured with, for build_info_test.cpp.
vfc_gtest(SOURCES output_template_test.cpp atomic_file_test.cpp build_info_test.cpp LIBRARIES vfc_app_common
          DEFINITIONS VFC_TEST_BUILD_TYPE="${CMAKE_BUILD_TYPE}" TIMEOUT 300)
