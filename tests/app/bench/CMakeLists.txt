# The scaling study's measurement, grouped binding included (no GL).
vfc_gtest(SOURCES scaling_bench_test.cpp LIBRARIES vfc_bench_cmd vfc_builtin)
# `vfcview bench --quick` end to end: the report complete and consistent, --camera-path with and
# without --frames (no GL: the bench culls only).
vfc_cli_test(quick TIMEOUT 300 COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_quick_test.sh $<TARGET_FILE:vfcview>)
# --scaling: generated scenes of two sizes per family, every culler, the report consistent.
vfc_cli_test(scaling_quick TIMEOUT 300 COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scaling_quick_test.sh $<TARGET_FILE:vfcview>)
vfc_expect_cli(scaling_bad_size RC 2
               STDERR "^vfcview bench: --sizes must be a list of leaf counts from 1 to 1e7 \\(e\\.g\\. 1e3,1e6,250000\\), not '1e3,2\\.5'"
               ARGS bench --scaling --sizes 1e3,2.5)
vfc_expect_cli(scaling_too_large RC 2 STDERR "^vfcview bench: --sizes must be a list of leaf counts .*not '1e9'"
               ARGS bench --scaling --sizes 1e9)
vfc_expect_cli(scaling_bad_family RC 2 STDERR "^vfcview bench: --families must be a list of city, boxes, not 'city,towers'"
               ARGS bench --scaling --families city,towers)
vfc_expect_cli(sizes_without_scaling RC 2 STDERR "^vfcview bench: --sizes and --families need --scaling"
               ARGS bench --sizes 1e3)
vfc_expect_cli(scaling_with_scenes RC 2 STDERR "^vfcview bench: --scaling generates its scenes and walk"
               ARGS bench --scaling --scenes factory)
vfc_expect_cli(scaling_and_frames_rendered RC 2
               STDERR "^vfcview bench: --scaling, --frames-rendered and --animate are different runs"
               ARGS bench --scaling --frames-rendered)
vfc_expect_cli(cullers_without_mode RC 2 STDERR "^vfcview bench: --cullers needs --frames-rendered, --scaling or --animate"
               ARGS bench --cullers simd-aabb)
# --animate: moving objects, refit + cull per frame (no GL).
vfc_cli_test(animation_quick TIMEOUT 300 COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/animation_quick_test.sh $<TARGET_FILE:vfcview>)
vfc_expect_cli(animate_static_scene RC 2 STDERR "^vfcview bench: city: nothing in it moves"
               ARGS bench --animate --quick --scenes city)
vfc_expect_cli(animate_no_volume RC 2 STDERR "^vfcview bench: --animate: none reads no volume"
               ARGS bench --animate --cullers simd-aabb,none)
vfc_expect_cli(camera_path_rebuilt_of_builtin RC 2 STDERR "^vfcview bench: builtin:cell: no rebuilt hierarchy to cull"
               ARGS bench --scenes cell --camera-path ${PROJECT_SOURCE_DIR}/scenes/paths/cell-general.csv --hierarchy rebuilt
                    --output rebuilt)
vfc_expect_cli(frames_rendered_rebuilt_of_builtin RC 2 LABELS gl STDERR "^vfcview bench: builtin:cell: no rebuilt hierarchy to cull"
               ARGS bench --frames-rendered --scenes cell --paths ${PROJECT_SOURCE_DIR}/scenes/paths --hierarchy rebuilt
                    --output rebuilt-frames)
vfc_expect_cli(animate_camera_path RC 2 STDERR "^vfcview bench: --animate culls the generated paths"
               ARGS bench --animate --camera-path x.csv)
# --frames-rendered: headless rendered frames per culler x occluder, on a 160x90 viewport (a GL
# context); its counts checked against the frustum culler and the item-id oracle on every frame.
vfc_cli_test(frames_rendered LABELS gl TIMEOUT 300
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/frames_rendered_test.sh $<TARGET_FILE:vfcview>
                     ${PROJECT_SOURCE_DIR}/scenes/paths)
# Bad input exits 2 with one line naming the value, before any GL exists.
vfc_expect_cli(frames_rendered_unknown_occluder RC 2 STDERR "^vfcview bench: --occlusion: unknown occluder 'nope'"
               ARGS bench --frames-rendered --occlusion nope)
vfc_expect_cli(frames_rendered_unknown_culler RC 2 STDERR "^vfcview bench: --cullers: unknown culler 'nope'"
               ARGS bench --frames-rendered --cullers simd-aabb,nope)
vfc_expect_cli(frames_rendered_unknown_scene RC 2
               STDERR "^vfcview bench: .*no committed camera paths for scene '.*small\\.gltf'"
               ARGS bench --frames-rendered --scenes ${PROJECT_SOURCE_DIR}/scenes/small/small.gltf)
# A scene that is not there is found before any other is measured.
vfc_expect_cli(missing_scene RC 2 STDERR "^vfcview bench: x\\.glb: no such file$"
               ARGS bench --quick --scenes cell,x.glb)
vfc_expect_cli(stages_without_frames_rendered RC 2
               STDERR "^vfcview bench: --occlusion, --submit, --spread, --paths and --\\[no-\\]depth-seed need --frames-rendered"
               ARGS bench --occlusion hiz)
vfc_expect_cli(frames_rendered_unknown_submit RC 2
               STDERR "^vfcview bench: --submit must be a list of auto, indirect, per-leaf, gpu, not 'per-leaf,batched'"
               ARGS bench --frames-rendered --submit per-leaf,batched)
# Culler specs hold commas: "vfc-aabb:pc,zz" is one spec (with a bad option), not a culler 'zz'.
vfc_expect_cli(frames_rendered_culler_options RC 2 STDERR "^vfcview bench: --cullers: culler 'vfc-aabb': .*'zz'"
               ARGS bench --frames-rendered --cullers simd-aabb,vfc-aabb:pc,zz)
