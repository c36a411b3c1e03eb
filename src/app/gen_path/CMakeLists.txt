# The gen-path subcommand; its options apart from the command so tests parse without running it.
add_library(vfc_gen_path STATIC cmd_gen_path.cpp gen_path_options.cpp)
target_include_directories(vfc_gen_path PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vfc_gen_path PUBLIC vfc_cli vfc_camera PRIVATE vfc_app_common vfc_scene_loader)
