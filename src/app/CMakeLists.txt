add_executable(vfcview
    main.cpp
    cli.cpp
    subcommands.cpp)
# The binary sits at the top of the build tree: build/vfcview.
set_target_properties(vfcview PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(vfcview PRIVATE vfc_cull)
target_compile_definitions(vfcview PRIVATE VFC_VERSION="${PROJECT_VERSION}")
