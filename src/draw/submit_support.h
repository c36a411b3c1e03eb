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

// What the current context offers the indirect path (gl/submit_caps.h fills it).
struct IndirectSupport {
    int glMajor = 0, glMinor = 0;
    int64_t vertexStorageBlocks = 0;   // GL_MAX_VERTEX_SHADER_STORAGE_BLOCKS
    int64_t maxStorageBlockBytes = 0;  // GL_MAX_SHADER_STORAGE_BLOCK_SIZE
    // llvmpipe and the like (GlInfo::softwareRenderer): they run every indirect command as a draw
    // of its own, so batching saves them nothing, and the storage-buffer reads cost more than the
    // uniforms (docs/drawing.md, "Measured").
    bool softwareRenderer = false;
};

// Empty when `scene` can be drawn by the indirect path in such a context; else one line saying why
// not (the GL version, a missing limit, or a buffer the scene would overflow).
[[nodiscard]] std::string indirectRefusal(const IndirectSupport& support, const Scene& scene);

// `requested`, with auto resolved: indirect on a hardware context where indirectRefusal is empty,
// else per-leaf. An explicit indirect that is refused gives nullopt and `error` =
// "--submit indirect: <reason>".
[[nodiscard]] std::optional<SubmitMode> resolveSubmitMode(SubmitMode requested, const IndirectSupport& support,
                                                          const Scene& scene, std::string& error);

}  // namespace vfc
