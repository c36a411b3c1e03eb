#include "occlusion/hiz_occluder.h"

#include <algorithm>
#include <chrono>

#include "gl/gl_loader.h"
#include "occlusion/hierarchy_occlusion.h"
#include "occlusion/occluder_selection.h"
#include "occlusion/screen_box.h"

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
    GLint subpixelBits = 4;
    glGetIntegerv(GL_SUBPIXEL_BITS, &subpixelBits);
    sampleSpread_ = sampleSpreadFor(subpixelBits);
    pixelOwners_.forget();
    scene_ = &scene;
    if (!depthPass_.init(scene, gpu, error, DepthPassOutput::DepthAndItemIds)) {
        error = "occluder '" + spec() + "': " + error;
        return false;
    }
    return true;
}

void HizOccluder::invalidate() {
    previous_.clear();
    pixelOwners_.forget();  // the hierarchy may change with the history
}

void HizOccluder::readOwners(const OcclusionView& view, int x0, int y0, int x1, int y1) {
    const auto width = static_cast<size_t>(view.width);
    ids_.resize(width * static_cast<size_t>(view.height));
    const bool whole = x0 == 0 && y0 == 0 && x1 == view.width - 1 && y1 == view.height - 1;
    depthPass_.readItemIds(x0, y0, x1, y1, whole ? ids_ : idRect_);
    if (!whole) {
        const auto w = static_cast<size_t>(x1 - x0 + 1);
        for (int y = y0; y <= y1; ++y)
            std::copy_n(idRect_.begin() + static_cast<ptrdiff_t>(static_cast<size_t>(y - y0) * w), w,
                        ids_.begin() + static_cast<ptrdiff_t>(static_cast<size_t>(y) * width + static_cast<size_t>(x0)));
    }
    pixelOwners_.bind(*view.hierarchy, scene_->drawItems.size());
    pixelOwners_.collect(ids_, owners_);
}

bool HizOccluder::buildPyramid(const OcclusionView& view, OcclusionStats& stats, std::string& error) {
    const auto t = std::chrono::steady_clock::now();
    if (build_ == PyramidBuild::Cpu) {
        depthPass_.readDepth(depth_);
        pyramid_.build(depth_.data(), view.width, view.height);
    } else {
        std::vector<std::vector<float>> levels;
        if (!depthPass_.reduceAndRead(1, levels, error)) return false;
        pyramid_.adopt(std::move(levels), 1, view.width, view.height);
    }
    readOwners(view, 0, 0, view.width - 1, view.height - 1);
    stats.pyramidMs += msSince(t);
    return true;
}

bool HizOccluder::updatePyramid(const OcclusionView& view, const VisibleSet& added, const glm::dmat4& viewProjection,
                                OcclusionStats& stats, std::string& error) {
    if (build_ != PyramidBuild::Cpu) return buildPyramid(view, stats, error);
    // Only the pixels the added leaves may cover changed: read those back (their rectangles'
    // bounding rectangle) and reduce the texels above them.
    const auto t = std::chrono::steady_clock::now();
    const CullHierarchy& h = view.hierarchy->bvh;
    int x0 = view.width, y0 = view.height, x1 = -1, y1 = -1;
    for (const LeafRange& r : added.ranges())
        for (uint32_t leaf = r.begin; leaf < r.end; ++leaf) {
            const ScreenBox s = projectBox(h.aabb[h.leafNode[leaf]], viewProjection, view.width, view.height, sampleSpread_);
            if (s.noPixels) continue;
            if (!s.bounded) {  // its projection is unbounded: it may have written anywhere
                x0 = y0 = 0, x1 = view.width - 1, y1 = view.height - 1;
                continue;
            }
            x0 = std::min(x0, s.x0), y0 = std::min(y0, s.y0), x1 = std::max(x1, s.x1), y1 = std::max(y1, s.y1);
        }
    if (x1 >= x0 && y1 >= y0) {
        depthPass_.readDepth(x0, y0, x1, y1, depth_);
        if (!pyramid_.update(depth_.data(), x0, y0, x1, y1)) return buildPyramid(view, stats, error);
        readOwners(view, x0, y0, x1, y1);
    }
    stats.pyramidMs += msSince(t);
    return true;
}

void HizOccluder::testHierarchy(const OcclusionView& view, const VisibleSet& candidates, const glm::mat4& viewProjection,
                                VisibleSet& out, HierarchyOcclusionCounts& counts, OcclusionStats& stats) const {
    const auto t = std::chrono::steady_clock::now();
    occludeHierarchy(view.hierarchy->bvh, candidates, pyramid_, glm::dmat4(viewProjection),
                     OcclusionTolerances{kOcclusionDepthMargin, sampleSpread_, &owners_}, out, counts);
    stats.testMs += msSince(t);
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
    stats.depthPassMs = msSince(t);

    if (!buildPyramid(view, stats, error)) return false;

    // Every node over the frustum's leaves (occluders included: one hidden behind the others drops
    // out) against the pyramid.
    HierarchyOcclusionCounts counts;
    testHierarchy(view, frustumVisible, viewProjection, out, counts, stats);

    // Phase two: what the test kept that was no occluder (it came into view, or out from behind
    // something) adds its depth, and what was kept is tested again against the fuller pyramid: a
    // leaf that last frame's set could not hide may lie behind one that just appeared. Any drawn
    // set is a valid occluder set (docs/occlusion.md), so the second test is as exact as the first.
    const VisibleSet added = difference(out, occluders);
    if (!added.ranges().empty()) {
        t = std::chrono::steady_clock::now();
        depthPass_.drawMore(*view.hierarchy, added, viewProjection, depthCounters);
        stats.depthPassMs += msSince(t);
        if (!updatePyramid(view, added, glm::dmat4(viewProjection), stats, error)) return false;
        const VisibleSet kept = out;
        testHierarchy(view, kept, viewProjection, out, counts, stats);
    }
    stats.occluderLeaves = occluders.leafCount() + added.leafCount();
    stats.occluderDrawCalls = depthCounters.drawCalls;
    stats.pixelOwners = owners_.leafCount();  // of the fuller depth when there was a second phase
    stats.occluderTriangles = depthCounters.triangles;
    stats.nodesTested = counts.nodesTested;
    stats.nodesOccluded = counts.nodesOccluded;
    stats.texelsTested = counts.texelsTested;
    previous_ = out;
    return true;
}

}  // namespace vfc
