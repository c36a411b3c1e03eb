#include "occlusion/occluder.h"

#include <chrono>

#include "gl/gl_loader.h"
#include "occlusion/screen_box.h"

namespace vfc {

double currentSampleSpread() {
    GLint subpixelBits = 4;
    glGetIntegerv(GL_SUBPIXEL_BITS, &subpixelBits);
    return sampleSpreadFor(subpixelBits);
}

bool Occluder::occlude(const OcclusionView& view, const VisibleSet& frustumVisible, VisibleSet& out,
                       OcclusionStats* stats, std::string& error) {
    const auto t0 = std::chrono::steady_clock::now();
    OcclusionStats local;
    OcclusionStats& s = stats ? *stats : local;
    s = OcclusionStats{};
    seed_.withdraw();
    if (view.width <= 0 || view.height <= 0) {  // a minimised window: no pixels, nothing to learn
        invalidate();
        previousView_.reset();
        out = frustumVisible;
        return true;
    }
    const ViewKey key{view.hierarchy, view.projection, view.width, view.height};
    if (previousView_ != key) invalidate();
    previousView_ = key;
    if (!occludeView(view, frustumVisible, out, s, error)) {
        out = frustumVisible;
        seed_.withdraw();  // its depth may lack leaves that `out` now has: harmless, but vouched for by nobody
        return false;
    }
    const CullHierarchy& h = view.hierarchy->bvh;
    uint64_t keptTriangles = 0, inTriangles = 0;
    for (const LeafRange& r : out.ranges()) keptTriangles += h.trianglesInLeafRange(r.begin, r.end);
    for (const LeafRange& r : frustumVisible.ranges()) inTriangles += h.trianglesInLeafRange(r.begin, r.end);
    s.leavesRemoved = frustumVisible.leafCount() - out.leafCount();
    s.trianglesRemoved = inTriangles - keptTriangles;
    s.cpuMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return true;
}

}  // namespace vfc
