# glTF import tests. Models come from ../shared (next to the repository) when it exists; the
# tests that need it skip with a message otherwise. vfc_export: the export-gltf -> import round trip.
add_executable(vfc_gltf_tests
    gltf_handmade_test.cpp
    gltf_invalid_test.cpp
    gltf_models_test.cpp
    gltf_roundtrip_test.cpp
    gltf_test_support.cpp
    hierarchy_parts_test.cpp)
target_link_libraries(vfc_gltf_tests PRIVATE vfc_gltf vfc_scene_loader vfc_export GTest::gtest_main)
target_compile_definitions(vfc_gltf_tests PRIVATE VFC_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
gtest_discover_tests(vfc_gltf_tests DISCOVERY_TIMEOUT 60)
