# End-to-end tests of the vfcview command line.
add_test(NAME cli.bench_quick COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_quick_test.sh $<TARGET_FILE:vfcview>)
set_tests_properties(cli.bench_quick PROPERTIES TIMEOUT 300)
