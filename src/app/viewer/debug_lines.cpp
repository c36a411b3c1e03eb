#include "app/viewer/debug_lines.h"

#include "vfc/math/exact_classify.h"

namespace vfc {
namespace {

// Corner index bits: 1 = +x (right), 2 = +y (top), 4 = +z (far for a frustum). Two corners
// share an edge when their indices differ in exactly one bit.
void appendBoxEdges(const glm::vec3 (&c)[8], const glm::vec4& color, std::vector<LineVertex>& out) {
    for (int a = 0; a < 8; ++a)
        for (int bit = 1; bit < 8; bit <<= 1)
            if (!(a & bit)) {
                out.push_back({c[a], color});
                out.push_back({c[a | bit], color});
            }
}

// A node's box; nothing for an empty or non-finite one.
void appendAabbEdges(const Aabb& b, const glm::vec4& color, std::vector<LineVertex>& out) {
    if (b.empty() || !isFinite(b)) return;
    glm::vec3 c[8];
    for (int k = 0; k < 8; ++k)
        c[k] = glm::vec3(k & 1 ? b.max.x : b.min.x, k & 2 ? b.max.y : b.min.y, k & 4 ? b.max.z : b.min.z);
    appendBoxEdges(c, color, out);
}

}  // namespace

void appendVerdictBoxes(const CullHierarchy& h, const std::vector<uint8_t>& verdicts, uint32_t maxDepth,
                        std::vector<LineVertex>& out) {
    const glm::vec4 outside(0.95f, 0.2f, 0.15f, 1.0f), inside(0.2f, 0.9f, 0.3f, 1.0f),
        intersecting(1.0f, 0.85f, 0.1f, 1.0f);
    const uint32_t n = std::min<uint32_t>(h.nodeCount(), static_cast<uint32_t>(verdicts.size()));
    for (uint32_t i = 0; i < n; ++i) {
        const uint8_t v = verdicts[i];
        if (v > static_cast<uint8_t>(Classification::Intersecting) || h.depth[i] > maxDepth) continue;
        const auto cls = static_cast<Classification>(v);
        appendAabbEdges(h.aabb[i],
                        cls == Classification::Outside ? outside : cls == Classification::Inside ? inside : intersecting,
                        out);
    }
}

void appendOccludedLeafBoxes(const CullHierarchy& h, const VisibleSet& frustumVisible, const VisibleSet& drawn,
                             std::vector<LineVertex>& out) {
    const glm::vec4 occluded(0.25f, 0.45f, 1.0f, 1.0f);
    for (const LeafRange& r : frustumVisible.ranges())
        for (uint32_t leaf = r.begin; leaf < r.end && leaf < h.leafCount(); ++leaf)
            if (!drawn.contains(leaf)) appendAabbEdges(h.aabb[h.leafNode[leaf]], occluded, out);
}

void appendFrustumLines(const Frustum& f, const glm::vec4& color, std::vector<LineVertex>& out) {
    glm::vec3 c[8];
    for (int k = 0; k < 8; ++k) c[k] = glm::vec3(f.exactCorners[static_cast<size_t>(k)]);
    appendBoxEdges(c, color, out);
    const glm::vec3 eye(f.pose.position);
    for (int k = 0; k < 4; ++k) {
        out.push_back({eye, color});
        out.push_back({c[k], color});
    }
}

}  // namespace vfc
