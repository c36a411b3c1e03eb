# What every command shares: what the binary was built from, atomic result files, results that
# must not overwrite inputs, CSV rows, --resolution, output name templates, JSON writing, hashing,
# a scene's memory, and loading a scene named on the command line. No GL.
add_library(vfc_app_common STATIC
    atomic_file.cpp
    build_info.cpp
    csv_rows.cpp
    distinct_files.cpp
    json_writer.cpp
    output_template.cpp
    process_memory.cpp
    resolution.cpp
    scene_memory.cpp
    scene_source.cpp)
target_include_directories(vfc_app_common PUBLIC ${PROJECT_SOURCE_DIR}/src)
# What build_info.cpp alone sees: configure-time facts as definitions, and the git revision from a
# header that every build refreshes (write_git_revision.cmake), so --version, the summaries and
# the bench reports name the commit that was built, not the one that was configured.
find_package(Git QUIET)
set(git_revision_header ${CMAKE_CURRENT_BINARY_DIR}/generated/git_revision.h)
add_custom_target(vfc_git_revision
    COMMAND ${CMAKE_COMMAND} -DGIT_EXECUTABLE=${GIT_EXECUTABLE} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DOUTPUT=${git_revision_header} -P ${CMAKE_CURRENT_SOURCE_DIR}/write_git_revision.cmake
    BYPRODUCTS ${git_revision_header}
    VERBATIM)
add_dependencies(vfc_app_common vfc_git_revision)
target_include_directories(vfc_app_common PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type_upper)
set_source_files_properties(build_info.cpp PROPERTIES COMPILE_DEFINITIONS
    "VFC_VERSION=\"${PROJECT_VERSION}\";VFC_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\";VFC_CXX_FLAGS=\"${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type_upper}}\"")
target_link_libraries(vfc_app_common PUBLIC vfc_cull vfc_math vfc_scene PRIVATE vfc_scene_loader)
