#include "occlusion/hiz_occluder.h"

#include <chrono>

#include "gl/gl_loader.h"
#include "occlusion/hierarchy_occlusion.h"
#include "occlusion/occluder_selection.h"

namespace vfc {
namespace {

double msSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

bool HizOccluder::init(const Scene& scene, const SceneGpu& gpu, std::string& error) {
    invalidate();
    if (build_ == PyramidBuild::Auto)
        build_ = currentGlInfo().softwareRenderer() ? PyramidBuild::Cpu : PyramidBuild::Gpu;
    if (!depthPass_.init(scene, gpu, error)) {
        error = "occluder '" + spec() + "': " + error;
        return false;
    }
    return true;
}

void HizOccluder::invalidate() {
    previous_.clear();
}

bool HizOccluder::occludeView(const OcclusionView& view, const VisibleSet& frustumVisible, VisibleSet& out,
                              OcclusionStats& stats, std::string& error) {
    // The matrix the vertex shader receives, in float, so the CPU projects what the GPU rasterizes.
    const glm::mat4 viewProjection{view.projection.matrix() * view.pose.viewMatrix()};
    // Phase one: last frame's leaves that are still in the frustum are the occluders. Without any
    // (the first frame, after a change, or when none of them is still in view), the leaves that
    // cover the most of the screen.
    VisibleSet occluders = intersection(previous_, frustumVisible);
    if (occluders.ranges().empty())
        occluders = largestOnScreen(view.hierarchy->bvh, frustumVisible, glm::dmat4(viewProjection), view.width,
                                    view.height, kFirstFrameOccluders);
    if (occluders.ranges().empty()) {  // nothing to judge by: draw everything, remember it
        out = frustumVisible;
        previous_ = out;
        return true;
    }
    if (!depthPass_.resize(view.width, view.height, error)) return false;
    auto t = std::chrono::steady_clock::now();
    DrawCounters depthCounters;
    depthPass_.draw(*view.hierarchy, occluders, viewProjection, depthCounters);
    stats.occluderLeaves = occluders.leafCount();
    stats.occluderDrawCalls = depthCounters.drawCalls;
    stats.occluderTriangles = depthCounters.triangles;
    stats.depthPassMs = msSince(t);

    t = std::chrono::steady_clock::now();
    if (build_ == PyramidBuild::Cpu) {
        depthPass_.readDepth(depth_);
        pyramid_.build(depth_.data(), view.width, view.height);
    } else {
        std::vector<std::vector<float>> levels;
        if (!depthPass_.reduceAndRead(1, levels, error)) return false;
        pyramid_.adopt(std::move(levels), 1, view.width, view.height);
    }
    stats.pyramidMs = msSince(t);

    // Phase two: every node over the frustum's leaves (occluders included: one hidden behind the
    // others drops out) against the pyramid.
    t = std::chrono::steady_clock::now();
    HierarchyOcclusionCounts counts;
    occludeHierarchy(view.hierarchy->bvh, frustumVisible, pyramid_, glm::dmat4(viewProjection), kOcclusionDepthMargin,
                     out, counts);
    stats.nodesTested = counts.nodesTested;
    stats.nodesOccluded = counts.nodesOccluded;
    stats.piecesTested = counts.piecesTested;
    stats.testMs = msSince(t);
    previous_ = out;
    return true;
}

}  // namespace vfc
