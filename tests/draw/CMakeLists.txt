# Drawing, GL-free: the indirect command lists keep the per-leaf draw order exactly (chunked or
# not), merge only neighbouring same-mesh items into instances, split batches only at texture
# changes; the submission rule falls back and refuses as documented; the per-draw records hold the
# per-leaf path's values.
vfc_gtest(SOURCES gpu_cull_tables_test.cpp indirect_commands_test.cpp submit_support_test.cpp LIBRARIES vfc_draw_core)
