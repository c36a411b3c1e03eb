# glTF import tests. Models come from ../shared (next to the repository) when it exists; the
# tests that need it skip with a message otherwise. vfc_export: the export-gltf -> import round trip.
vfc_gtest(SOURCES gltf_handmade_test.cpp gltf_invalid_test.cpp gltf_models_test.cpp gltf_roundtrip_test.cpp
                  gltf_test_support.cpp hierarchy_parts_test.cpp
          LIBRARIES vfc_gltf vfc_scene_loader vfc_export
          DEFINITIONS VFC_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
