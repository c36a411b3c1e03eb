#pragma once
// What a headless capture records per frame, and the files made from it: the timings CSV (one row
// per frame, culler and occluder), the summary JSON (context + per-culler statistics) and the visible-set
// dump.

#include "vfc/cull/culler.h"
#include "gl/renderer.h"
#include "occlusion/occlusion_stats.h"
#include "vfc/math/camera_pose.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vfc {

struct FrameRecord {
    int frame = 0;
    size_t culler = 0;    // index into CaptureContext::cullers
    size_t occluder = 0;  // index into CaptureContext::occluders
    double t = 0.0;     // path time (s)
    CameraPose pose;
    double fovY = 0.0;
    CullStats cull;           // counters and cullMicros
    double refitMicros = 0.0; // --animate: posing the joints, refitting, telling the culler and renderer
    OcclusionStats occlusion; // the occlusion stage's counters and times
    DrawCounters draw;        // draw calls, triangles, submit time
    double drawMs = 0.0;      // submit + waiting for the GL to finish
    double frameMs = 0.0;     // refit + frustum + cull + occlusion + draw (what a viewer frame would cost)
    std::optional<double> gpuMs;
    double readbackMs = 0.0;  // glReadPixels + row flip
    // Handing the frame to the background PNG writer, including any wait for one of its queue's
    // slots (PNG encoding and the file write run on the writer thread, overlapping later frames;
    // a writer slower than the renderer shows up here as waiting).
    double writeMs = 0.0;
    double rssMib = 0.0;  // the process's resident set after the frame (growth over a run is a leak)
};

// The leaves the frame drew: the frustum culler's, less what the occlusion stage removed, less what
// the gpu submission's compute pass culled.
[[nodiscard]] inline uint64_t leavesDrawn(const FrameRecord& r) {
    return r.cull.visibleLeaves - r.occlusion.leavesRemoved - r.draw.gpuCulledLeaves;
}

// Facts about the run for the summary's "context".
struct CaptureContext {
    std::string glVendor, glRenderer, glVersion, backend, gpuTimer;
    std::string submit;  // the submission the renderer ran: indirect, per-leaf or gpu
    // Memory (docs/drawing.md): the scene's CPU arrays; what the renderer uploaded (geometry,
    // textures, per-draw records); its stream buffers at their largest (indirect; gpu: the culling buffers).
    uint64_t sceneCpuBytes = 0, gpuSceneBytes = 0, gpuStreamBytes = 0;
    int width = 0, height = 0;
    Projection projection;  // of the first frame
    std::string sceneName, sceneSource, sceneHash, hierarchy;
    uint64_t sceneTriangles = 0, sceneDrawItems = 0, hierarchyNodes = 0, hierarchyLeaves = 0;
    std::string cameraPath, cameraPathHash;  // empty: the scene's first viewpoint
    bool animate = false;                    // --animate: objects moved with the path's time
    int frames = 0, warmup = 0;
    std::vector<std::string> cullers;
    std::vector<std::string> occluders{"none"};
    double wallSeconds = 0.0;
    double peakRssMib = 0.0;  // of the whole run
    int referenceMismatches = -1;  // -1: no --reference
};

struct Distribution {
    double mean = 0, median = 0, p95 = 0, min = 0, max = 0;
};
// Of a non-empty sample (p95: nearest rank).
[[nodiscard]] Distribution distributionOf(std::vector<double> values);

[[nodiscard]] std::string timingsCsv(const CaptureContext& ctx, const std::vector<FrameRecord>& records);
[[nodiscard]] std::string summaryJson(const CaptureContext& ctx, const std::vector<FrameRecord>& records);

// One row per frame and culler: frame,culler,visible_leaves,node_ids (space separated).
class VisibleDump {
public:
    void add(int frame, const std::string& culler, const CullHierarchy& h, const VisibleSet& visible);
    [[nodiscard]] const std::string& text() const { return text_; }

private:
    std::string text_ = "frame,culler,visible_leaves,node_ids\n";
};

}  // namespace vfc
