# export-bounds and export-gltf: JSON and GLB written from built-in scenes, bad input refused.
find_package(nlohmann_json 3 CONFIG REQUIRED)
vfc_gtest(SOURCES export_test.cpp
          LIBRARIES vfc_export vfc_builtin vfc_tinygltf nlohmann_json::nlohmann_json)
