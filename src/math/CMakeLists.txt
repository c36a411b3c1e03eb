# Planes, frustum, bounding volumes and the exact reference tests. GLM only; no GL.
add_library(vfc_math STATIC
    bounds.cpp
    camera_pose.cpp
    exact_classify.cpp
    frustum.cpp
    symmetric_eigen.cpp)
target_include_directories(vfc_math PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vfc_math PUBLIC glm::glm)
target_compile_definitions(vfc_math PUBLIC GLM_ENABLE_EXPERIMENTAL)
