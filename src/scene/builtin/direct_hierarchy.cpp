#include "scene/builtin/direct_hierarchy.h"

#include "scene/builtin/mesh_builder.h"
#include "vfc/scene/hierarchy_builder.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace vfc {

uint32_t DirectHierarchyWriter::prototype(MeshBuilder&& b, uint32_t material) {
    MeshData m = b.take();
    std::vector<glm::vec3> pts(m.vertices.size());
    for (size_t i = 0; i < pts.size(); ++i) pts[i] = m.vertices[i].position;
    protos_.push_back(Prototype{static_cast<uint32_t>(s_.indices.size()), static_cast<uint32_t>(m.indices.size()),
                                static_cast<uint32_t>(s_.vertices.size()), material, obbFromAabb(aabbFromPoints(pts))});
    s_.vertices.insert(s_.vertices.end(), m.vertices.begin(), m.vertices.end());
    s_.indices.insert(s_.indices.end(), m.indices.begin(), m.indices.end());
    return static_cast<uint32_t>(protos_.size() - 1);
}

uint32_t DirectHierarchyWriter::open(int32_t parent) { return push(parent); }

void DirectHierarchyWriter::close(uint32_t group) { h().subtreeEnd[group] = h().nodeCount(); }

void DirectHierarchyWriter::leaf(int32_t parent, uint32_t p, uint32_t xf) {
    const uint32_t i = push(parent);
    CullHierarchy& hh = h();
    const Prototype& pr = protos_[p];
    const glm::mat4& m = s_.transforms[xf];
    Obb o;
    o.center = glm::vec3(m * glm::vec4(pr.local.center, 1.0f));
    glm::vec3 half = pr.local.half;
    for (int a = 0; a < 3; ++a) {
        const glm::vec3 axis = glm::mat3(m) * pr.local.axes[a];
        // A rigid transform keeps the axes as they come (the city's boxes stay bit for bit).
        const float scale = glm::length(axis);
        const bool scaled = std::fabs(scale - 1.0f) > 1e-5f;
        o.axes[a] = scaled ? axis / scale : axis;
        if (scaled) half[a] *= scale;
    }
    // The transform's rounding, in every coordinate of the moved corners.
    const float mag = std::max({std::fabs(o.center.x), std::fabs(o.center.y), std::fabs(o.center.z)});
    o.half = half + glm::vec3(16.0f * FLT_EPSILON * (mag + glm::length(half)));
    hh.obb[i] = o;
    hh.aabb[i] = aabbAround(o);
    hh.sphere[i] = sphereAround(o);
    hh.nodePayload[i] = static_cast<uint32_t>(s_.drawItems.size());
    hh.leafTriangles.push_back(pr.indexCount / 3);
    s_.drawItems.push_back(DrawItem{pr.firstIndex, pr.indexCount, pr.baseVertex, pr.material, xf});
}

// Children follow their parent, so walking backwards merges every child before its parent is
// itself merged upwards.
void DirectHierarchyWriter::finish() {
    CullHierarchy& hh = h();
    for (uint32_t i = hh.nodeCount(); i-- > 0;) {
        if (!hh.isLeaf(i)) hh.obb[i] = obbFromAabb(hh.aabb[i]);
        if (i == 0) break;
        const auto p = static_cast<uint32_t>(hh.parent[i]);
        hh.aabb[p].expand(hh.aabb[i]);
        hh.sphere[p] = merge(hh.sphere[p], hh.sphere[i]);
    }
    finalizeHierarchy(hh);
    SceneHierarchy& sh = s_.authored;
    sh.leafDrawBegin.resize(hh.leafCount() + 1);
    sh.leafDrawItems.resize(hh.leafCount());
    for (uint32_t l = 0; l <= hh.leafCount(); ++l) sh.leafDrawBegin[l] = l;
    for (uint32_t l = 0; l < hh.leafCount(); ++l) sh.leafDrawItems[l] = hh.nodePayload[hh.leafNode[l]];
    s_.triangleCount = hh.leafTrianglePrefix.empty() ? 0 : hh.leafTrianglePrefix.back();
}

void DirectHierarchyWriter::reserve(size_t nodes) {
    CullHierarchy& hh = h();
    hh.subtreeEnd.reserve(nodes), hh.parent.reserve(nodes), hh.depth.reserve(nodes), hh.aabb.reserve(nodes);
    hh.obb.reserve(nodes), hh.sphere.reserve(nodes), hh.nodePayload.reserve(nodes);
}

uint32_t DirectHierarchyWriter::push(int32_t parent) {
    CullHierarchy& hh = h();
    const uint32_t i = hh.nodeCount();
    hh.subtreeEnd.push_back(i + 1);
    hh.parent.push_back(parent);
    hh.depth.push_back(parent < 0 ? 0 : static_cast<uint32_t>(hh.depth[parent] + 1));
    hh.aabb.emplace_back();
    hh.obb.emplace_back();
    hh.sphere.emplace_back();
    hh.nodePayload.push_back(0);
    return i;
}

}  // namespace vfc
