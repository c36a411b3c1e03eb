# The vfcview program, one folder per target: common/ is what every command shares, cli/ the one
# command-line parser, headless/, export/, gen_path/, bench/ and viewer/ the commands' libraries
# (so tests drive them), vfcview/ the executable that dispatches to them.
find_package(nlohmann_json 3 CONFIG REQUIRED)

# Configure-time facts for run summaries and --version (a rebuild after a commit without
# reconfiguring keeps the old revision; the summary is a record of the build, not of the checkout).
execute_process(COMMAND git rev-parse HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE VFC_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE git_rc)
if(NOT git_rc EQUAL 0 OR VFC_GIT_REVISION STREQUAL "")
    set(VFC_GIT_REVISION "unknown")
endif()

add_subdirectory(common)
add_subdirectory(cli)
add_subdirectory(headless)
add_subdirectory(export)
add_subdirectory(gen_path)
add_subdirectory(bench)
add_subdirectory(viewer)
add_subdirectory(vfcview)
