// Builds a row of boxes, culls it with two registry cullers and checks each leaf's verdict
// against the exact reference: what an engine embedding the cullers would do first.
#include <vfc/cull/registry.h>
#include <vfc/math/exact_classify.h>
#include <vfc/scene/hierarchy_builder.h>

#include <cstdio>
#include <vector>

int main() {
    vfc::HierarchyBuilder builder;
    const int32_t root = builder.addGroup(vfc::HierarchyBuilder::kNoParent);
    for (int i = 0; i < 64; ++i) {
        const float x = static_cast<float>(i) * 4.0f - 128.0f;
        std::vector<glm::vec3> corners{{x, 0, -20}, {x + 1, 1, -19}};
        builder.addLeaf(root, corners, 12);
    }
    const vfc::CullHierarchy h = builder.build();
    vfc::CameraPose pose;  // at the origin, looking down -Z
    vfc::Frustum frustum;
    if (auto e = vfc::makeFrustum(pose, vfc::Projection::perspective(1.0, 1.0, 0.1, 100.0), h.coordinateBound,
                                  frustum)) {
        std::fprintf(stderr, "vfc_consumer: %s\n", e->c_str());
        return 1;
    }
    for (const char* spec : {"vfc-aabb:pc,mask", "simd-aabb"}) {
        std::string error;
        auto culler = vfc::createCuller(spec, error);
        if (!culler) {
            std::fprintf(stderr, "vfc_consumer: %s\n", error.c_str());
            return 1;
        }
        culler->bind(h);
        vfc::VisibleSet visible;
        vfc::CullStats stats;
        culler->cull(frustum, visible, &stats);
        uint32_t exact = 0;
        for (uint32_t leaf = 0; leaf < h.leafCount(); ++leaf) {
            const bool in = vfc::classifyExact(frustum, h.aabb[h.leafNode[leaf]]) != vfc::Classification::Outside;
            exact += in;
            if (in && !visible.contains(leaf)) {
                std::fprintf(stderr, "vfc_consumer: %s culled visible leaf %u\n", spec, leaf);
                return 1;
            }
        }
        if (exact == 0 || exact == h.leafCount()) {
            std::fprintf(stderr, "vfc_consumer: the frustum should see some leaves, not %u\n", exact);
            return 1;
        }
        std::printf("%s: %llu of %u leaves visible (%u exactly), %llu nodes visited\n", spec,
                    static_cast<unsigned long long>(visible.leafCount()), h.leafCount(), exact,
                    static_cast<unsigned long long>(stats.nodesVisited));
    }
    return 0;
}
