# Bounds and their fits, the frustum (planes, corners, degenerate projections), the exact
# reference classification and the octant bound, and the volumes carried by moving objects.
vfc_gtest(SOURCES bounds_test.cpp bounds_transform_test.cpp frustum_test.cpp LIBRARIES vfc_math TIMEOUT 600)
