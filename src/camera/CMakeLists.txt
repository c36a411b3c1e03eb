# Camera paths (files, sampling, generators) and input-agnostic camera controllers. GLM only;
# no GL, no window system.
add_library(vfc_camera STATIC
    camera_path.cpp
    camera_rig.cpp
    default_viewpoint.cpp
    fly_controller.cpp
    frame_bounds.cpp
    generate_general.cpp
    generate_random.cpp
    generate_rotation.cpp
    generate_translation.cpp
    generator_support.cpp
    orbit_controller.cpp
    orientation.cpp
    path_csv.cpp
    path_file.cpp
    path_generator.cpp
    path_osg.cpp
    path_recorder.cpp
    path_sampling.cpp
    path_text.cpp
    whole_file.cpp)
target_include_directories(vfc_camera PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vfc_camera PUBLIC vfc_math vfc_scene)
