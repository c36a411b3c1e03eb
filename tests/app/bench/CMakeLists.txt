# `vfcview bench --quick` end to end: the report complete and consistent, --camera-path with and
# without --frames (no GL: the bench culls only).
vfc_cli_test(quick TIMEOUT 300 COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_quick_test.sh $<TARGET_FILE:vfcview>)
