#include "occlusion/chc_occluder.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <queue>

#include "occlusion/screen_box.h"

namespace vfc {
namespace {

// The box a query draws: grown (grownForRounding) so that geometry touching the node's box (they
// are tight) still lies strictly inside the drawn one, whatever float rounding and the
// rasterizer's fill rule do on the silhouette's edges; moved towards the viewer by hiz's margin
// and twice the depth rounding of the box (clipDepthRounding): its own fragments' and those of the
// geometry inside it, each of which may be that far nearer or farther than exact.
BoxQueries::Box queryBox(const Aabb& b, const glm::dmat4& viewProjection) {
    const Aabb grown = grownForRounding(b);
    const double margin = kOcclusionDepthMargin + 2.0 * clipDepthRounding(grown, viewProjection);
    return {grown, static_cast<float>(std::min(margin, 1.0))};
}

float squaredDistance(const Aabb& b, const glm::vec3& p) {
    const glm::vec3 d = glm::max(glm::max(b.min - p, p - b.max), glm::vec3(0.0f));
    return glm::dot(d, d);
}

}  // namespace

double ChcOccluder::staysHidden(uint32_t age) {
    return 0.99 - 0.7 * std::exp(-static_cast<double>(age));
}

size_t ChcOccluder::multiqueryLength(const std::vector<double>& staysHidden, size_t from) {
    // Expected queries for n > 1 nodes in one multiquery: 1, plus n more when it fails
    // (probability 1 - P, P the product of the nodes' probabilities of staying hidden). A single
    // node costs one query whatever its answer.
    if (from >= staysHidden.size()) return 0;
    size_t best = 1;
    double bestValue = 1.0, allHidden = staysHidden[from];
    for (size_t n = 2; from + n <= staysHidden.size(); ++n) {
        allHidden *= staysHidden[from + n - 1];
        const double value = static_cast<double>(n) / (1.0 + (1.0 - allHidden) * static_cast<double>(n));
        if (value <= bestValue) break;
        bestValue = value;
        best = n;
    }
    return best;
}

bool ChcOccluder::init(const Scene& scene, const SceneGpu& gpu, std::string& error) {
    invalidate();
    scene_ = &scene;
    const DepthPassOutput output =
        revisit_ == ChcRevisit::Owners ? DepthPassOutput::DepthAndItemIds : DepthPassOutput::DepthOnly;
    if (!depthPass_.init(scene, gpu, error, output) || !depthPass_.enableQueries(error) || !queries_.init(currentSampleSpread(), error)) {
        error = "occluder '" + spec() + "': " + error;
        return false;
    }
    return true;
}

void ChcOccluder::invalidate() {
    state_.clear();
    frame_ = 0;
    pixelOwners_.forget();  // the hierarchy may change with the history
}

namespace {

// One frame's traversal, following the CHC++ paper's main loop: take the nearest node, draw it or
// queue its query, handle the queries whose results are in, and wait for one only when there is
// nothing else to do.
class ChcFrame {
public:
    struct Setup {
        const SceneHierarchy& sceneHierarchy;
        const CullHierarchy& h;
        const VisibleSet& candidates;
        DepthPass& depth;
        BoxQueries& queries;
        std::vector<ChcNodeState>& state;
        SplitMix64& rng;
        glm::mat4 viewProjection;
        glm::vec3 eye;
        int width, height;
        uint32_t frame;
        bool requeryVisibleLeaves;  // ChcRevisit::Requery
    };
    explicit ChcFrame(const Setup& s) : s_(s), projection_(glm::dmat4(s.viewProjection)) {}

    // Runs the traversal; the leaves drawn (ascending) go to `out`.
    void run(VisibleSet& out, OcclusionStats& stats, DrawCounters& counters) {
        stats_ = &stats;
        counters_ = &counters;
        s_.depth.begin(s_.viewProjection);
        bound_ = Bound::Drawing;
        if (s_.h.nodeCount() != 0 && hasCandidate(0)) push(0);
        size_t sincePoll = 0;
        while (!nearest_.empty() || !pending_.empty()) {
            // Asking whether a result is in makes Mesa flush what is queued, so results are polled
            // every kPollInterval traversal steps, and waited for when there is nothing to traverse.
            if (!pending_.empty() && (nearest_.empty() || ++sincePoll >= ChcOccluder::kPollInterval)) {
                sincePoll = 0;
                while (!pending_.empty() && (nearest_.empty() || s_.queries.available(pending_.front().query))) {
                    if (!s_.queries.available(pending_.front().query)) ++stats_->queriesWaited;
                    handleReturned();
                }
            }
            if (!nearest_.empty()) {
                const uint32_t node = nearest_.top().second;
                nearest_.pop();
                visit(node);
            }
            if (nearest_.empty()) issueHiddenQueries();
        }
        issueVisibleQueries();
        s_.depth.end();
        std::sort(drawn_.begin(), drawn_.end());
        out.clear();
        for (const uint32_t leaf : drawn_) out.addLeaf(leaf);
    }

private:
    // What is bound: the depth pass for drawing, box queries, or the depth pass for leaf queries.
    enum class Bound : uint8_t { Drawing, Boxes, Leaves };
    struct Pending {
        uint32_t query;
        std::vector<uint32_t> nodes;
    };

    [[nodiscard]] bool hasCandidate(uint32_t node) const {
        const auto& r = s_.candidates.ranges();
        const uint32_t begin = s_.h.leafBegin[node], end = s_.h.leafEnd[node];
        const auto it =
            std::upper_bound(r.begin(), r.end(), begin, [](uint32_t v, const LeafRange& x) { return v < x.end; });
        return it != r.end() && it->begin < end;
    }
    void push(uint32_t node) { nearest_.emplace(squaredDistance(s_.h.aabb[node], s_.eye), node); }
    void pushChildren(uint32_t node) {
        for (uint32_t c = node + 1; c < s_.h.subtreeEnd[node]; c = s_.h.subtreeEnd[c])
            if (hasCandidate(c)) push(c);
    }
    // A box a query cannot judge: through the near plane, off the image, or so near that the
    // margin would push it past the near plane.
    enum class Judgement : uint8_t { NoPixels, Queryable, Open };
    // Whether a query can judge the node: not when its box reaches through the near plane or lies
    // so near that the margin would push it there (then it is opened or drawn); a box that covers
    // no pixel at all is hidden without a query.
    [[nodiscard]] Judgement judge(uint32_t node) const {
        const ScreenBox b = projectBox(s_.h.aabb[node], projection_, s_.width, s_.height);  // grows it too
        if (b.noPixels) return Judgement::NoPixels;
        // Its query box moves by the margin queryBox gives it; twice that keeps it clear of the near plane.
        const double shift = kOcclusionDepthMargin + 2.0 * b.depthRounding;
        return b.bounded && b.nearDepth > 2.0 * shift ? Judgement::Queryable : Judgement::Open;
    }
    void pullUp(uint32_t node) {
        for (int32_t p = s_.h.parent[node]; p >= 0 && !s_.state[static_cast<uint32_t>(p)].visible;
             p = s_.h.parent[static_cast<uint32_t>(p)])
            s_.state[static_cast<uint32_t>(p)].visible = true;
    }
    void draw(uint32_t leafNode) {
        bind(Bound::Drawing);
        const uint32_t leaf = s_.h.leafBegin[leafNode];
        s_.depth.drawLeaves(s_.sceneHierarchy, leaf, leaf + 1, *counters_);
        drawn_.push_back(leaf);
    }
    // Drawn or expanded: the node is visible this frame.
    void traverse(uint32_t node) {
        ChcNodeState& st = s_.state[node];
        st.hiddenAge = 0;
        if (s_.h.isLeaf(node)) {
            st.visible = true;
            pullUp(node);
            draw(node);
        } else {
            st.visible = false;  // until a descendant pulls it up
            pushChildren(node);
        }
    }
    void visit(uint32_t node) {
        ChcNodeState& st = s_.state[node];
        const bool wasVisible = st.visible && st.lastVisited + 1 == s_.frame;
        st.lastVisited = s_.frame;
        const Judgement j = judge(node);
        if (j != Judgement::Open) ++stats_->nodesTested;  // judged: by its footprint or by a query
        if (j == Judgement::NoPixels) {
            st.visible = false;
            ++stats_->nodesOccluded;
            return;
        }
        if (j == Judgement::Open) {
            traverse(node);
            return;
        }
        if (!wasVisible) {
            hidden_.push_back(node);
            if (hidden_.size() >= ChcOccluder::kBatchSize) issueHiddenQueries();
            return;
        }
        // Visible last frame: drawn at once; a leaf's occasional query decides the next frame.
        if (s_.requeryVisibleLeaves && s_.h.isLeaf(node) && s_.frame >= st.nextVisibleQuery)
            visibleQueue_.push_back(node);
        traverse(node);
    }
    void bind(Bound b) {
        if (bound_ == b) return;
        switch (b) {
            case Bound::Drawing:
                s_.depth.bindForDrawing();
                break;
            case Bound::Boxes:
                s_.queries.bindForQueries(s_.viewProjection);
                break;
            case Bound::Leaves:
                s_.depth.bindForQueries(kOcclusionDepthMargin);
                break;
        }
        bound_ = b;
    }
    // What a node is queried with: a leaf with its own triangles, an inner node with at most
    // kTightBoundLeaves leaves with theirs, a larger one with its box.
    void appendQueryShapes(uint32_t node) {
        const uint32_t begin = s_.h.leafBegin[node], end = s_.h.leafEnd[node];
        if (s_.h.isLeaf(node) || end - begin <= ChcOccluder::kTightBoundLeaves) {
            for (uint32_t leaf = begin; leaf < end; ++leaf) queryLeaves_.push_back(leaf);
        } else {
            boxes_.push_back(queryBox(s_.h.aabb[node], projection_));
        }
    }
    // One query over `nodes`. A leaf's triangles are drawn with the depth pass's own vertex
    // transform, so the query covers the pixels its fragments would (docs/occlusion.md says what
    // that relies on), at their depths less the margin: it passes wherever the leaf would show, even where the depth holds the
    // leaf's own fragments (a re-query of a drawn leaf). A box (grownForRounding) holds its
    // leaves' fragments, but none of them is drawn yet when an inner node is queried (a node is
    // visited once, its leaves only after it was found visible). So every query takes hiz's margin
    // (docs/occlusion.md, "chc++").
    uint32_t issue(const std::vector<uint32_t>& nodes) {
        boxes_.clear();
        queryLeaves_.clear();
        for (const uint32_t n : nodes) appendQueryShapes(n);
        ++stats_->queriesIssued;
        const uint32_t q = s_.queries.begin();
        if (!boxes_.empty()) {
            bind(Bound::Boxes);
            s_.queries.drawBoxes(boxes_);
        }
        if (!queryLeaves_.empty()) {
            bind(Bound::Leaves);
            DrawCounters notCounted;  // the depth pass's counters are what it drew into the depth
            for (const uint32_t leaf : queryLeaves_) s_.depth.drawLeaves(s_.sceneHierarchy, leaf, leaf + 1, notCounted);
        }
        s_.queries.end();
        return q;
    }
    // The queued previously hidden nodes, most likely to stay hidden first, as multiqueries.
    void issueHiddenQueries() {
        if (hidden_.empty()) return;
        std::sort(hidden_.begin(), hidden_.end(),
                  [&](uint32_t a, uint32_t b) { return s_.state[a].hiddenAge > s_.state[b].hiddenAge; });
        std::vector<double> keep;
        for (const uint32_t n : hidden_) keep.push_back(ChcOccluder::staysHidden(s_.state[n].hiddenAge));
        for (size_t i = 0; i < hidden_.size();) {
            const size_t n = ChcOccluder::multiqueryLength(keep, i);
            std::vector<uint32_t> group(hidden_.begin() + static_cast<std::ptrdiff_t>(i),
                                        hidden_.begin() + static_cast<std::ptrdiff_t>(i + n));
            const uint32_t q = issue(group);
            pending_.push_back({q, std::move(group)});
            i += n;
        }
        hidden_.clear();
    }
    void handleReturned() {
        Pending p = std::move(pending_.front());
        pending_.pop_front();
        const bool visible = s_.queries.anySamplesPassed(p.query);
        s_.queries.release(p.query);
        if (visible && p.nodes.size() > 1) {  // a failed multiquery: ask each node on its own
            for (const uint32_t n : p.nodes) pending_.push_back({issue({n}), {n}});
            return;
        }
        for (const uint32_t n : p.nodes) {
            if (visible) {
                // Newly visible leaves are queried again after a random part of the interval, so
                // that re-queries of leaves that appeared together spread over the frames.
                s_.state[n].nextVisibleQuery = s_.frame + 1 + s_.rng.below(ChcOccluder::kAssumedVisibleFrames);
                traverse(n);
            } else {
                ++stats_->nodesOccluded;
                s_.state[n].visible = false;
                ++s_.state[n].hiddenAge;
            }
        }
    }
    // The re-queries of visible leaves, against the finished depth buffer: they decide whether a
    // leaf is drawn next frame or queried as hidden.
    void issueVisibleQueries() {
        std::vector<std::pair<uint32_t, uint32_t>> issued;
        for (const uint32_t n : visibleQueue_) issued.emplace_back(n, issue({n}));
        for (const auto& [n, q] : issued) {
            if (!s_.queries.available(q)) ++stats_->queriesWaited;
            const bool visible = s_.queries.anySamplesPassed(q);
            s_.queries.release(q);
            ChcNodeState& st = s_.state[n];
            if (visible) {
                st.nextVisibleQuery =
                    s_.frame + ChcOccluder::kAssumedVisibleFrames + s_.rng.below(ChcOccluder::kAssumedVisibleFrames);
            } else {
                st.visible = false;
            }
        }
    }
    Setup s_;
    glm::dmat4 projection_;
    OcclusionStats* stats_ = nullptr;
    DrawCounters* counters_ = nullptr;
    Bound bound_ = Bound::Drawing;
    using Entry = std::pair<float, uint32_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> nearest_;
    std::deque<Pending> pending_;
    std::vector<uint32_t> hidden_, visibleQueue_, drawn_;
    std::vector<BoxQueries::Box> boxes_;
    std::vector<uint32_t> queryLeaves_;
};

}  // namespace

void ChcOccluder::reviseByOwners(const OcclusionView& view, const VisibleSet& drawn, OcclusionStats& stats) {
    const auto t0 = std::chrono::steady_clock::now();
    ids_.resize(static_cast<size_t>(view.width) * static_cast<size_t>(view.height));
    depthPass_.readItemIds(0, 0, view.width - 1, view.height - 1, ids_);
    pixelOwners_.bind(*view.hierarchy, scene_->drawItems.size());
    pixelOwners_.collect(ids_, owners_);
    owners_ = intersection(owners_, drawn);  // a draw item shared by several leaves names them all
    // The traversal marked every drawn leaf and its ancestors visible: unmark them (a walk up stops
    // where an earlier one passed), then mark the owners and theirs.
    const CullHierarchy& h = view.hierarchy->bvh;
    auto markUp = [&](uint32_t leaf, bool visible) {
        for (int32_t n = static_cast<int32_t>(h.leafNode[leaf]);
             n >= 0 && state_[static_cast<uint32_t>(n)].visible != visible; n = h.parent[static_cast<uint32_t>(n)])
            state_[static_cast<uint32_t>(n)].visible = visible;
    };
    for (const LeafRange& r : drawn.ranges())
        for (uint32_t leaf = r.begin; leaf < r.end; ++leaf) markUp(leaf, false);
    for (const LeafRange& r : owners_.ranges())
        for (uint32_t leaf = r.begin; leaf < r.end; ++leaf) markUp(leaf, true);
    stats.pixelOwners = owners_.leafCount();
    stats.pyramidMs += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

bool ChcOccluder::occludeView(const OcclusionView& view, const VisibleSet& frustumVisible, VisibleSet& out,
                              OcclusionStats& stats, std::string& error) {
    const CullHierarchy& h = view.hierarchy->bvh;
    if (state_.size() != h.nodeCount()) state_.assign(h.nodeCount(), ChcNodeState{});
    ++frame_;
    if (!depthPass_.resize(view.width, view.height, error)) return false;
    const auto t0 = std::chrono::steady_clock::now();
    ChcFrame frame({*view.hierarchy, h, frustumVisible, depthPass_, queries_, state_, rng_,
                    glm::mat4(view.projection.matrix() * view.pose.viewMatrix()), glm::vec3(view.pose.position),
                    view.width, view.height, frame_, revisit_ == ChcRevisit::Requery});
    DrawCounters counters;
    frame.run(out, stats, counters);
    stats.testMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (revisit_ == ChcRevisit::Owners) reviseByOwners(view, out, stats);  // its time: pyramidMs
    stats.occluderLeaves = out.leafCount();
    stats.occluderDrawCalls = counters.drawCalls;
    stats.occluderTriangles = counters.triangles;
    offerDepthSeed(depthPass_);  // it holds the fragments of exactly the leaves drawn (queries write none)
    return true;
}

}  // namespace vfc
