# The command-line parser every vfcview command uses (CLI11, header-only, from Debian) and the
# kinds of option value they share.
find_package(CLI11 CONFIG REQUIRED)
add_library(vfc_cli STATIC command_parser.cpp option_values.cpp)
target_include_directories(vfc_cli PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vfc_cli PUBLIC vfc_scene vfc_draw_core PRIVATE vfc_app_common vfc_cull CLI11::CLI11)
