# The export subcommands (export-bounds, export-gltf). No GL: a library so tests call them.
add_library(vfc_export STATIC
    bounds_export.cpp
    cmd_export_bounds.cpp
    cmd_export_gltf.cpp
    export_command.cpp
    glb_export.cpp)
target_include_directories(vfc_export PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vfc_export PUBLIC vfc_scene vfc_app_common vfc_cli PRIVATE vfc_builtin vfc_scene_loader)
