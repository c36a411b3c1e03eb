#pragma once
// The frame loop of a headless capture: per view and culler, build the frustum, cull, render,
// read back, and hand the image on. GL setup and teardown live here; options, inputs and result
// files in headless_capture.cpp.

#include "app/headless/capture_report.h"
#include "app/headless/headless_options.h"
#include "app/common/output_template.h"
#include "camera/camera_path.h"
#include "vfc/scene/scene.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace vfc {

struct CaptureView {
    double t = 0.0;
    CameraPose pose;
    Projection projection;
};

struct CaptureResult {
    std::vector<FrameRecord> records;
    VisibleDump visible;
    int referenceMismatches = 0;
    std::string error;  // one line; set when the run stopped with exit code 2
};

// Runs the capture. `ctx` receives the GL context facts. Returns 0, 1 (a reference mismatch) or 2
// (result.error says why).
int runCapture(const HeadlessOptions& o, const Scene& scene, const std::vector<CaptureView>& views,
               CaptureContext& ctx, CaptureResult& result);

}  // namespace vfc
