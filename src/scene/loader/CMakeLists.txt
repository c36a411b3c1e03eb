# One entry point for every scene source: built-in names and .gltf/.glb files. No GL.
add_library(vfc_scene_loader STATIC scene_loader.cpp)
target_include_directories(vfc_scene_loader PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vfc_scene_loader PUBLIC vfc_scene PRIVATE vfc_gltf vfc_builtin)
