# A project outside vfcview that embeds the culling core through the installed package, as a
# scene-graph engine would: find_package(vfc), link vfc::core, cull its own hierarchy.
cmake_minimum_required(VERSION 3.25)
project(vfc_consumer LANGUAGES CXX)
find_package(vfc 0.1 CONFIG REQUIRED)
add_executable(vfc_consumer main.cpp)
target_link_libraries(vfc_consumer PRIVATE vfc::core)
