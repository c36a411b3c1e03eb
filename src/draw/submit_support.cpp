#include "draw/submit_support.h"

#include "draw/gpu_cull_tables.h"
#include "draw/indirect_commands.h"

#include <algorithm>
#include <limits>

#include "draw/draw_records.h"

namespace vfc {
namespace {

// The storage blocks scene.vert.glsl reads: draw records, transforms, materials.
constexpr int64_t kStorageBlocks = 3;

std::string tooLarge(const char* what, size_t count, size_t recordBytes, int64_t limit) {
    return "the scene's " + std::to_string(count) + " " + what + " need " + std::to_string(count * recordBytes) +
           " bytes of storage buffer; the context allows " + std::to_string(limit);
}

}  // namespace

std::string indirectRefusal(const IndirectSupport& s, const Scene& scene) {
    if (s.glMajor < 4 || (s.glMajor == 4 && s.glMinor < 3))
        return "needs GL 4.3 (multi-draw indirect, storage buffers); the context is GL " + std::to_string(s.glMajor) +
               "." + std::to_string(s.glMinor);
    if (s.vertexStorageBlocks < kStorageBlocks)
        return "needs " + std::to_string(kStorageBlocks) +
               " storage buffers in the vertex shader; the context allows " + std::to_string(s.vertexStorageBlocks);
    // A command's draw count is a GLsizei and its baseInstance a 32-bit index into the draw items.
    if (scene.drawItems.size() > static_cast<size_t>(std::numeric_limits<int32_t>::max()))
        return "the scene's " + std::to_string(scene.drawItems.size()) +
               " draw items exceed the 2^31 - 1 commands one multi-draw call can index";
    const auto limit = static_cast<uint64_t>(s.maxStorageBlockBytes);
    if (scene.transforms.size() * sizeof(TransformRecord) > limit)
        return tooLarge("transforms", scene.transforms.size(), sizeof(TransformRecord), s.maxStorageBlockBytes);
    if (scene.materials.size() * sizeof(MaterialRecord) > limit)
        return tooLarge("materials", scene.materials.size(), sizeof(MaterialRecord), s.maxStorageBlockBytes);
    if (scene.drawItems.size() * sizeof(DrawRecord) > limit)
        return tooLarge("draw items", scene.drawItems.size(), sizeof(DrawRecord), s.maxStorageBlockBytes);
    return {};
}

std::string gpuRefusal(const IndirectSupport& s, const Scene& scene) {
    if (std::string refusal = indirectRefusal(s, scene); !refusal.empty()) return refusal;
    if (s.computeStorageBlocks < kGpuCullComputeBlocks)
        return "needs " + std::to_string(kGpuCullComputeBlocks) +
               " storage buffers in a compute shader; the context allows " + std::to_string(s.computeStorageBlocks);
    const size_t leaves = std::max(scene.authored.bvh.leafCount(), scene.rebuilt.bvh.leafCount());
    const size_t entries = std::max(scene.authored.leafDrawItems.size(), scene.rebuilt.leafDrawItems.size());
    // The per-leaf passes run one thread per leaf (and one for the scan's total) in one dispatch.
    const uint64_t groups = (leaves + kGpuCullGroupSize) / kGpuCullGroupSize;
    if (groups > static_cast<uint64_t>(s.maxComputeGroupsX))
        return "the scene's " + std::to_string(leaves) + " leaves need " + std::to_string(groups) +
               " compute work groups in one dispatch; the context allows " + std::to_string(s.maxComputeGroupsX);
    const auto limit = static_cast<uint64_t>(s.maxStorageBlockBytes);
    if (leaves * sizeof(GpuLeafBox) > limit)
        return tooLarge("leaf boxes", leaves, sizeof(GpuLeafBox), s.maxStorageBlockBytes);
    if (entries * sizeof(IndirectCommand) > limit)
        return tooLarge("indirect commands", entries, sizeof(IndirectCommand), s.maxStorageBlockBytes);
    if (entries * sizeof(GpuCullEntry) > limit)
        return tooLarge("draw entries", entries, sizeof(GpuCullEntry), s.maxStorageBlockBytes);
    return {};
}

std::optional<SubmitMode> resolveSubmitMode(SubmitMode requested, const IndirectSupport& support, const Scene& scene,
                                            std::string& error) {
    if (requested == SubmitMode::PerLeaf) return SubmitMode::PerLeaf;
    if (requested == SubmitMode::Gpu) {
        const std::string refusal = gpuRefusal(support, scene);
        if (refusal.empty()) return SubmitMode::Gpu;
        error = "--submit gpu: " + refusal;
        return std::nullopt;
    }
    const std::string refusal = indirectRefusal(support, scene);
    if (requested == SubmitMode::Auto)
        return refusal.empty() && !support.softwareRenderer ? SubmitMode::Indirect : SubmitMode::PerLeaf;
    if (refusal.empty()) return SubmitMode::Indirect;
    error = "--submit indirect: " + refusal;
    return std::nullopt;
}

}  // namespace vfc
