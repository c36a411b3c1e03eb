# Headless GL contexts (OSMesa / EGL on Mesa llvmpipe) render, render the same pixels, and culling
# never changes one; the batched submission draws what one call per item draws; GPU-driven culling
# draws the same and never hides a leaf the exact reference sees; the item-id oracle finds exactly
# the leaves that own pixels. Small frames, few of them, so the set stays quick on a 2-core VM.
vfc_gtest(GL SOURCES context_render_test.cpp depth_seed_test.cpp gpu_cull_test.cpp indirect_submit_test.cpp item_id_render_test.cpp render_helpers.cpp
          LIBRARIES vfc_gl vfc_cull vfc_builtin vfc_test_scene
          TIMEOUT 300)
