# Planes, frustum, bounding volumes and the exact reference tests. GLM only; no GL.
vfc_core_library(math
    SOURCES bounds.cpp camera_pose.cpp exact_classify.cpp frustum.cpp symmetric_eigen.cpp
    PUBLIC_HEADERS bounds.h camera_pose.h exact_classify.h frustum.h
    DEPENDS glm::glm)
target_compile_definitions(vfc_math PUBLIC GLM_ENABLE_EXPERIMENTAL)
