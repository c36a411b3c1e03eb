#pragma once
// Which submission a renderer runs (docs/drawing.md, "Fallback and limits"): the rule `auto`
// follows and the refusals an explicit `indirect` gets, from what the context reports and what the
// scene needs. GL-free: the context is described, not queried, so every refusal is testable on any
// machine.

#include <cstdint>
#include <optional>
#include <string>

#include "draw/submit_mode.h"
#include "vfc/scene/scene.h"

namespace vfc {

// What the current context offers the indirect and gpu paths (gl/submit_caps.h fills it).
struct IndirectSupport {
    int glMajor = 0, glMinor = 0;
    int64_t vertexStorageBlocks = 0;   // GL_MAX_VERTEX_SHADER_STORAGE_BLOCKS
    int64_t maxStorageBlockBytes = 0;  // GL_MAX_SHADER_STORAGE_BLOCK_SIZE
    int64_t computeStorageBlocks = 0;  // GL_MAX_COMPUTE_SHADER_STORAGE_BLOCKS
    int64_t maxComputeGroupsX = 0;     // GL_MAX_COMPUTE_WORK_GROUP_COUNT[0]
    // llvmpipe and the like (GlInfo::softwareRenderer): they run every indirect command as a draw
    // of its own, so batching saves them nothing, and the storage-buffer reads cost more than the
    // uniforms (docs/drawing.md, "Measured").
    bool softwareRenderer = false;
};

// Empty when `scene` can be drawn by the indirect path in such a context; else one line saying why
// not (the GL version, a missing limit, or a buffer the scene would overflow).
[[nodiscard]] std::string indirectRefusal(const IndirectSupport& support, const Scene& scene);

// Empty when the GPU-driven culling of `--submit gpu` can run `scene` in such a context: the
// indirect path's needs, plus the compute passes' storage blocks, work groups and buffers for the
// larger of the scene's hierarchies (draw/gpu_cull_tables.h); else one line saying why not.
[[nodiscard]] std::string gpuRefusal(const IndirectSupport& support, const Scene& scene);

// `requested`, with auto resolved: indirect on a hardware context where indirectRefusal is empty,
// else per-leaf (auto never takes gpu). An explicit indirect or gpu that is refused gives nullopt
// and `error` = "--submit indirect: <reason>" (or gpu).
[[nodiscard]] std::optional<SubmitMode> resolveSubmitMode(SubmitMode requested, const IndirectSupport& support,
                                                          const Scene& scene, std::string& error);

}  // namespace vfc
