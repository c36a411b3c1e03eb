# Bounds and their fits, the frustum (planes, corners, degenerate projections), the exact
# reference classification and the octant bound.
vfc_gtest(SOURCES bounds_test.cpp frustum_test.cpp LIBRARIES vfc_math TIMEOUT 600)
