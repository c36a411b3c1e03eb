#pragma once
// Runs `vfcview bench --frames-rendered` on one scene and path: every frame of the path rendered
// headless with every frustum culler x occluder x submission, as a capture renders it (cull, occlude, draw,
// glFinish), in R interleaved rounds; and, once per frame and untimed, the item-id oracle's count
// of the leaves that own a pixel (the truly visible ones).

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app/headless/capture_report.h"
#include "app/headless/capture_run.h"
#include "draw/submit_mode.h"
#include "gl/depth_seed.h"
#include "gl/gl_context.h"
#include "vfc/scene/scene.h"

namespace vfc {

struct FrameBenchCombo {
    size_t culler = 0, occluder = 0, submit = 0;  // indices into FrameBenchCell::cullers / occluders / submits
    // Per round, per frame: FrameRecord as the capture fills it (frame_ms = cull + occlusion + draw
    // + glFinish), and the leaves actually drawn.
    std::vector<std::vector<FrameRecord>> rounds;
    std::vector<std::vector<uint64_t>> leavesDrawn;
};

struct FrameBenchCell {
    std::string scene, path;
    std::vector<std::string> cullers, occluders;
    std::vector<SubmitMode> submits;  // as asked; auto is resolved in submitNames after measure()
    std::vector<std::string> submitNames;
    std::vector<uint64_t> trulyVisible;  // per frame: leaves owning at least one pixel (the oracle)
    std::vector<FrameBenchCombo>
        combos;  // culler-major: culler 0 with each occluder and each submission, then culler 1...

    [[nodiscard]] int frames() const { return static_cast<int>(trulyVisible.size()); }
    // The combination of `culler` with the occluder spec `occluder` and submission `submit`, or null.
    [[nodiscard]] const FrameBenchCombo* find(size_t culler, std::string_view occluder, size_t submit) const;
    [[nodiscard]] const FrameBenchCombo* find(size_t culler, size_t occluder, std::string_view submit) const;
};

// The GL context of the whole run: one per process, current on the calling thread.
class FrameBench {
public:
    // Creates the headless context (auto backend: EGL on a GPU, else OSMesa). False with `error`.
    bool init(std::string& error);
    [[nodiscard]] const GlContext& context() const { return *context_; }
    // Whether each frame's depth starts from its occluder's or at the far plane (after init()).
    void useDepthSeed(DepthSeedMode mode) { depthSeed_ = depthSeedWanted(mode); }
    [[nodiscard]] bool seeding() const { return depthSeed_; }

    // Measures `views` of `scene` (hierarchy `kind`) at width x height. False with a one-line
    // `error`. `progress` receives a line per finished round.
    bool measure(const Scene& scene, HierarchyKind kind, const std::vector<CaptureView>& views,
                 int width, int height, int repeats, FrameBenchCell& cell,
                 const std::function<void(const std::string&)>& progress, std::string& error);

private:
    std::unique_ptr<GlContext> context_;
    bool depthSeed_ = false;
};

}  // namespace vfc
