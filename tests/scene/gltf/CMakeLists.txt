# glTF import tests. Everything the importer must do with good and damaged files is tested on
# files the tests write themselves (a hand-made model, and a generated corpus of damaged ones, one
# per error class of Khronos' glTF-Validator corpus): they need nothing beside the repository.
# Where ../shared is beside the project, a second binary (label shared) adds the real models and
# the validator corpus itself. vfc_export: the export-gltf -> import round trip.
set(support gltf_test_support.cpp handmade_model.cpp generated_corpus.cpp)
vfc_gtest(SOURCES gltf_handmade_test.cpp generated_corpus_test.cpp gltf_roundtrip_test.cpp hierarchy_parts_test.cpp
                  ${support}
          LIBRARIES vfc_gltf vfc_scene_loader vfc_export)
# The nodes reader against tinygltf's own parse of the same texts.
vfc_gtest(PART node_reader SOURCES node_reader_test.cpp LIBRARIES vfc_gltf vfc_tinygltf)
if(EXISTS ${PROJECT_SOURCE_DIR}/../shared)
    vfc_gtest(PART shared LABELS shared SOURCES gltf_invalid_test.cpp gltf_models_test.cpp ${support}
              LIBRARIES vfc_gltf vfc_scene_loader
              DEFINITIONS VFC_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
endif()
