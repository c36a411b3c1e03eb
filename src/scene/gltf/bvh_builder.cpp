#include "scene/gltf/bvh_builder.h"

#include "vfc/scene/hierarchy_builder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace vfc {
namespace {

constexpr uint32_t kInner = std::numeric_limits<uint32_t>::max();

// In double: float coordinates up to 3.4e38 give products a float cannot hold, and a split whose
// cost is infinite on both sides could never be chosen (a fuzzed file built such boxes).
double halfArea(const Aabb& b) {
    if (b.empty()) return 0.0;
    const glm::dvec3 d = glm::dvec3(b.max) - glm::dvec3(b.min);
    return d.x * d.y + d.y * d.z + d.z * d.x;
}

struct Split {
    int axis = -1;
    size_t left = 0;  // items in the left child
    double cost = std::numeric_limits<double>::infinity();
};

// Ranges up to this size get the exact sweep; larger ones are binned. The exact sweep sorts
// the range three times per node, O(n log^2 n) over the tree: a flat file of 2 million nodes
// spent most of its import there.
constexpr size_t kExactSweepMax = 2048;
constexpr int kBins = 32;

double splitCost(const Aabb& left, size_t nLeft, const Aabb& right, size_t nRight) {
    // Flat boxes have zero area, so a tiny term in the count keeps splits balanced then.
    const double balance = 1e-6 * std::fabs(double(nLeft) - double(nRight));
    return halfArea(left) * double(nLeft) + halfArea(right) * double(nRight) + balance;
}

// The best SAH split of `ids` over every boundary between centroid-sorted items, on all three
// axes (sorted copies); cost = area(L) * n(L) + area(R) * n(R).
Split exactSplit(std::span<const BvhItem> items, std::span<const glm::vec3> centers, std::span<const uint32_t> ids,
                 std::vector<uint32_t>& sorted) {
    Split best;
    const size_t n = ids.size();
    std::vector<Aabb> rightBox(n);
    for (int axis = 0; axis < 3; ++axis) {
        sorted.assign(ids.begin(), ids.end());
        std::sort(sorted.begin(), sorted.end(), [&](uint32_t a, uint32_t b) {
            const float ca = centers[a][axis], cb = centers[b][axis];
            return ca < cb || (ca == cb && a < b);
        });
        Aabb box;
        for (size_t i = n; i-- > 1;) {
            box.expand(items[sorted[i]].aabb);
            rightBox[i] = box;
        }
        box = Aabb{};
        for (size_t i = 1; i < n; ++i) {
            box.expand(items[sorted[i - 1]].aabb);
            const double cost = splitCost(box, i, rightBox[i], n - i);
            if (cost < best.cost) best = Split{axis, i, cost};
        }
    }
    return best;
}

// Which of kBins equal slabs of [lo, lo + extent] along `axis` a centroid falls in.
// In double, and total: a centroid at infinity (float overflow of a huge box) lands in an end bin.
int binOf(float c, double lo, double scale) {
    const double t = (double(c) - lo) * scale;
    if (!(t >= 0.0)) return 0;
    return t >= double(kBins - 1) ? kBins - 1 : static_cast<int>(t);
}

// The best SAH split of `ids` between kBins equal slabs of the centroids' extent, per axis
// (Wald's binning): linear in the range. `left` is the number of items in the bins below the
// boundary; the caller partitions by bin. No axis with an extent (all centroids equal): none.
Split binnedSplit(std::span<const BvhItem> items, std::span<const glm::vec3> centers, std::span<const uint32_t> ids,
                  Aabb& centroidBounds) {
    centroidBounds = Aabb{};
    for (const uint32_t id : ids) centroidBounds.expand(centers[id]);
    Split best;
    for (int axis = 0; axis < 3; ++axis) {
        const double lo = centroidBounds.min[axis], extent = double(centroidBounds.max[axis]) - lo;
        if (!(extent > 0.0) || !std::isfinite(extent)) continue;
        const double scale = double(kBins) / extent;
        Aabb binBox[kBins];
        size_t binCount[kBins] = {};
        for (const uint32_t id : ids) {
            const int b = binOf(centers[id][axis], lo, scale);
            binBox[b].expand(items[id].aabb);
            ++binCount[b];
        }
        Aabb rightBox[kBins];
        size_t rightCount[kBins] = {};
        Aabb box;
        size_t count = 0;
        for (int b = kBins; b-- > 1;) {
            box.expand(binBox[b]);
            count += binCount[b];
            rightBox[b] = box;
            rightCount[b] = count;
        }
        box = Aabb{};
        count = 0;
        for (int b = 1; b < kBins; ++b) {  // boundary below bin b
            box.expand(binBox[b - 1]);
            count += binCount[b - 1];
            if (count == 0 || rightCount[b] == 0) continue;
            const double cost = splitCost(box, count, rightBox[b], rightCount[b]);
            if (cost < best.cost) best = Split{axis, static_cast<size_t>(b), cost};  // left: a bin, for now
        }
    }
    return best;
}

// Orders `range` so that the split's left child is its first part; returns that part's size.
size_t applySplit(std::span<const BvhItem> items, std::span<const glm::vec3> centers, std::span<uint32_t> range,
                  std::vector<uint32_t>& sorted) {
    if (range.size() <= kExactSweepMax) {
        const Split split = exactSplit(items, centers, range, sorted);
        if (split.axis < 0) return range.size() / 2;  // no finite cost: halve, so the build ends
        std::sort(range.begin(), range.end(), [&](uint32_t a, uint32_t b) {
            const float ca = centers[a][split.axis], cb = centers[b][split.axis];
            return ca < cb || (ca == cb && a < b);
        });
        return split.left;
    }
    Aabb bounds;
    const Split split = binnedSplit(items, centers, range, bounds);
    if (split.axis < 0) return range.size() / 2;  // every centroid in one point: halve
    const double lo = bounds.min[split.axis], scale = double(kBins) / (double(bounds.max[split.axis]) - lo);
    const auto middle = std::stable_partition(range.begin(), range.end(), [&](uint32_t id) {
        return binOf(centers[id][split.axis], lo, scale) < static_cast<int>(split.left);
    });
    return static_cast<size_t>(middle - range.begin());
}

}  // namespace

CullHierarchy buildItemBvh(std::span<const BvhItem> items) {
    // The top-down split visits nodes depth-first (left subtree first), so they are written in
    // their final positions as they are made.
    DepthFirstHierarchyBuilder builder;
    if (items.empty()) {
        builder.addGroup(DepthFirstHierarchyBuilder::kNoParent, kInner);
        return builder.build();
    }
    builder.reserve(2 * items.size() - 1);  // a binary tree over the items
    std::vector<uint32_t> ids(items.size());
    std::iota(ids.begin(), ids.end(), 0u);
    std::vector<glm::vec3> centers(items.size());
    for (size_t i = 0; i < items.size(); ++i) centers[i] = items[i].aabb.center();
    std::vector<uint32_t> sorted;
    struct Task {
        size_t begin, end;
        int32_t parent;
    };
    std::vector<Task> stack{{0, ids.size(), DepthFirstHierarchyBuilder::kNoParent}};
    while (!stack.empty()) {
        const Task t = stack.back();
        stack.pop_back();
        if (t.end - t.begin == 1) {
            const BvhItem& it = items[ids[t.begin]];
            builder.addLeafVolumes(t.parent, it.aabb, it.obb, it.sphere, it.triangles, it.payload);
            continue;
        }
        const auto range = std::span<uint32_t>(ids).subspan(t.begin, t.end - t.begin);
        const size_t left = applySplit(items, centers, range, sorted);
        const int32_t group = builder.addGroup(t.parent, kInner);
        // Right pushed first so the left child is laid out first.
        stack.push_back({t.begin + left, t.end, group});
        stack.push_back({t.begin, t.begin + left, group});
    }
    return builder.build();
}

}  // namespace vfc
