#pragma once
// Two hierarchies equal bit for bit, array by array (volumes compared as bytes, so that NaN and
// -0 count): for builders that must give the same tree another way (depth-first, two threads).

#include "vfc/scene/cull_hierarchy.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <vector>

namespace vfc::test {

template <class T>
std::vector<unsigned char> bytesOf(const std::vector<T>& v) {
    const auto* p = reinterpret_cast<const unsigned char*>(v.data());
    return std::vector<unsigned char>(p, p + v.size() * sizeof(T));
}

inline void expectBitIdentical(const CullHierarchy& a, const CullHierarchy& b) {
    EXPECT_EQ(a.subtreeEnd, b.subtreeEnd);
    EXPECT_EQ(a.parent, b.parent);
    EXPECT_EQ(a.depth, b.depth);
    EXPECT_EQ(a.nodePayload, b.nodePayload);
    EXPECT_EQ(a.leafBegin, b.leafBegin);
    EXPECT_EQ(a.leafEnd, b.leafEnd);
    EXPECT_EQ(a.leafNode, b.leafNode);
    EXPECT_EQ(a.leafTriangles, b.leafTriangles);
    EXPECT_EQ(a.leafTrianglePrefix, b.leafTrianglePrefix);
    EXPECT_EQ(a.maxDepth, b.maxDepth);
    EXPECT_EQ(std::bit_cast<uint32_t>(a.coordinateBound), std::bit_cast<uint32_t>(b.coordinateBound));
    EXPECT_EQ(bytesOf(a.aabb), bytesOf(b.aabb));
    EXPECT_EQ(bytesOf(a.obb), bytesOf(b.obb));
    EXPECT_EQ(bytesOf(a.sphere), bytesOf(b.sphere));
}

}  // namespace vfc::test
