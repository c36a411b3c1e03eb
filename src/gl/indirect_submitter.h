#pragma once
// The batched submission's GL side (docs/drawing.md): builds the command list of a set of leaf
// ranges straight into mapped stream buffers (draw/indirect_commands.h), a chunk of at most
// kChunkItems draw items at a time, and draws each batch with one glMultiDrawElementsIndirect. The
// bound program must be a VFC_INDIRECT variant. Chunks bound the buffers (about 1.5 MB a chunk)
// whatever the visible set, at one more draw call per 65,536 items.

#include <functional>
#include <span>
#include <vector>

#include "draw/indirect_commands.h"
#include "gl/draw_counters.h"
#include "gl/scene_gpu.h"
#include "gl/stream_buffer.h"

namespace vfc {

class IndirectSubmitter {
public:
    static constexpr uint64_t kChunkItems = uint64_t{1} << 16;
    IndirectSubmitter();

    // Draws the items of `ranges` (leaves of `h`) of `scene`, whose buffers `gpu` holds (uploaded
    // for indirect). With a `bindTexture`, batches split where the texture changes and it is called
    // with each batch's scene texture index (-1: none) before the batch is drawn. Adds the calls,
    // commands and triangles to `counters`.
    void draw(const Scene& scene, const SceneGpu& gpu, const SceneHierarchy& h, std::span<const LeafRange> ranges,
              const std::function<void(int32_t)>& bindTexture, DrawCounters& counters);
    // The stream buffers' current size: room for a few of the largest chunks written so far.
    [[nodiscard]] size_t bufferBytes() const { return commands_.capacityBytes() + instances_.capacityBytes(); }

private:
    StreamBuffer commands_, instances_;
    std::vector<CommandBatch> batches_;
};

}  // namespace vfc
