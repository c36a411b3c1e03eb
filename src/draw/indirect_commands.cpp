#include "draw/indirect_commands.h"

#include <algorithm>

namespace vfc {

uint64_t drawItemCount(const SceneHierarchy& h, std::span<const LeafRange> ranges) {
    uint64_t n = 0;
    for (const LeafRange& r : ranges) n += h.leafDrawBegin[r.end] - h.leafDrawBegin[r.begin];
    return n;
}

CommandListBuilder::CommandListBuilder(const Scene& scene, const SceneHierarchy& h, std::span<const LeafRange> ranges,
                                       bool splitByTexture)
    : scene_(scene), h_(h), ranges_(ranges), splitByTexture_(splitByTexture) {
    if (!ranges_.empty()) {
        leaf_ = ranges_[0].begin;
        k_ = h_.leafDrawBegin[leaf_];
        settle();
    }
}

void CommandListBuilder::settle() {
    while (range_ < ranges_.size()) {
        const LeafRange& r = ranges_[range_];
        if (leaf_ < r.end) {
            if (k_ < h_.leafDrawBegin[leaf_ + 1]) {
                if (scene_.drawItems[h_.leafDrawItems[k_]].indexCount != 0) return;
                ++k_;  // an item without indices draws nothing: not even an empty chunk
                continue;
            }
            if (++leaf_ < r.end) k_ = h_.leafDrawBegin[leaf_];
            continue;
        }
        if (++range_ < ranges_.size()) {
            leaf_ = ranges_[range_].begin;
            k_ = h_.leafDrawBegin[leaf_];  // leafDrawBegin has leafCount + 1 entries: an empty range is safe
        }
    }
}

void CommandListBuilder::advance() {
    ++k_;
    settle();
}

CommandListTotals CommandListBuilder::next(std::span<IndirectCommand> commands, std::span<uint32_t> instanceItems,
                                           std::vector<CommandBatch>& batches) {
    batches.clear();
    CommandListTotals t;
    const size_t capacity = std::min(commands.size(), instanceItems.size());
    CommandBatch batch;
    IndirectCommand* last = nullptr;  // the batch's latest command, which a same-mesh item extends
    for (; !done() && t.instances < capacity; advance()) {
        const uint32_t item = h_.leafDrawItems[k_];
        const DrawItem& d = scene_.drawItems[item];
        const int32_t texture = splitByTexture_ ? scene_.materials[d.material].texture : -1;
        if (texture >= 0 && batch.texture >= 0 && texture != batch.texture) {
            batches.push_back(batch);
            batch = CommandBatch{t.commands, 0, -1};
            last = nullptr;
        }
        if (texture >= 0) batch.texture = texture;
        instanceItems[t.instances] = item;
        if (last && last->firstIndex == d.firstIndex && last->count == d.indexCount &&
            last->baseVertex == static_cast<int32_t>(d.baseVertex)) {
            ++last->instanceCount;
        } else {
            last = &commands[t.commands++];
            *last = IndirectCommand{d.indexCount, 1, d.firstIndex, static_cast<int32_t>(d.baseVertex), t.instances};
            ++batch.commandCount;
        }
        ++t.instances;
        t.triangles += d.indexCount / 3;
    }
    if (batch.commandCount != 0) batches.push_back(batch);
    return t;
}

}  // namespace vfc
