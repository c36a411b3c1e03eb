# What every command shares: atomic result files, results that must not overwrite inputs, CSV rows, --resolution, output name templates,
# JSON writing, hashing, a scene's memory, and loading a scene named on the command line. No GL.
add_library(vfc_app_common STATIC
    atomic_file.cpp
    csv_rows.cpp
    distinct_files.cpp
    json_writer.cpp
    output_template.cpp
    process_memory.cpp
    resolution.cpp
    scene_memory.cpp
    scene_source.cpp)
target_include_directories(vfc_app_common PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vfc_app_common PUBLIC vfc_cull vfc_math vfc_scene PRIVATE vfc_scene_loader)
