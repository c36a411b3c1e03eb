# The vfcview executable: the top-level command line and the subcommand table.
add_executable(vfcview
    main.cpp
    cli.cpp
    memory_limit.cpp
    subcommands.cpp)
# The binary sits at the top of the build tree: build/vfcview.
set_target_properties(vfcview PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(vfcview PRIVATE vfc_cli vfc_headless vfc_viewer vfc_cull vfc_export vfc_camera vfc_bench_cmd
                                      vfc_gen_path vfc_builtin vfc_occlusion)
install(TARGETS vfcview RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
