#include "gl/indirect_submitter.h"

#include <algorithm>

#include "gl/gl_loader.h"

namespace vfc {

IndirectSubmitter::IndirectSubmitter() : commands_(GL_COPY_WRITE_BUFFER), instances_(GL_COPY_READ_BUFFER) {}

void IndirectSubmitter::draw(const Scene& scene, const SceneGpu& gpu, const SceneHierarchy& h,
                             std::span<const LeafRange> ranges, const std::function<void(int32_t)>& bindTexture,
                             DrawCounters& counters) {
    CommandListBuilder builder(scene, h, ranges, static_cast<bool>(bindTexture));
    const uint64_t items = drawItemCount(h, ranges);
    while (!builder.done()) {
        const auto chunk = static_cast<size_t>(std::min<uint64_t>(items, kChunkItems));
        size_t commandOffset = 0, instanceOffset = 0;
        auto* commands = static_cast<IndirectCommand*>(commands_.map(chunk * sizeof(IndirectCommand), commandOffset));
        auto* instances = static_cast<uint32_t*>(instances_.map(chunk * sizeof(uint32_t), instanceOffset));
        if (!commands || !instances) {
            // Out of memory: the rest is not drawn, and the frame shows it (the GL error stays set).
            if (commands) commands_.unmap();
            if (instances) instances_.unmap();
            break;
        }
        const CommandListTotals totals = builder.next({commands, chunk}, {instances, chunk}, batches_);
        commands_.unmap();
        instances_.unmap();

        gpu.bindIndirect(instances_.buffer(), instanceOffset);
        glBindBuffer(GL_DRAW_INDIRECT_BUFFER, commands_.buffer());
        for (const CommandBatch& b : batches_) {
            if (bindTexture) bindTexture(b.texture);
            const size_t offset = commandOffset + size_t{b.firstCommand} * sizeof(IndirectCommand);
            glMultiDrawElementsIndirect(GL_TRIANGLES, GL_UNSIGNED_INT, reinterpret_cast<const void*>(offset),
                                        static_cast<GLsizei>(b.commandCount), 0);
        }
        counters.drawCalls += batches_.size();
        counters.commands += totals.commands;
        counters.triangles += totals.triangles;
    }
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, 0);
}

}  // namespace vfc
