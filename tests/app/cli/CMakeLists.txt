# The command line, parsed without running anything: the shared parser's rules (CLI11 under
# vfcview's conventions) and every command's options.
vfc_gtest(SOURCES command_parser_test.cpp command_options_test.cpp
          LIBRARIES vfc_cli vfc_headless vfc_viewer vfc_bench_cmd vfc_gen_path vfc_export)

# The same end to end. The top-level flags print without a display.
vfc_expect_cli(version RC 0 STDERR "^$" STDOUT "^vfcview [0-9]+\\.[0-9]+\\.[0-9]+ \\(git ([0-9a-f]+(-dirty)?|unknown)\\)\n$"
               ARGS --version)
vfc_expect_cli(list_scenes RC 0 STDERR "^$" STDOUT "^factory\t[^\n]+\ncell\t[^\n]+\nshopfloor\t[^\n]+\ncity\t[^\n]+\n$"
               ARGS --list-scenes)
vfc_expect_cli(list_occluders RC 0 STDERR "^$" STDOUT "^none\n    [^\n]+\nhiz \\[:cpu\\|gpu\\]\n    [^\n]+\nchc\\+\\+ \\[:owners\\]\n    [^\n]+\n$"
               ARGS --list-occluders)
# Every valid --culler spec, one per line, registry order first; the image tests render each.
vfc_expect_cli(list_culler_configs RC 0 STDERR "^$"
               STDOUT "^none\nclip-aabb\n.*\nvfc-aabb:pc,oct,mask,tr,np\n.*\nsimple-sphere-nonsym\n.*\nsimd-aabb-mt\nvfc-dop14\n.*\nvfc-dop18:pc,oct,mask,tr,cone\n$"
               ARGS --list-culler-configs)
vfc_expect_cli(help_keys RC 0 STDERR "^$" STDOUT "\n  F1 +this help\n.*\n  1 +culler " ARGS --help-keys)
vfc_expect_cli(help_lists_top_level_flags RC 0 STDERR "^$" STDOUT "vfcview --list-scenes .*vfcview --help-keys "
               ARGS --help)
# One rule and one prefix for usage errors in every command.
vfc_expect_cli(headless_unknown_last_option RC 2 STDERR "^vfcview: unknown option '--bogus' \\(try vfcview --help\\)$"
               ARGS factory --headless --bogus)
# A bad occlusion stage is one line and exit 2, before a window (or the lack of a display) matters.
vfc_expect_cli(viewer_bad_occlusion RC 2
               STDERR "^vfcview: unknown occluder 'nope' \\(see --list-occluders\\) \\(try vfcview --help\\)$"
               ARGS --occlusion nope)
vfc_expect_cli(viewer_bad_submit RC 2
               STDERR "^vfcview: --submit must be auto, indirect, per-leaf or gpu, not 'x' \\(try vfcview --help\\)$"
               ARGS --submit x)
vfc_expect_cli(viewer_unknown_first_option RC 2 STDERR "^vfcview: unknown option '--bogus' \\(try vfcview --help\\)$"
               ARGS --bogus factory)
vfc_expect_cli(headless_missing_value RC 2 STDERR "^vfcview: --frames needs a value \\(try vfcview --help\\)$"
               ARGS factory --headless --frames)
vfc_expect_cli(headless_equals_value RC 2 STDERR "^vfcview: --warmup must be a whole number >= 0, not '-1' "
               ARGS factory --headless --warmup=-1)
# An option given once; --max-memory is read before any parser (app/vfcview/memory_limit.cpp).
vfc_expect_cli(max_memory_twice RC 2 STDERR "^vfcview: --max-memory is given twice. it takes one value"
               ARGS --max-memory 4G --max-memory 8G --version)
# An output's extension is checked, but not that of a device or a pipe written into.
vfc_expect_cli(export_gltf_to_a_device RC 0 STDERR "^$" ARGS export-gltf cell -o /dev/null)
vfc_expect_cli(export_gltf_wrong_extension RC 2
               STDERR "^vfcview export-gltf: -o x.gltf: this writes a .glb file. the name must end in .glb "
               ARGS export-gltf cell -o x.gltf)
vfc_expect_cli(bench_unknown_option RC 2
               STDERR "^vfcview bench: unknown option '--bogus' \\(try vfcview bench --help\\)$"
               ARGS bench --quick --bogus)
vfc_expect_cli(bench_missing_value RC 2 STDERR "^vfcview bench: --repeats needs a value "
               ARGS bench --repeats)
vfc_expect_cli(export_missing_value RC 2 STDERR "^vfcview export-gltf: -o needs a value "
               ARGS export-gltf cell -o)
vfc_expect_cli(export_unknown_option RC 2 STDERR "^vfcview export-bounds: unknown option '--bogus' "
               ARGS export-bounds --bogus cell)
# A built-in scene has only its authored hierarchy: asking for the rebuilt one is refused by name
# rather than answered with the authored tree (export, capture, viewer script, bench).
vfc_expect_cli(export_rebuilt_of_builtin RC 2 STDERR "^vfcview export-bounds: builtin:cell: no rebuilt hierarchy to cull"
               ARGS export-bounds cell -o rebuilt.json --hierarchy rebuilt)
vfc_expect_cli(gen_path_unknown_option RC 2 STDERR "^vfcview gen-path: unknown option '--fly' "
               ARGS gen-path general --fly -o p.csv)
# After `--`, an argument is the scene even when it looks like an option.
vfc_expect_cli(double_dash_scene RC 2 STDERR "^vfcview: -x\\.glb: " ARGS --headless -- -x.glb)

# A scene file named like an option opens after `--` (needs GL: a one-frame capture).
vfc_cli_test(double_dash_opens_scene LABELS gl TIMEOUT 120
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/double_dash_test.sh $<TARGET_FILE:vfcview>
                     ${CMAKE_CURRENT_BINARY_DIR}/dash)

# The committed scenes/ folder: camera paths byte-identical to what the generator writes now, and
# the small hand-written glTF loads with its documented counts.
foreach(part paths small)
    vfc_cli_test(scenes_${part} TIMEOUT 120
                 COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scenes_test.sh $<TARGET_FILE:vfcview> ${PROJECT_SOURCE_DIR} ${part})
endforeach()

# Inputs and outputs that are not plain files (FIFOs, devices, links), results that are inputs,
# and command lines that only look fine: one line and exit 2, or a run that works; never a hang.
# Label gl: some cases render (OSMesa), whose own leaks the sanitizer tree suppresses for gl tests.
vfc_cli_test(odd_files LABELS gl TIMEOUT 300
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/odd_files_test.sh $<TARGET_FILE:vfcview>
                     ${CMAKE_CURRENT_BINARY_DIR}/odd-files)

# --max-memory: a large glTF stops with one line under a small limit and loads under a large one.
# Not in the sanitizer tree: AddressSanitizer's shadow mappings count against RLIMIT_DATA.
vfc_cli_test(max_memory LABELS nosan TIMEOUT 300
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/max_memory_test.sh $<TARGET_FILE:vfcview> ${CMAKE_CURRENT_BINARY_DIR}/max-memory)

# A read-only output folder: one line and exit 2 from every command that writes, before its work.
vfc_cli_test(read_only_output LABELS gl TIMEOUT 300
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/read_only_output_test.sh $<TARGET_FILE:vfcview>
                     ${CMAKE_CURRENT_BINARY_DIR}/read-only)
set_tests_properties(app.cli.read_only_output PROPERTIES SKIP_RETURN_CODE 77)
