# Drawing, GL-free part (docs/drawing.md): the submission modes and the rule choosing one, the
# visible set as indirect commands and batches, the per-draw records the batched path uploads and
# the static tables of GPU-driven culling.
# The GL side (gl/indirect_submitter, gl/scene_gpu) executes what this builds.
add_library(vfc_draw_core STATIC draw_records.cpp gpu_cull_tables.cpp indirect_commands.cpp submit_mode.cpp submit_support.cpp)
target_include_directories(vfc_draw_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vfc_draw_core PUBLIC vfc_scene vfc_math)
