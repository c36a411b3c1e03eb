# `vfcview bench --quick` end to end: the report complete and consistent, --camera-path with and
# without --frames (no GL: the bench culls only).
vfc_cli_test(quick TIMEOUT 300 COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_quick_test.sh $<TARGET_FILE:vfcview>)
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
               STDERR "^vfcview bench: .*no committed camera paths for scene 'x\\.glb'"
               ARGS bench --frames-rendered --scenes x.glb)
vfc_expect_cli(stages_without_frames_rendered RC 2
               STDERR "^vfcview bench: --cullers, --occlusion, --submit and --spread need --frames-rendered"
               ARGS bench --occlusion hiz)
vfc_expect_cli(frames_rendered_unknown_submit RC 2
               STDERR "^vfcview bench: --submit must be a list of auto, indirect, per-leaf, gpu, not 'per-leaf,batched'"
               ARGS bench --frames-rendered --submit per-leaf,batched)
# Culler specs hold commas: "vfc-aabb:pc,zz" is one spec (with a bad option), not a culler 'zz'.
vfc_expect_cli(frames_rendered_culler_options RC 2 STDERR "^vfcview bench: --cullers: culler 'vfc-aabb': .*'zz'"
               ARGS bench --frames-rendered --cullers simd-aabb,vfc-aabb:pc,zz)
