#include "scene/gltf/bvh_builder.h"

#include "scene/gltf/in_parallel.h"

#include "scene/huge_pages.h"
#include "vfc/scene/hierarchy_builder.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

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

// Ranges up to this size get the exact sweep over centroid-sorted items; larger ones are binned.
// A range gets its three sorted orders once, when it first is this small, and passes them down
// by stable partition: sorting at every node made the sweep O(n log^2 n), most of a 2-million-
// node import.
constexpr size_t kExactSweepMax = 2048;
constexpr int kBins = 32;

double splitCost(const Aabb& left, size_t nLeft, const Aabb& right, size_t nRight) {
    // Flat boxes have zero area, so a tiny term in the count keeps splits balanced then.
    const double balance = 1e-6 * std::fabs(double(nLeft) - double(nRight));
    return halfArea(left) * double(nLeft) + halfArea(right) * double(nRight) + balance;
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

// The order of the exact sweep: by centroid along the axis, ties by item index (a total order,
// so a subset's sorted order is the same whether sorted on its own or taken from its parent's).
struct CentroidOrder {
    std::span<const glm::vec3> centers;
    int axis;
    bool operator()(uint32_t a, uint32_t b) const {
        const float ca = centers[a][axis], cb = centers[b][axis];
        return ca < cb || (ca == cb && a < b);
    }
};

// What one thread of the build reuses from node to node. An exactly swept range's three sorted
// orders live here too: the build finishes such a range's whole subtree before it takes up any
// other range, so one block of them per thread is enough.
struct SplitScratch {
    size_t blockBegin = 0;                       // the range whose orders byAxis holds starts here
    std::array<std::vector<uint32_t>, 3> byAxis;  // its items sorted along each axis
    std::vector<uint32_t> partitioned;           // one order's partition
    std::vector<Aabb> rightBox;         // the sweep's boxes right of each boundary
    std::vector<BoundingVolumes> parts;  // a shared leaf's items
};

// The top-down build over one item set. `ids` holds each node's items as a range [begin, end);
// inside an exactly swept range, the thread's SplitScratch::byAxis[a] holds the same items sorted
// along axis a. Disjoint ranges may be split on different threads, each with its own scratch.
class ItemBvhBuild {
public:
    explicit ItemBvhBuild(std::vector<BvhItem>& items) : items_(items) {
        const size_t n = items.size();
        ids_.reserve(n), centers_.reserve(n);
        adviseHugePages(ids_), adviseHugePages(centers_);
        for (size_t i = 0; i < n; ++i) {
            ids_.push_back(static_cast<uint32_t>(i));
            centers_.push_back(items[i].aabb.center());
        }
        goesLeft_.resize(n);
    }

    [[nodiscard]] std::span<uint32_t> range(size_t begin, size_t end) { return std::span(ids_).subspan(begin, end - begin); }

    // Sorts the range's three orders unless an ancestor's split already left them sorted.
    void sortOnce(size_t begin, size_t end, bool& sorted, SplitScratch& scratch) const {
        if (sorted || end - begin > kExactSweepMax) return;
        scratch.blockBegin = begin;
        for (int axis = 0; axis < 3; ++axis) {
            std::vector<uint32_t>& order = scratch.byAxis[axis];
            order.assign(ids_.begin() + begin, ids_.begin() + end);
            std::sort(order.begin(), order.end(), CentroidOrder{centers_, axis});
        }
        sorted = true;
    }

    // The best SAH split of a sorted range over every boundary between its items, on all three
    // axes; cost = area(L) * n(L) + area(R) * n(R).
    [[nodiscard]] Split exactSplit(size_t begin, size_t end, SplitScratch& scratch) const {
        Split best;
        const size_t n = end - begin;
        std::vector<Aabb>& rightBox = scratch.rightBox;
        rightBox.resize(n);
        for (int axis = 0; axis < 3; ++axis) {
            const uint32_t* sorted = scratch.byAxis[axis].data() + (begin - scratch.blockBegin);
            Aabb box;
            for (size_t i = n; i-- > 1;) {
                box.expand(items_[sorted[i]].aabb);
                rightBox[i] = box;
            }
            box = Aabb{};
            for (size_t i = 1; i < n; ++i) {
                box.expand(items_[sorted[i - 1]].aabb);
                const double cost = splitCost(box, i, rightBox[i], n - i);
                if (cost < best.cost) best = Split{axis, i, cost};
            }
        }
        return best;
    }

    // Orders the range so that the split's left child is its first part (and, when sorted, keeps
    // each child's three orders sorted); returns that part's size.
    size_t applySplit(size_t begin, size_t end, bool sorted, SplitScratch& scratch) {
        const auto ids = range(begin, end);
        if (sorted) {
            const Split split = exactSplit(begin, end, scratch);
            size_t left = ids.size() / 2;  // no finite cost: halve, so the build ends
            if (split.axis >= 0) {
                const auto& order = scratch.byAxis[split.axis];
                std::copy_n(order.begin() + (begin - scratch.blockBegin), ids.size(), ids.begin());
                left = split.left;
            }
            for (size_t i = 0; i < ids.size(); ++i) goesLeft_[ids[i]] = i < left;
            std::vector<uint32_t>& partitioned = scratch.partitioned;
            const size_t from = begin - scratch.blockBegin, to = end - scratch.blockBegin;
            for (auto& order : scratch.byAxis) {
                partitioned.clear();
                for (size_t i = from; i < to; ++i)
                    if (goesLeft_[order[i]]) partitioned.push_back(order[i]);
                for (size_t i = from; i < to; ++i)
                    if (!goesLeft_[order[i]]) partitioned.push_back(order[i]);
                std::copy(partitioned.begin(), partitioned.end(), order.begin() + from);
            }
            return left;
        }
        Aabb bounds;
        const Split split = binnedSplit(items_, centers_, ids, bounds);
        if (split.axis < 0) return ids.size() / 2;  // every centroid in one point: halve
        const double lo = bounds.min[split.axis], scale = double(kBins) / (double(bounds.max[split.axis]) - lo);
        const auto middle = std::stable_partition(ids.begin(), ids.end(), [&](uint32_t id) {
            return binOf(centers_[id][split.axis], lo, scale) < static_cast<int>(split.left);
        });
        return static_cast<size_t>(middle - ids.begin());
    }

    // Whether a sorted range of small items is cheaper as one leaf than split (bvh_builder.h): in
    // half-area units a leaf costs area * n, a split its SAH cost plus the two child tests.
    [[nodiscard]] bool staysOneLeaf(size_t begin, size_t end, SplitScratch& scratch) const {
        if (end - begin > kMaxLeafItems) return false;
        Aabb box;
        uint64_t triangles = 0;  // (four items of 2^30 triangles must not wrap to a few)
        for (size_t i = begin; i < end; ++i) {
            const uint32_t id = ids_[i];
            box.expand(items_[id].aabb);
            triangles += items_[id].triangles;
        }
        if (triangles > kMaxLeafTriangles) return false;
        const double area = halfArea(box);
        return area * double(end - begin) <= exactSplit(begin, end, scratch).cost + 2.0 * area;
    }

private:
    std::vector<BvhItem>& items_;
    std::vector<uint32_t> ids_;
    std::vector<glm::vec3> centers_;
    std::vector<uint8_t> goesLeft_;  // by item, for the split being applied
};

// One subtree of the item BVH: its nodes depth-first and the items its leaves draw.
struct Subtree {
    DepthFirstHierarchyBuilder nodes;
    std::vector<uint32_t> leafDrawBegin{0}, leafDrawItems;
};

// Builds the items of [begin, end) as a subtree under `parent` (kNoParent: the subtree's root).
void buildRange(ItemBvhBuild& build, const std::vector<BvhItem>& items, size_t begin, size_t end, int32_t parent,
                bool sorted, Subtree& out) {
    SplitScratch scratch;
    struct Task {
        size_t begin, end;
        int32_t parent;
        bool sorted;  // the range's three orders are sorted (see ItemBvhBuild)
    };
    std::vector<Task> stack{{begin, end, parent, sorted}};
    while (!stack.empty()) {
        Task t = stack.back();
        stack.pop_back();
        const auto range = build.range(t.begin, t.end);
        if (range.size() == 1) {
            const BvhItem& it = items[range[0]];
            out.nodes.addLeafVolumes(t.parent, it.aabb, it.obb, it.sphere, it.triangles, it.payload);
            out.leafDrawItems.push_back(it.payload);
            out.leafDrawBegin.push_back(static_cast<uint32_t>(out.leafDrawItems.size()));
            continue;
        }
        build.sortOnce(t.begin, t.end, t.sorted, scratch);
        if (t.sorted && build.staysOneLeaf(t.begin, t.end, scratch)) {
            scratch.parts.clear();
            uint32_t triangles = 0;
            for (const uint32_t id : range) {
                scratch.parts.push_back({items[id].aabb, items[id].obb, items[id].sphere});
                triangles += items[id].triangles;
                out.leafDrawItems.push_back(items[id].payload);
            }
            const BoundingVolumes v = enclose(scratch.parts);
            out.nodes.addLeafVolumes(t.parent, v.aabb, v.obb, v.sphere, triangles, items[range[0]].payload);
            out.leafDrawBegin.push_back(static_cast<uint32_t>(out.leafDrawItems.size()));
            continue;
        }
        const size_t left = build.applySplit(t.begin, t.end, t.sorted, scratch);
        const int32_t group = out.nodes.addGroup(t.parent, kInner);
        // Right pushed first so the left child is laid out first.
        stack.push_back({t.begin + left, t.end, group, t.sorted});
        stack.push_back({t.begin, t.begin + left, group, t.sorted});
    }
}

}  // namespace

SceneHierarchy buildItemBvh(std::vector<BvhItem> items, const ItemBvhOptions& options) {
    SceneHierarchy out;
    Subtree tree;
    if (items.empty()) {
        tree.nodes.addGroup(DepthFirstHierarchyBuilder::kNoParent, kInner);
        out.bvh = tree.nodes.build();
        out.leafDrawBegin = {0, 0};
        return out;
    }
    // The top-down split visits nodes depth-first (left subtree first), so they are written in
    // their final positions as they are made.
    tree.nodes.reserve(2 * items.size() - 1);  // at most: a binary tree with one item per leaf
    tree.leafDrawItems.reserve(items.size());
    adviseHugePages(tree.leafDrawItems);
    Subtree right;      // built on a second thread, appended to `tree` below
    int32_t root = -1;  // the node `right` goes under
    {
        ItemBvhBuild build(items);
        const size_t n = items.size();
        if (n < std::max(options.parallelMin, kMaxLeafItems + 1)) {  // (a small root may stay one leaf)
            buildRange(build, items, 0, n, DepthFirstHierarchyBuilder::kNoParent, false, tree);
        } else {
            // The root's two subtrees are independent: the right one is built on a second thread
            // into its own arrays and appended after the left one, the same tree as on one thread.
            // Each sorts its own ranges (the orders of a small root stay in this scratch; sorted
            // again, a subset comes out in the same order).
            SplitScratch scratch;
            bool sorted = false;
            build.sortOnce(0, n, sorted, scratch);
            const size_t left = build.applySplit(0, n, sorted, scratch);
            root = tree.nodes.addGroup(DepthFirstHierarchyBuilder::kNoParent, kInner);
            right.nodes.reserve(2 * (n - left) - 1);
            inParallel([&] { buildRange(build, items, left, n, DepthFirstHierarchyBuilder::kNoParent, false, right); },
                       [&] { buildRange(build, items, 0, left, root, false, tree); });
        }
    }  // the build's arrays and the items go before the right subtree is copied over
    std::vector<BvhItem>().swap(items);
    if (root >= 0) {
        tree.nodes.appendSubtree(root, std::move(right.nodes));
        const auto base = static_cast<uint32_t>(tree.leafDrawItems.size());
        tree.leafDrawItems.insert(tree.leafDrawItems.end(), right.leafDrawItems.begin(), right.leafDrawItems.end());
        for (size_t l = 1; l < right.leafDrawBegin.size(); ++l) tree.leafDrawBegin.push_back(base + right.leafDrawBegin[l]);
        right = Subtree{};
    }
    out.bvh = tree.nodes.build();
    out.leafDrawBegin = std::move(tree.leafDrawBegin);
    out.leafDrawItems = std::move(tree.leafDrawItems);
    return out;
}

}  // namespace vfc
