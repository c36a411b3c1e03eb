#include "occlusion/occluder_selection.h"

#include <algorithm>
#include <vector>

#include "occlusion/screen_box.h"

namespace vfc {

VisibleSet largestOnScreen(const CullHierarchy& h, const VisibleSet& candidates, const glm::dmat4& viewProjection,
                           int width, int height, size_t count) {
    struct Scored {
        uint64_t area;
        uint32_t leaf;
    };
    std::vector<Scored> scored;
    for (const LeafRange& r : candidates.ranges())
        for (uint32_t leaf = r.begin; leaf < r.end; ++leaf) {
            const ScreenBox s = projectBox(h.aabb[h.leafNode[leaf]], viewProjection, width, height);
            if (!s.bounded) continue;  // through the near plane: its real footprint is unknown
            scored.push_back({uint64_t(s.x1 - s.x0 + 1) * uint64_t(s.y1 - s.y0 + 1), leaf});
        }
    const auto larger = [](const Scored& a, const Scored& b) {
        return a.area != b.area ? a.area > b.area : a.leaf < b.leaf;
    };
    if (scored.size() > count) {
        std::nth_element(scored.begin(), scored.begin() + static_cast<std::ptrdiff_t>(count), scored.end(), larger);
        scored.resize(count);
    }
    std::sort(scored.begin(), scored.end(), [](const Scored& a, const Scored& b) { return a.leaf < b.leaf; });
    VisibleSet out;
    for (const Scored& s : scored) out.addLeaf(s.leaf);
    return out;
}

}  // namespace vfc
