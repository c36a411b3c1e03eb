# The culling hierarchy: the builder's layout and the visible set.
vfc_gtest(SOURCES hierarchy_test.cpp LIBRARIES vfc_scene TIMEOUT 600)

# A small scene of our own (a cube grid, an off-centre CAD part) for the tests that must not
# depend on a scene generator: the default viewpoint, the GL contexts and the capture.
add_library(vfc_test_scene STATIC test_scene.cpp)
target_include_directories(vfc_test_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vfc_test_scene PUBLIC vfc_scene)
