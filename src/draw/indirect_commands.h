#pragma once
// The visible set as indirect draw commands (docs/drawing.md): what the batched submission writes
// into its command buffer each frame. GL-free, so the rules that keep frames pixel-identical to the
// per-leaf path are tested without a context:
// - the draw items come out in exactly forEachLeafDrawItem's order (ascending leaf, then the leaf's
//   own item order), so depth ties resolve as they do when every item is its own draw call;
// - consecutive items drawing the same mesh become one instanced command (instances are drawn in
//   order, so this keeps the order too); items that share a mesh but are not neighbours stay apart;
// - a batch (one multi-draw call) ends only where the bound texture must change (an untextured
//   item joins whichever batch it falls in) or where a chunk of the stream buffer is full.

#include <cstdint>
#include <span>
#include <vector>

#include "vfc/scene/scene.h"
#include "vfc/scene/visible_set.h"

namespace vfc {

// GL's DrawElementsIndirectCommand, field for field as GL reads it from the buffer. baseInstance
// indexes the per-instance draw-item array, whose entries the vertex shader turns into a transform
// and a material.
struct IndirectCommand {
    uint32_t count;          // indices
    uint32_t instanceCount;  // consecutive draw items sharing this mesh
    uint32_t firstIndex;
    int32_t baseVertex;
    uint32_t baseInstance;  // first entry of this command's draw items in the instance array
};
static_assert(sizeof(IndirectCommand) == 20, "GL reads five tightly packed 32-bit words per command");

// Commands [firstCommand, firstCommand + commandCount) drawn by one multi-draw call with `texture`
// bound (a scene texture index; -1 when none of the batch's items samples one).
struct CommandBatch {
    uint32_t firstCommand = 0, commandCount = 0;
    int32_t texture = -1;
    friend bool operator==(const CommandBatch&, const CommandBatch&) = default;
};

struct CommandListTotals {
    uint32_t commands = 0;   // written to the command array
    uint32_t instances = 0;  // written to the instance array: the draw items drawn
    uint64_t triangles = 0;
};

// The draw items of `ranges` (leaves of `h`): an upper bound on the commands and the exact number
// of instance entries a list built from them can take. Counts items with no indices too.
[[nodiscard]] uint64_t drawItemCount(const SceneHierarchy& h, std::span<const LeafRange> ranges);

// Builds the command list of the draw items of `ranges` (leaves of `h`) in chunks: each next() call
// fills caller-provided arrays (mapped buffer memory) with as many items as they hold, carrying on
// where the previous call stopped. A chunk never ends inside a command, so chunks drawn one after
// another draw exactly the items, in order, that one long list would. With splitByTexture false,
// each chunk is one batch (a depth-only pass samples nothing).
class CommandListBuilder {
public:
    // Keeps references: `scene`, `h` and the memory `ranges` views must outlive the builder.
    CommandListBuilder(const Scene& scene, const SceneHierarchy& h, std::span<const LeafRange> ranges,
                       bool splitByTexture);
    [[nodiscard]] bool done() const { return range_ == ranges_.size(); }
    // Writes at most min(commands.size(), instanceItems.size()) items (both non-empty) and their
    // batches (`batches` is cleared first; baseInstance and firstCommand count from this chunk's
    // start).
    CommandListTotals next(std::span<IndirectCommand> commands, std::span<uint32_t> instanceItems,
                           std::vector<CommandBatch>& batches);

private:
    void advance();  // to the next draw item, across leaves and ranges
    // From a position that may be past its leaf's items (or its range's leaves), or on an item
    // without indices, to the next item that draws something, or to done().
    void settle();
    const Scene& scene_;
    const SceneHierarchy& h_;
    std::span<const LeafRange> ranges_;
    bool splitByTexture_;
    size_t range_ = 0;  // position: ranges_[range_], its leaf leaf_, that leaf's draw-item slot k_
    uint32_t leaf_ = 0, k_ = 0;
};

}  // namespace vfc
