#pragma once
// GPU-driven frustum culling (`--submit gpu`, docs/drawing.md, "GPU-driven culling"): compute
// passes test every leaf of the given ranges against the frustum, compact the surviving draw items
// into indirect commands in exactly the per-leaf order, and draw them with one multi-draw call per
// texture run, the draw count read from a buffer (ARB_indirect_parameters) or, where the context
// lacks it, read back first. No per-frame CPU work grows with the leaves: the CPU uploads the input
// ranges (one for `--culler none`) and the frustum's planes, and issues one draw per texture run.

#include "draw/gpu_cull_tables.h"
#include "gl/draw_counters.h"
#include "gl/gpu_scan.h"
#include "gl/scene_gpu.h"
#include "gl/shader_program.h"
#include "vfc/math/frustum.h"
#include "vfc/scene/scene.h"
#include "vfc/scene/visible_set.h"

#include <array>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace vfc {

class GpuCuller {
public:
    GpuCuller();
    GpuCuller(const GpuCuller&) = delete;
    GpuCuller& operator=(const GpuCuller&) = delete;
    ~GpuCuller();

    // Builds the compute programs in the current context. False with a one-line `error`.
    bool init(std::string& error);
    // Culls the leaves of `ranges` (of `h`, one of `scene`'s hierarchies; its tables are uploaded on
    // first use) against `frustum`: the compute passes write the survivors' commands. With
    // splitByTexture, one run per texture change (draw/gpu_cull_tables.h). Leaves a compute program
    // bound.
    void cull(const Scene& scene, const SceneHierarchy& h, std::span<const LeafRange> ranges, const Frustum& frustum,
              bool splitByTexture);
    // Objects moved (--animate): the boxes of the leaves among `changed` (ascending node indices of
    // `h`, refit in place) are uploaded again, where `h`'s tables exist.
    void leafBoxesChanged(const SceneHierarchy& h, std::span<const uint32_t> changed);
    // Forgets every hierarchy's tables (they are built again on first use).
    void dropTables();
    // Draws what the latest cull kept from `gpu` (uploaded with the indirect records) with the bound
    // VFC_INDIRECT program, one multi-draw call per non-empty run, calling `bindTexture` (if any)
    // with each run's scene texture index (-1: none) first. Adds the calls to counters.drawCalls;
    // the GPU's counts come with readCounters (on the read-back path they are known already).
    void draw(const SceneGpu& gpu, const std::function<void(int32_t)>& bindTexture, DrawCounters& counters);
    // The latest cull's commands, triangles and culled leaves into `counters`: a 16-byte read-back
    // that waits for the compute passes (not the draws), so call it when the frame is done anyway.
    void readCounters(DrawCounters& counters) const;

    // True when draws take their count from the GPU (ARB_indirect_parameters) rather than a
    // read-back. forceReadback(true) takes the read-back path even then (tests cover both).
    [[nodiscard]] bool drawsWithGpuCount() const { return hasDrawCount_ && !forceReadback_; }
    void forceReadback(bool on) { forceReadback_ = on; }
    // The leaves the latest cull kept, ascending (read back; for tests and debugging).
    [[nodiscard]] std::vector<uint32_t> survivingLeaves() const;
    // Bytes of the buffers allocated (tables, per-leaf and per-entry outputs, scan levels).
    [[nodiscard]] uint64_t bufferBytes() const;

private:
    struct Tables;
    Tables& tablesFor(const Scene& scene, const SceneHierarchy& h, bool splitByTexture);
    void dispatch(const Tables& t, std::span<const LeafRange> ranges, const Frustum& frustum);
    ShaderProgram leaves_, runs_, commands_;
    GpuScan scan_;
    struct {
        int32_t leafCount, rangeCount, planes;
    } uLeaves_{};
    int32_t uRunsRunCount_ = -1, uRunsLeafCount_ = -1, uCommandsLeafCount_ = -1;
    uint32_t ranges_ = 0;
    std::array<std::unique_ptr<Tables>, 2> tables_;  // the scene has two hierarchies
    const Tables* latest_ = nullptr;
    uint64_t latestInput_ = 0;  // leaves in the latest cull's ranges
    // The read-back path's counts: stats words 0-3 and one per run (docs: gpu_cull_leaves.comp.glsl).
    std::vector<uint32_t> readBack_;
    bool hasDrawCount_ = false, forceReadback_ = false;
};

}  // namespace vfc
