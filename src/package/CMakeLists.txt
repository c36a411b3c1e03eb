# The culling core as an installable CMake package, for engines that embed the cullers:
#   find_package(vfc) ... target_link_libraries(app PRIVATE vfc::core)
# vfc::math, vfc::scene and vfc::cull are the three libraries; vfc::core is all of them. Headers
# install under include/vfc/ (<vfc/cull/registry.h> ...), so they cannot collide with another
# project's math/ or scene/ headers.
include(CMakePackageConfigHelpers)

add_library(vfc_core INTERFACE)
target_link_libraries(vfc_core INTERFACE vfc_math vfc_scene vfc_cull)
set_target_properties(vfc_core PROPERTIES EXPORT_NAME core)
add_library(vfc::core ALIAS vfc_core)

install(TARGETS vfc_math vfc_scene vfc_cull vfc_core EXPORT vfcTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(vfc_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/vfc)
install(EXPORT vfcTargets NAMESPACE vfc:: DESTINATION ${vfc_cmake_dir})
configure_package_config_file(vfcConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/vfcConfig.cmake
                              INSTALL_DESTINATION ${vfc_cmake_dir})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/vfcConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/vfcConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/vfcConfigVersion.cmake
        DESTINATION ${vfc_cmake_dir})
