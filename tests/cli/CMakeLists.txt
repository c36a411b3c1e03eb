# End-to-end tests of the vfcview command line.
add_test(NAME cli.bench_quick COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_quick_test.sh $<TARGET_FILE:vfcview>)
set_tests_properties(cli.bench_quick PROPERTIES TIMEOUT 300)

# The committed scenes/ folder: camera paths byte-identical to what the generator writes now, and
# the small hand-written glTF loads with its documented counts.
foreach(part paths small)
    add_test(NAME cli.scenes_${part}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scenes_test.sh $<TARGET_FILE:vfcview> ${PROJECT_SOURCE_DIR} ${part})
    set_tests_properties(cli.scenes_${part} PROPERTIES LABELS cli TIMEOUT 120)
endforeach()
