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

# Exit code, one-line stderr and stdout of one vfcview run (tests/render/expect_cli.cmake).
set(cli_work ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${cli_work})
function(vfc_expect name rc stderr_regex stdout_regex)
    add_test(NAME cli.${name}
             COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY ${CMAKE_COMMAND} -DVFCVIEW=$<TARGET_FILE:vfcview>
                     "-DARGS=${ARGN}" -DEXPECT_RC=${rc} "-DEXPECT_STDERR=${stderr_regex}"
                     "-DEXPECT_STDOUT=${stdout_regex}" -DWORKDIR=${cli_work}
                     -P ${PROJECT_SOURCE_DIR}/tests/render/expect_cli.cmake)
    set_tests_properties(cli.${name} PROPERTIES LABELS cli TIMEOUT 120)
endfunction()

# The top-level flags print without a display.
vfc_expect(version 0 "^$" "^vfcview [0-9]+\\.[0-9]+\\.[0-9]+ \\(git ([0-9a-f]+|unknown)\\)\n$" --version)
vfc_expect(list_scenes 0 "^$" "^factory\t[^\n]+\ncell\t[^\n]+\nshopfloor\t[^\n]+\ncity\t[^\n]+\n$" --list-scenes)
vfc_expect(help_keys 0 "^$" "\n  F1 +this help\n.*\n  1 +culler " --help-keys)
vfc_expect(help_lists_top_level_flags 0 "^$" "vfcview --list-scenes .*vfcview --help-keys " --help)
# One rule and one prefix for usage errors in every command.
vfc_expect(headless_unknown_last_option 2 "^vfcview: unknown option '--bogus' \\(try vfcview --help\\)$" ""
           factory --headless --bogus)
vfc_expect(viewer_unknown_first_option 2 "^vfcview: unknown option '--bogus' \\(try vfcview --help\\)$" ""
           --bogus factory)
vfc_expect(headless_missing_value 2 "^vfcview: --frames needs a value \\(try vfcview --help\\)$" ""
           factory --headless --frames)
vfc_expect(headless_equals_value 2 "^vfcview: --warmup must be a whole number >= 0, not '-1' " ""
           factory --headless --warmup=-1)
vfc_expect(bench_unknown_option 2 "^vfcview bench: unknown option '--bogus' \\(try vfcview bench --help\\)$" ""
           bench --quick --bogus)
vfc_expect(bench_missing_value 2 "^vfcview bench: --repeats needs a value " "" bench --repeats)
vfc_expect(export_missing_value 2 "^vfcview export-gltf: -o needs a value " "" export-gltf cell -o)
vfc_expect(export_unknown_option 2 "^vfcview export-bounds: unknown option '--bogus' " "" export-bounds --bogus cell)
vfc_expect(gen_path_unknown_option 2 "^vfcview gen-path: unknown option '--fly' " "" gen-path general --fly -o p.csv)
# After `--`, an argument is the scene even when it looks like an option.
vfc_expect(double_dash_scene 2 "^vfcview: -x\\.glb: " "" --headless -- -x.glb)

# A scene file named like an option opens after `--` (needs GL: a one-frame capture).
add_test(NAME cli.double_dash_opens_scene
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/double_dash_test.sh $<TARGET_FILE:vfcview> ${CMAKE_CURRENT_BINARY_DIR}/dash)
set_tests_properties(cli.double_dash_opens_scene PROPERTIES LABELS "cli;gl" TIMEOUT 120)

# Every valid --culler spec, one per line, registry order first; the scripts render each of them.
vfc_expect(list_culler_configs 0 "^$" "^none\nclip-aabb\n.*\nvfc-aabb:pc,oct,mask,tr,np\n.*\nsimple-sphere-nonsym\n$"
           --list-culler-configs)
