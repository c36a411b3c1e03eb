# The command line, parsed without running anything: the shared parser's rules (CLI11 under
# vfcview's conventions) and every command's options. ctest label "cli".
add_executable(vfc_cli_tests
    command_parser_test.cpp
    command_options_test.cpp)
target_link_libraries(vfc_cli_tests PRIVATE vfc_cli vfc_headless vfc_viewer vfc_bench_cmd vfc_gen_path
                                            vfc_export GTest::gtest_main)
gtest_discover_tests(vfc_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)
