#pragma once
// `chc++`: coherent hierarchical culling with hardware occlusion queries (Mattausch, Bittner,
// Wimmer, "CHC++: Coherent Hierarchical Culling Revisited", Eurographics 2008), run in the
// occluder's private depth buffer so the frame itself is still drawn in canonical leaf order.
// The hierarchy is traversed front to back; nodes that were visible last frame are drawn (their
// depth) without waiting, nodes that were not are queried, in batches, several previously hidden
// nodes per multiquery, and only skipped once a query says that no sample of them (a leaf's own
// triangles, a small subtree's leaves', a larger node's box) passes against depth already drawn
// this frame. Visible leaves are re-queried only every few frames, at
// randomized offsets, and their queries decide only the next frame; `chc++:owners` instead judges
// every drawn leaf again each frame by whether it owns a pixel of the finished depth (an item-id
// read-back, as hiz does). docs/occlusion.md has the details and why the result is exact.

#include <vector>

#include "gl/box_queries.h"
#include "gl/depth_pass.h"
#include "math/splitmix64.h"
#include "occlusion/occluder.h"
#include "occlusion/pixel_owners.h"

namespace vfc {

// How the leaves drawn this frame are judged for the next: CHC++'s randomized re-queries (each
// visible leaf is assumed visible for 8 to 15 frames, then queried against the finished depth), or
// every frame by the pixels they own in it.
enum class ChcRevisit : uint8_t { Requery, Owners };

// What CHC++ remembers of a node between frames.
struct ChcNodeState {
    uint32_t lastVisited = 0;       // frame number, 0: never
    uint32_t nextVisibleQuery = 0;  // frame at which a visible leaf is queried again
    uint32_t hiddenAge = 0;         // frames in a row its query found it hidden
    bool visible = false;
};

class ChcOccluder final : public Occluder {
public:
    ChcOccluder(std::string spec, ChcRevisit revisit) : Occluder(std::move(spec)), revisit_(revisit) {}
    bool init(const Scene& scene, const SceneGpu& gpu, std::string& error) override;
    void invalidate() override;

    // Query results are polled once per this many traversal steps (each poll flushes the GL).
    static constexpr size_t kPollInterval = 64;
    // Previously hidden nodes wait in a queue until this many can be issued together.
    static constexpr size_t kBatchSize = 32;
    // ChcRevisit::Requery: a visible leaf is assumed visible for this many frames (plus a random
    // offset below it) before it is queried again.
    static constexpr uint32_t kAssumedVisibleFrames = 8;
    // Interior nodes with at most this many leaves are queried with their leaves' triangles, which
    // cover less of the screen than the node's own box.
    static constexpr uint32_t kTightBoundLeaves = 4;

    // The probability that a node hidden for `age` frames is still hidden (CHC++, section 4.2).
    [[nodiscard]] static double staysHidden(uint32_t age);
    // How many of the nodes (probabilities of staying hidden, best first) one multiquery should
    // cover: the count that maximizes nodes per expected query (a failed multiquery costs a query
    // per node on top).
    [[nodiscard]] static size_t multiqueryLength(const std::vector<double>& staysHidden, size_t from);

private:
    bool occludeView(const OcclusionView& view, const VisibleSet& frustumVisible, VisibleSet& out,
                     OcclusionStats& stats, std::string& error) override;
    // ChcRevisit::Owners: the leaves of `drawn` that own a pixel of the finished depth are the
    // visible ones (and their ancestors), the others hidden, for the next frame.
    void reviseByOwners(const OcclusionView& view, const VisibleSet& drawn, OcclusionStats& stats);

    ChcRevisit revisit_;
    const Scene* scene_ = nullptr;
    DepthPass depthPass_;
    BoxQueries queries_;
    std::vector<ChcNodeState> state_;
    uint32_t frame_ = 0;
    SplitMix64 rng_{0x6368632B2B};  // fixed seed: the same frames give the same re-query offsets
    std::vector<uint32_t> ids_;     // the depth pass's item ids (Owners)
    PixelOwners pixelOwners_;
    VisibleSet owners_;
};

}  // namespace vfc
