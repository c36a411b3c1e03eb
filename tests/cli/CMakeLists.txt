# End-to-end tests of the vfcview command line.
add_test(NAME cli.bench_quick COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_quick_test.sh $<TARGET_FILE:vfcview>)
set_tests_properties(cli.bench_quick PROPERTIES TIMEOUT 300)
# Every valid --culler spec, one per line, registry order first; the scripts render each of them.
add_test(NAME cli_list_culler_configs
         COMMAND ${CMAKE_COMMAND} -DVFCVIEW=$<TARGET_FILE:vfcview> -DARGS=--list-culler-configs -DEXPECT_RC=0
                 "-DEXPECT_STDOUT=^none\nclip-aabb\n.*\nvfc-aabb:pc,oct,mask,tr,np\n.*\nsimple-sphere-nonsym\n$"
                 -P ${PROJECT_SOURCE_DIR}/tests/render/expect_cli.cmake)
set_tests_properties(cli_list_culler_configs PROPERTIES TIMEOUT 60)
