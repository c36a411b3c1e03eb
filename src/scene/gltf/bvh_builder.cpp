#include "scene/gltf/bvh_builder.h"

#include "vfc/scene/hierarchy_builder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace vfc {
namespace {

constexpr uint32_t kInner = std::numeric_limits<uint32_t>::max();

float halfArea(const Aabb& b) {
    if (b.empty()) return 0.0f;
    const glm::vec3 d = b.max - b.min;
    return d.x * d.y + d.y * d.z + d.z * d.x;
}

struct Split {
    int axis = -1;
    size_t left = 0;  // items in the left child
    float cost = std::numeric_limits<float>::infinity();
};

// The best SAH split of `ids` (sorted copies per axis); cost = area(L) * n(L) + area(R) * n(R).
// Flat boxes have zero area, so a tiny term in the count keeps splits balanced then.
Split bestSplit(std::span<const BvhItem> items, std::span<const uint32_t> ids, std::vector<uint32_t>& sorted) {
    Split best;
    const size_t n = ids.size();
    std::vector<float> rightArea(n);
    for (int axis = 0; axis < 3; ++axis) {
        sorted.assign(ids.begin(), ids.end());
        std::sort(sorted.begin(), sorted.end(), [&](uint32_t a, uint32_t b) {
            const float ca = items[a].aabb.center()[axis], cb = items[b].aabb.center()[axis];
            return ca < cb || (ca == cb && a < b);
        });
        Aabb box;
        for (size_t i = n; i-- > 1;) {
            box.expand(items[sorted[i]].aabb);
            rightArea[i] = halfArea(box);
        }
        box = Aabb{};
        for (size_t i = 1; i < n; ++i) {
            box.expand(items[sorted[i - 1]].aabb);
            const float balance = 1e-6f * std::fabs(float(i) - float(n - i));
            const float cost = halfArea(box) * float(i) + rightArea[i] * float(n - i) + balance;
            if (cost < best.cost) best = Split{axis, i, cost};
        }
    }
    return best;
}

}  // namespace

CullHierarchy buildItemBvh(std::span<const BvhItem> items) {
    HierarchyBuilder builder;
    if (items.empty()) {
        builder.addGroup(HierarchyBuilder::kNoParent, kInner);
        return builder.build();
    }
    std::vector<uint32_t> ids(items.size());
    std::iota(ids.begin(), ids.end(), 0u);
    std::vector<uint32_t> sorted;
    struct Task {
        size_t begin, end;
        int32_t parent;
    };
    std::vector<Task> stack{{0, ids.size(), HierarchyBuilder::kNoParent}};
    while (!stack.empty()) {
        const Task t = stack.back();
        stack.pop_back();
        if (t.end - t.begin == 1) {
            const BvhItem& it = items[ids[t.begin]];
            builder.addLeafVolumes(t.parent, it.aabb, it.obb, it.sphere, it.triangles, it.payload);
            continue;
        }
        const auto range = std::span<uint32_t>(ids).subspan(t.begin, t.end - t.begin);
        const Split split = bestSplit(items, range, sorted);
        // Reorder this range by the winning axis (the last sort was along z).
        std::sort(range.begin(), range.end(), [&](uint32_t a, uint32_t b) {
            const float ca = items[a].aabb.center()[split.axis], cb = items[b].aabb.center()[split.axis];
            return ca < cb || (ca == cb && a < b);
        });
        const int32_t group = builder.addGroup(t.parent, kInner);
        // Right pushed first so the left child is laid out first.
        stack.push_back({t.begin + split.left, t.end, group});
        stack.push_back({t.begin, t.begin + split.left, group});
    }
    return builder.build();
}

}  // namespace vfc
