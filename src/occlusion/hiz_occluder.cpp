#include "occlusion/hiz_occluder.h"

#include <algorithm>
#include <chrono>

#include "gl/gl_loader.h"
#include "occlusion/hierarchy_occlusion.h"
#include "occlusion/image_rect.h"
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
    sampleSpread_ = currentSampleSpread();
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

void HizOccluder::readOwners(const OcclusionView& view, const PixelRect& r) {
    ids_.resize(static_cast<size_t>(view.width) * static_cast<size_t>(view.height));
    if (r.x0 == 0 && r.y0 == 0 && r.x1 == view.width - 1 && r.y1 == view.height - 1) {
        depthPass_.readItemIds(r.x0, r.y0, r.x1, r.y1, ids_);
    } else {
        depthPass_.readItemIds(r.x0, r.y0, r.x1, r.y1, idRect_);
        copyRectInto(idRect_.data(), r.x0, r.y0, r.x1, r.y1, ids_.data(), view.width);
    }
    pixelOwners_.bind(*view.hierarchy, scene_->drawItems.size());
    pixelOwners_.collect(ids_, owners_);
}

bool HizOccluder::reducePyramid(const OcclusionView& view, std::string& error) {
    if (build_ == PyramidBuild::Cpu) {
        depthPass_.readDepth(depth_);
        pyramid_.build(depth_.data(), view.width, view.height);
        return true;
    }
    std::vector<std::vector<float>> levels;
    if (!depthPass_.reduceAndRead(1, levels, error)) return false;
    pyramid_.adopt(std::move(levels), 1, view.width, view.height);
    return true;
}

bool HizOccluder::buildPyramid(const OcclusionView& view, OcclusionStats& stats, std::string& error) {
    const auto t = std::chrono::steady_clock::now();
    if (!reducePyramid(view, error)) return false;
    readOwners(view, {0, 0, view.width - 1, view.height - 1});
    stats.pyramidMs += msSince(t);
    return true;
}

bool HizOccluder::updatePyramid(const OcclusionView& view, const VisibleSet& added, const glm::dmat4& viewProjection,
                                OcclusionStats& stats, std::string& error) {
    // Only the pixels the added leaves may cover changed: their rectangles' bounding rectangle.
    // hiz:cpu reads those back and reduces the texels above them; hiz:gpu reduces the whole
    // image again. Both read back only those pixels' ids.
    const auto t = std::chrono::steady_clock::now();
    const CullHierarchy& h = view.hierarchy->bvh;
    PixelRect r{view.width, view.height, -1, -1};
    for (const LeafRange& range : added.ranges())
        for (uint32_t leaf = range.begin; leaf < range.end; ++leaf) {
            const ScreenBox s = projectBox(h.aabb[h.leafNode[leaf]], viewProjection, view.width, view.height, sampleSpread_);
            if (s.noPixels) continue;
            if (!s.bounded) {  // its projection is unbounded: it may have written anywhere
                r = {0, 0, view.width - 1, view.height - 1};
                continue;
            }
            r = {std::min(r.x0, s.x0), std::min(r.y0, s.y0), std::max(r.x1, s.x1), std::max(r.y1, s.y1)};
        }
    if (r.x1 < r.x0 || r.y1 < r.y0) {  // nothing the added leaves drew can show
        stats.pyramidMs += msSince(t);
        return true;
    }
    if (build_ == PyramidBuild::Cpu) {
        depthPass_.readDepth(r.x0, r.y0, r.x1, r.y1, depth_);
        if (!pyramid_.update(depth_.data(), r.x0, r.y0, r.x1, r.y1) && !reducePyramid(view, error)) return false;
    } else if (!reducePyramid(view, error)) {
        return false;
    }
    readOwners(view, r);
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
    // Each pixel of the depth holds its owner's fragment, and owners are never culled. hiz:cpu has
    // the image on the CPU as the pyramid's finest level.
    offerDepthSeed(depthPass_, pyramid_.finestLevel());
    return true;
}

}  // namespace vfc
