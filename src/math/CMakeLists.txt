# Planes, frustum, bounding volumes and the exact reference tests. GLM only; no GL.
add_library(vfc_math STATIC
    bounds.cpp
    camera_pose.cpp
    exact_classify.cpp
    frustum.cpp
    symmetric_eigen.cpp)
# Public headers (include/vfc/math/), installed with the library; internal ones stay in src/.
target_sources(vfc_math PUBLIC FILE_SET HEADERS BASE_DIRS ${PROJECT_SOURCE_DIR}/include FILES
          ${PROJECT_SOURCE_DIR}/include/vfc/math/bounds.h
          ${PROJECT_SOURCE_DIR}/include/vfc/math/camera_pose.h
          ${PROJECT_SOURCE_DIR}/include/vfc/math/exact_classify.h
          ${PROJECT_SOURCE_DIR}/include/vfc/math/frustum.h)
target_include_directories(vfc_math PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_compile_features(vfc_math PUBLIC cxx_std_20)
add_library(vfc::math ALIAS vfc_math)
set_target_properties(vfc_math PROPERTIES EXPORT_NAME math)
target_link_libraries(vfc_math PUBLIC glm::glm)
target_compile_definitions(vfc_math PUBLIC GLM_ENABLE_EXPERIMENTAL)
