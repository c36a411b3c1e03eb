# The vfcview program, one folder per target: common/ is what every command shares, cli/ the one
# command-line parser, headless/, export/, gen_path/, bench/ and viewer/ the commands' libraries
# (so tests drive them), vfcview/ the executable that dispatches to them.
find_package(nlohmann_json 3 CONFIG REQUIRED)

add_subdirectory(common)
add_subdirectory(cli)
add_subdirectory(headless)
add_subdirectory(export)
add_subdirectory(gen_path)
add_subdirectory(bench)
add_subdirectory(viewer)
add_subdirectory(vfcview)
