# The cullers: the registry, temporal coherence, and the two big sweeps (every configuration
# against the exact reference on random pairs, and the relations between options along paths).
vfc_gtest(SOURCES cull_paths_test.cpp cull_random_pairs_test.cpp registry_test.cpp temporal_coherence_test.cpp
                  frontier_culler_test.cpp parallel_culler_test.cpp wide_cullers_test.cpp
                  vfc_frame_test.cpp dop_kinds_test.cpp far_eye_test.cpp deep_chain_test.cpp
                  translation_sweep_test.cpp
          LIBRARIES vfc_cull TIMEOUT 600)
# Cullers on the factory with its objects moving (--animate): refit, volumesChanged, exactness.
# It needs the built-in scenes, which a core-only build (-DVFC_CORE_ONLY=ON) does not have.
if(NOT VFC_CORE_ONLY)
    vfc_gtest(PART moving SOURCES moving_objects_test.cpp LIBRARIES vfc_cull vfc_builtin TIMEOUT 600)
endif()
