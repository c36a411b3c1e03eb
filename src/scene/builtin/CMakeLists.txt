# The built-in procedural scenes: the paper's three factory cases and a city (no GL).
add_library(vfc_builtin STATIC
    builtin_scenes.cpp
    cell_scene.cpp
    city_scene.cpp
    direct_hierarchy.cpp
    factory_scene.cpp
    hall_layout.cpp
    kit_conveyor.cpp
    kit_core.cpp
    kit_hall.cpp
    kit_lines.cpp
    kit_machines.cpp
    kit_robot.cpp
    kit_storage.cpp
    mesh_builder.cpp
    random_boxes_scene.cpp
    scene_assembler.cpp
    shopfloor_scene.cpp)
target_link_libraries(vfc_builtin PUBLIC vfc_scene)
