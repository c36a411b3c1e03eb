#include "cull/wide_tree.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vfc {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// A slot under construction: an original node, or a virtual run of consecutive siblings
// (`members`, in order) under the union of their boxes.
struct BuildSlot {
    uint32_t node = kVirtualSlot;
    std::vector<uint32_t> members;  // virtual slots only
};

std::vector<uint32_t> childrenOf(const CullHierarchy& h, uint32_t n) {
    std::vector<uint32_t> out;
    for (uint32_t c = n + 1; c < h.subtreeEnd[n]; c = h.subtreeEnd[c]) out.push_back(c);
    return out;
}

// Runs of at most W consecutive items become the W slots of an over-wide list; a run of one is
// the item itself.
template <int W>
std::vector<BuildSlot> groupIntoSlots(const std::vector<uint32_t>& items) {
    std::vector<BuildSlot> slots;
    const size_t n = items.size();
    for (size_t g = 0; g < W; ++g) {
        const size_t begin = n * g / W, end = n * (g + 1) / W;
        if (end - begin == 1) slots.push_back({items[begin], {}});
        else if (end > begin) slots.push_back({kVirtualSlot, {items.begin() + begin, items.begin() + end}});
    }
    return slots;
}

// Replaces internal slots by their children in place while they fit, the slot with the most
// leaves first (it is the likeliest to be recursed into anyway).
template <int W>
void collapse(const CullHierarchy& h, std::vector<BuildSlot>& slots) {
    for (;;) {
        size_t best = slots.size();
        uint32_t bestLeaves = 0;
        for (size_t s = 0; s < slots.size(); ++s) {
            const uint32_t n = slots[s].node;
            if (n == kVirtualSlot || h.isLeaf(n)) continue;
            uint32_t children = 0;
            for (uint32_t c = n + 1; c < h.subtreeEnd[n]; c = h.subtreeEnd[c]) ++children;
            const uint32_t leaves = h.leafEnd[n] - h.leafBegin[n];
            if (slots.size() - 1 + children <= W && leaves > bestLeaves) best = s, bestLeaves = leaves;
        }
        if (best == slots.size()) return;
        const std::vector<uint32_t> children = childrenOf(h, slots[best].node);
        slots.erase(slots.begin() + static_cast<std::ptrdiff_t>(best));
        std::vector<BuildSlot> inserted;
        for (uint32_t c : children) inserted.push_back({c, {}});
        slots.insert(slots.begin() + static_cast<std::ptrdiff_t>(best), inserted.begin(), inserted.end());
    }
}

Aabb slotBox(const CullHierarchy& h, const BuildSlot& s, bool& usable) {
    usable = true;
    auto take = [&](uint32_t n, Aabb& acc) {
        const Aabb& b = h.aabb[n];
        if (b.empty() || !isFinite(b)) usable = false;
        else acc.expand(b);
    };
    Aabb box;
    if (s.node != kVirtualSlot) take(s.node, box);
    else
        for (uint32_t m : s.members) take(m, box);
    return box;
}

}  // namespace

template <int W>
void WideTree<W>::build(const CullHierarchy& h) {
    nodes.clear();
    maxStackDepth = 0;
    if (h.nodeCount() == 0) return;
    // Work list of (wide node to fill, the items it covers); depth-first so that a subtree's wide
    // nodes lie close together in memory.
    struct Work {
        uint32_t wide;
        std::vector<uint32_t> items;
        uint32_t depth;
    };
    std::vector<Work> work;
    nodes.emplace_back();
    work.push_back({0, {0}, 1});
    uint32_t maxDepth = 0;
    while (!work.empty()) {
        Work w = std::move(work.back());
        work.pop_back();
        maxDepth = std::max(maxDepth, w.depth);
        std::vector<BuildSlot> slots;
        if (w.items.size() > W) {
            slots = groupIntoSlots<W>(w.items);
        } else {
            for (uint32_t n : w.items) slots.push_back({n, {}});
            collapse<W>(h, slots);
        }
        WideNode<W> node{};
        node.count = static_cast<uint32_t>(slots.size());
        for (int j = 0; j < W; ++j) {
            for (auto& axis : node.bound) axis[j] = kNaN;
            node.child[j] = kNoWideChild;
            node.node[j] = kVirtualSlot;
            node.leafBegin[j] = node.leafEnd[j] = 0;
        }
        std::vector<Work> below;
        for (size_t j = 0; j < slots.size(); ++j) {
            const BuildSlot& s = slots[j];
            bool usable = false;
            const Aabb box = slotBox(h, s, usable);
            if (usable) {
                for (int a = 0; a < 3; ++a) node.bound[a][j] = box.min[a], node.bound[3 + a][j] = box.max[a];
            }
            const uint32_t first = s.node != kVirtualSlot ? s.node : s.members.front();
            const uint32_t last = s.node != kVirtualSlot ? s.node : s.members.back();
            node.node[j] = s.node;
            node.leafBegin[j] = h.leafBegin[first];
            node.leafEnd[j] = h.leafEnd[last];
            if (s.node != kVirtualSlot && h.isLeaf(s.node)) continue;
            node.child[j] = static_cast<uint32_t>(nodes.size() + below.size());
            node.internalLanes |= 1u << j;
            below.push_back({node.child[j], s.node != kVirtualSlot ? childrenOf(h, s.node) : s.members, w.depth + 1});
        }
        nodes[w.wide] = node;
        nodes.resize(nodes.size() + below.size());
        // Reversed, so that the first slot's subtree is built (and laid out) first.
        for (auto it = below.rbegin(); it != below.rend(); ++it) work.push_back(std::move(*it));
    }
    // A visit pushes at most W entries, and the stack holds at most W - 1 per level above.
    maxStackDepth = maxDepth * W + 1;
}

template struct WideTree<4>;
template struct WideTree<8>;

}  // namespace vfc
