# glTF 2.0 import (Debian's tinygltf, checked by our own validation).
add_library(vfc_gltf STATIC
    accessor_view.cpp
    bvh_builder.cpp
    camera_import.cpp
    confined_fs.cpp
    glb_container.cpp
    gltf_importer.cpp
    material_import.cpp
    mesh_decoder.cpp
    model_validation.cpp
    node_reader.cpp
    node_transform.cpp
    scene_assembly.cpp
    triangle_chunks.cpp)
target_include_directories(vfc_gltf PUBLIC ${PROJECT_SOURCE_DIR}/src)
# tinygltf stays private to this library.
target_link_libraries(vfc_gltf PUBLIC vfc_scene PRIVATE vfc_tinygltf)
