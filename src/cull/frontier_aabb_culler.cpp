// Beyond the paper: a temporal frontier culler. It keeps last frame's cut through the hierarchy
// (the nodes where traversal stopped: OUTSIDE, INSIDE, or a drawn leaf) and updates it from the
// camera's motion instead of walking from the root. docs/culling.md "The temporal frontier".
//
// Each cut entry caches what its verdict rests on, in the current motion epoch
// (temporal_coherence.h): the distance outside its plane, or the margin by which it is inside
// every plane (INSIDE) or by which it is not outside any (a drawn leaf). An entry the motion
// cannot have changed is kept untouched; any other is tested again with simd-aabb's test and,
// when it now intersects, refined into its subtree's cut. Siblings that all reach one OUTSIDE or
// INSIDE verdict are coarsened into their parent when it agrees. Where the motion is not
// coherent (a new epoch every frame: general or random navigation) nothing can be kept, and the
// culler walks the hierarchy with simd-aabb's own walk, without building a cut. A view that
// repeats the last one bit for bit (a camera at rest) gets the last visible set.
#include "cull/baseline_cullers.h"
#include "cull/center_extent.h"
#include "cull/center_extent_walk.h"
#include "cull/frontier_cut.h"
#include "cull/repeated_view.h"
#include "cull/sweep_schedule.h"
#include "cull/temporal_coherence.h"
#include "cull/translation_sweep.h"
#include "cull/traversal.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <utility>

namespace vfc {
namespace {

using namespace frontier;

constexpr uint8_t kCoarsenRetry = 8;
// What a frame costs, in relative units measured with vfc_walkthrough_microbench on factory
// (docs/culling.md "The temporal frontier"): a node visit of the walk 2, a kept cut entry 5 (it
// is read, checked, copied and emitted), a test of the update 6 (with its new entry). When an
// update costs more than the last walk did, the culler walks before it builds a cut again: 256
// frames after the first such update, twice as long after each next one (up to 4096), since a
// scene and motion that did not pay are unlikely to start paying. (A try costs a cut built from
// the root and an update: with 64 frames first, the tries alone left it 5-8 % behind simd-aabb
// in rotation and translation on factory; with 256, 1-3 %.)
constexpr uint64_t kVisitCost = 2, kKeptCost = 5, kTestCost = 6;
constexpr uint32_t kFirstWalkFrames = 256, kMaxWalkFrames = 4096;

class FrontierAabbCuller final : public Culler {
public:
    explicit FrontierAabbCuller(FrontierPolicy policy)
        : adaptive_(policy != FrontierPolicy::AlwaysKeepCut), schedule_(policy == FrontierPolicy::SweepsAtOnce) {}
    void bind(const CullHierarchy& h) override {
        hierarchy_ = &h;
        sweep_.forgetVolumes();
        walkVisits_ = 0;  // another hierarchy's walk says nothing of this one's
        topology_.build(h);
        boxes_.build(h);
        childCount_.assign(h.nodeCount(), 0);
        lastChild_.assign(h.nodeCount(), 0);
        emptyLeaf_.assign(h.nodeCount(), 0);
        for (uint32_t i = 0; i < h.nodeCount(); ++i) emptyLeaf_[i] = h.isLeaf(i) && h.aabb[i].empty();
        moved_.assign(h.nodeCount(), 0);
        for (uint32_t i = 1; i < h.nodeCount(); ++i) {
            const auto p = static_cast<uint32_t>(h.parent[i]);
            ++childCount_[p];
            lastChild_[i] = h.subtreeEnd[i] == h.subtreeEnd[p];
        }
        invalidate();
    }
    void invalidate() override {
        repeat_.forget();
        motion_.invalidate();
        cut_.clear();
        forgetSweep();
        walkFramesLeft_ = 0;
        walkPeriod_ = kFirstWalkFrames;
    }
    // A cut entry on a moved node is tested again (and refined or coarsened) on the next frame; the
    // rest of the cut stays trusted. A moved leaf's ancestors moved too, so an entry that stands
    // for a moved leaf below it is always among the moved.
    void volumesChanged(const CullHierarchy& h, std::span<const uint32_t> changed) override {
        // The viewer reports every frame of a scene that can animate, moved or not: nothing
        // moved, nothing to forget (the sweep in particular would never be built again).
        if (changed.empty()) return;
        boxes_.update(h, changed);
        repeat_.forget();
        forgetSweep();  // its lists hold the old volumes' distances; rebuilt once it pays again
        sweep_.forgetVolumes();
        for (const uint32_t i : changed) {
            moved_[i] = 1;
            emptyLeaf_[i] = h.isLeaf(i) && h.aabb[i].empty();
        }
        for (CutEntry& e : cut_)
            if (moved_[e.node]) {
                e.epoch = 0;
                e.reach = -1.0f;
            }
        for (const uint32_t i : changed) moved_[i] = 0;
    }
    [[nodiscard]] std::string spec() const override { return "frontier-aabb"; }
    void recordVerdicts(std::vector<uint8_t>* v) override { verdicts_ = v; }

private:
    // A frame's shared inputs, and the translation checks' bounds in float, rounded so that
    // `value > bound[p]` implies value + deltaD[p] > translationThreshold[p] exactly, and
    // `key > bound[kPlaneCount]` implies margin - (travelled now - travelled then) >
    // insideThreshold.
    struct Frame {
        PlaneLanes lanes;
        MotionFrame motion;
        glm::dvec3 eye;
        float bound[kPlaneCount + 1];
    };

    void cullView(const Frustum& f, VisibleSet& out, CullStats* stats) override {
        if (hierarchy_->nodeCount() == 0) {  // nothing to cull, and no root to refine
            out.clear();
            if (stats && verdicts_) verdicts_->clear();
            return;
        }
        // A view that is bit for bit last frame's (a camera at rest: a pause, a viewer waiting
        // for input; repeated_view.h says what is compared) has last frame's visible set, as long
        // as no volume moved since. From the fourth frame at rest on, that set is copied instead
        // of culled (stats: nothing tested; the verdicts shown are the ones the set was made
        // with, like a kept cut entry's).
        const bool recording = stats && verdicts_;
        const bool repeated = repeat_.sameView(f);
        if (repeated && repeat_.haveResult && (!recording || repeat_.haveVerdicts)) {
            out = repeat_.result;
            if (recording) *verdicts_ = repeat_.verdicts;
        } else {
            if (recording) verdicts_->assign(hierarchy_->nodeCount(), kNotVisited);
            if (stats) run<true>(f, out, stats);
            else run<false>(f, out, nullptr);
            if (repeated) repeat_.keep(out, recording ? verdicts_ : nullptr);
        }
        if (stats) countVisible(*hierarchy_, out, *stats);
    }

    template <bool kCount>
    void run(const Frustum& f, VisibleSet& out, CullStats* stats) {
        if (adaptive_ && sweepFrame<kCount>(f, out, stats)) return;
        counts_ = {};
        tests_ = 0;
        uint64_t kept = 0;
        if (walkFramesLeft_ > 0) {
            // The cut lately cost more than walking (update() backed off): walk like simd-aabb.
            --walkFramesLeft_;
            walk<kCount>(planeLanes(f), out);
        } else if (const MotionFrame& motion = classifyMotion(f); motion.mode == MotionMode::Fresh) {
            // A new epoch: nothing cached can be trusted, and whether the next frame continues
            // this one's motion is unknown. Walk like simd-aabb; the cut is built on the first
            // frame of a coherent motion, from the root. (The motion frame is not copied here: in
            // general navigation every frame takes this path, and the copy read back what the
            // new epoch had just written.)
            cut_.clear();
            walk<kCount>(planeLanes(f), out);
        } else {
            if (cut_.empty()) cut_.assign(1, CutEntry{});  // the root, untrusted: refined from scratch
            Frame fr{planeLanes(f), motion, f.pose.position, {}};
            for (int p = 0; p < kPlaneCount; ++p)
                fr.bound[p] = roundedUp(double(motion.translationThreshold[p]) - double(motion.deltaD[p]));
            fr.bound[kPlaneCount] = roundedUp(motion.travelled + double(motion.insideThreshold));
            kept = update<kCount>(fr, out);
        }
        if constexpr (kCount) {
            stats->nodesVisited += counts_.tested;
            stats->planeTests += counts_.tested * kPlaneCount;
            stats->outside += counts_.outside;
            stats->inside += counts_.inside;
            stats->intersecting += counts_.tested - counts_.outside - counts_.inside;
            stats->trEarlyOuts += kept;
        }
    }

    // The translation sweep (translation_sweep.h): while the plane normals stay what they were,
    // the leaves' verdicts follow from six thresholds moving through bucketed lists, with no walk
    // and no cut. When to build, keep and drop it is the schedule's (sweep_schedule.h); it is
    // dropped at once when the normals change. Returns whether the sweep culled the frame.
    template <bool kCount>
    bool sweepFrame(const Frustum& f, VisibleSet& out, CullStats* stats) {
        const uint64_t walkCost = kVisitCost * walkVisits_;
        SweepCounts c;
        bool keep = true;
        if (sweep_.built() && !sweep_.follows(f)) sweep_.clear();
        if (sweep_.built()) {
            c = sweep_.advance(f);
            keep = schedule_.keep(*hierarchy_, c, walkCost);
        } else if (schedule_.shouldBuild(*hierarchy_, f, walkCost)) {
            c = sweep_.build(*hierarchy_, f);
            motion_.invalidate();  // the cut and the epoch start afresh when the sweep ends
            cut_.clear();
        } else {
            return false;
        }
        const std::vector<LeafRange>& ranges = sweep_.visibleRanges();
        out.assignSortedRanges(ranges.data(), ranges.data() + ranges.size());
        if constexpr (kCount) {
            // Keys compared count as nodes visited and plane tests; a crossing out of (back into)
            // a plane as an OUTSIDE (intersecting) verdict; the other outside leaves as kept
            // verdicts. The map shows every leaf's verdict, as flat-aabb's does.
            stats->nodesVisited += c.compared;
            stats->planeTests += c.compared;
            stats->outside += c.crossedOut;
            stats->intersecting += c.crossedIn;
            stats->trEarlyOuts += sweep_.outsideLeaves() - c.leavesCulled;
            if (verdicts_)
                for (uint32_t leaf = 0; leaf < hierarchy_->leafCount(); ++leaf)
                    record(hierarchy_->leafNode[leaf],
                           sweep_.outside(leaf) ? Classification::Outside : Classification::Intersecting);
        }
        if (!keep) sweep_.clear();  // this frame's verdicts are right; the next frame walks
        return true;
    }
    void forgetSweep() {
        sweep_.clear();
        schedule_.forget();
    }

    const MotionFrame& classifyMotion(const Frustum& f) {
        if (motion_.update(f).epoch >= (1u << 30)) {  // wrapped epochs would let stale entries match
            motion_ = TemporalCoherence{};
            motion_.update(f);
            cut_.clear();
        }
        return motion_.current();
    }

    // The walk is simd-aabb's own compiled loop (center_extent_walk.h) and counts in a copy of it.
    // The walk and the update each make the frame's box test as a local whose address stays in
    // the function: a test reached through a member or a reference may change with any store the
    // loop makes, and is read again at every node (5-8 % of a factory frame, measured).
    template <bool kCount>
    void walk(const PlaneLanes& lanes, VisibleSet& out) {
        if constexpr (!kCount) {
            walkCenterExtent(topology_, boxes_, lanes, out);
        } else {
            const CenterExtentTest boxTest(lanes);
            const CenterExtent* boxes = boxes_.box.data();
            auto test = [&](uint32_t i, uint8_t, uint8_t&) {
                const Classification c = boxTest.classify(boxes[i]);
                countTest(i, c);
                return c;
            };
            traverseHierarchy<false, false>(topology_, test, out, nullptr);
        }
    }

    // Goes through last frame's cut, keeping what the motion cannot have changed and retesting
    // the rest. Returns how many entries were kept.
    template <bool kCount>
    uint64_t update(const Frame& fr, VisibleSet& out) {
        next_.clear();
        ranges_.resize(hierarchy_->nodeCount() + 2);  // an entry per node at most
        RangeEmitter emitter{ranges_.data()};
        const CenterExtentTest boxTest(fr.lanes);
        const bool rebuilding = cut_.size() == 1 && cut_[0].epoch == 0;
        pendingGroup_ = false;
        // Unchanged sibling groups are tried for coarsening every kCoarsenRetry frames: their
        // parent may have come to agree with them while they kept their verdicts.
        const bool retryGroups = ++frame_ % kCoarsenRetry == 0;
        uint64_t kept = 0, changed = 0;
        for (CutEntry& e : cut_) {
            if (trusted(e, fr)) {
                ++kept;
                next_.push_back(e);
                emitter.emit(e.leafBegin, e.verdict == CutVerdict::Outside ? e.leafBegin : e.leafEnd);
                if constexpr (kCount) record(e.node, toClassification(e.verdict));
                if ((pendingGroup_ || retryGroups) && e.lastChild) {
                    coarsen<kCount>(fr, boxTest);
                    pendingGroup_ = false;
                }
                continue;
            }
            const size_t at = next_.size();
            refine<kCount>(e.node, fr, boxTest, emitter);
            changed += !(next_.size() == at + 1 && next_[at].node == e.node && next_[at].verdict == e.verdict);
        }
        const auto [first, last] = emitter.finish();
        out.assignSortedRanges(first, last);
        const size_t before = cut_.size();
        std::swap(cut_, next_);
        if (rebuilding) {
            // Building the cut from the root tested what a walk visits (and a few parents
            // coarsening tried): the cost the kept cuts that follow are held against.
            freshSize_ = cut_.size();
            walkVisits_ = tests_;
        } else if (adaptive_ && walkVisits_ > 0 && kKeptCost * kept + kTestCost * tests_ > kVisitCost * walkVisits_) {
            // Keeping this cut cost more than walking would have: walk for a while, then try a
            // new cut (the motion may have slowed down). This comes before the rebuild below: an
            // update most of whose cut changed and that cost more than a walk, rebuilt from the
            // root instead, is followed by the same again (the city's translation alternated the
            // two, 1.28-1.40x simd-aabb's time). The motion is not classified meanwhile (a
            // rotation step's classification takes arc tangents and square roots), so the next
            // try starts from a fresh epoch and trusts nothing cached before it.
            walkFramesLeft_ = walkPeriod_;
            walkPeriod_ = std::min(2 * walkPeriod_, kMaxWalkFrames);
            motion_.invalidate();
            cut_.clear();
        } else if (2 * changed > before || cut_.size() > 2 * freshSize_ + 64) {
            // Most of the cut changed (walking it cost more than a fresh walk would have), or it
            // grew far past a fresh one's size (coarsening is local): rebuilt on the next frame.
            cut_.assign(1, CutEntry{});
        }
        return kept;
    }

    static Classification toClassification(CutVerdict v) {
        return v == CutVerdict::Outside  ? Classification::Outside
               : v == CutVerdict::Inside ? Classification::Inside
                                         : Classification::Intersecting;
    }

    // Whether the motion since the entry was cached cannot have changed its verdict.
    bool trusted(CutEntry& e, const Frame& fr) const {
        const MotionFrame& m = fr.motion;
        if (e.epoch != m.epoch) return false;
        if (m.mode == MotionMode::Translation) {
            // OUTSIDE one plane, and how far a drawn leaf sticks out of its worst plane: that
            // plane's own offset (TR coherency). The margins over all planes: no plane moved
            // farther than the eye did since the entry was cached.
            // A drawn leaf is kept while it can become neither OUTSIDE nor INSIDE, so that leaves
            // that became INSIDE are found and coarsened with their siblings.
            return (e.key > fr.bound[e.keyBound]) & (e.straddle > fr.bound[e.plane]);
        }
        if (m.mode != MotionMode::Rotation) return false;
        if (e.verdict == CutVerdict::Outside && ((m.trailingPlanes >> e.plane) & 1u) && e.value > m.rotationThreshold)
            return true;
        // Every point of the box moved by at most reach * (turn since caching) against any plane.
        // The eye has not moved in a rotation epoch, so the reach is the same as when cached; it
        // is computed on first use, as most entries never meet a rotation.
        if (e.reach < 0.0f) e.reach = reachOf(e.node, fr.eye);
        const double moved = double(e.reach) * (m.rotationAngle - double(e.progress)) * (1.0 + 1e-6);
        auto holds = [&](float v) { return double(v) - moved > double(m.rotationThreshold) + std::fabs(double(v)) * 1e-6; };
        return holds(e.value) && (e.verdict != CutVerdict::Drawn || holds(e.straddle));
    }

    // Appends the cut entry for node `i` after test `t` (not INTERSECTING an inner node). Written
    // in place: an entry built aside and copied in stalls on store forwarding.
    void appendEntry(uint32_t i, const NodeTest& t, const Frame& fr) {
        const MotionFrame& m = fr.motion;
        const bool translating = m.mode == MotionMode::Translation;
        CutEntry& e = next_.emplace_back();
        e.node = i;
        e.lastChild = lastChild_[i] != 0;
        e.empty = emptyLeaf_[i] != 0;
        e.leafBegin = topology_.nodes[i].leafBegin;
        e.leafEnd = topology_.leafEnd[i];
        e.epoch = m.epoch;
        const double progress = m.mode == MotionMode::Rotation ? m.rotationAngle : m.travelled;
        e.progress = roundedDown(progress);
        e.reach = -1.0f;
        if (t.verdict == Classification::Outside) {
            e.verdict = CutVerdict::Outside;
            e.plane = static_cast<uint8_t>(t.outsidePlane);
            e.value = t.lo[t.outsidePlane] - (translating ? m.deltaD[t.outsidePlane] : 0.0f);
            e.key = e.value;
            e.keyBound = e.plane;
            e.straddle = INFINITY;
            return;
        }
        // INSIDE: the least margin inside a plane; a drawn leaf: the least margin by which it is
        // not outside one. NaN for a NaN volume, which is then never trusted.
        e.verdict = t.verdict == Classification::Inside ? CutVerdict::Inside : CutVerdict::Drawn;
        const float* v = e.verdict == CutVerdict::Inside ? t.hi : t.lo;
        float margin = -v[0];
        for (int p = 1; p < kPlaneCount; ++p) margin = std::min(margin, -v[p]);
        e.value = margin;
        e.key = roundedDown(double(margin) + progress);
        e.keyBound = kPlaneCount;
        e.straddle = INFINITY;
        e.plane = 0;
        if (e.verdict == CutVerdict::Drawn) {
            // The plane the box sticks out of the most (hi + d > 0): while it still sticks out of
            // it, the leaf is not INSIDE. (A leaf already inside them all is drawn the same; its
            // straddle is negative and it is retested when it could become OUTSIDE only.)
            int plane = 0;
            for (int p = 1; p < kPlaneCount; ++p)
                if (t.hi[p] > t.hi[plane]) plane = p;
            e.straddle = t.hi[plane] - (translating ? m.deltaD[plane] : 0.0f);
            e.plane = static_cast<uint8_t>(plane);
        }
    }

    // |c - eye| + |e| bounds the distance of every point of the box from the eye, computed in
    // double from the hierarchy's own box (the float centre/extent may miss it by an ulp).
    float reachOf(uint32_t i, const glm::dvec3& eye) const {
        const Aabb& b = hierarchy_->aabb[i];
        const glm::dvec3 lo(b.min), hi(b.max);
        return roundedUp((glm::length((lo + hi) * 0.5 - eye) + glm::length((hi - lo) * 0.5)) * (1.0 + 1e-9));
    }

    template <bool kCount>
    Classification test(uint32_t i, const CenterExtentTest& boxTest, NodeTest& t) {
        int outside;
        t.verdict = boxTest.classify(boxes_.box[i], outside, t.lo, t.hi);
        t.outsidePlane = outside ? std::countr_zero(static_cast<unsigned>(outside)) : -1;
        ++tests_;
        if constexpr (kCount) countTest(i, t.verdict);
        return t.verdict;
    }
    void countTest(uint32_t i, Classification c) {
        ++counts_.tested;
        counts_.outside += c == Classification::Outside;
        counts_.inside += c == Classification::Inside;
        record(i, c);
    }

    // Tests `n` and, while it intersects, its subtree, appending the new cut entries.
    template <bool kCount>
    void refine(uint32_t n, const Frame& fr, const CenterExtentTest& boxTest, RangeEmitter& emitter) {
        const uint32_t end = topology_.nodes[n].subtreeEnd;
        uint32_t i = n;
        NodeTest t;
        while (i < end) {
            const NodeTopology& node = topology_.nodes[i];
            const Classification c = test<kCount>(i, boxTest, t);
            if (c == Classification::Intersecting && node.subtreeEnd != i + 1) {
                ++i;
                continue;
            }
            pendingGroup_ = true;
            appendEntry(i, t, fr);
            if (c != Classification::Outside) emitter.emit(next_.back().leafBegin, next_.back().leafEnd);
            // Only the retested entry itself can complete a sibling group that changed: inside
            // the subtree, the parent just intersected.
            if (i == n && next_.back().lastChild && (c != Classification::Intersecting || next_.back().empty))
                coarsen<kCount>(fr, boxTest);
            i = node.subtreeEnd;
        }
    }

    // When next_'s last entry completes its parent's children, all with one OUTSIDE or INSIDE
    // verdict (empty leaves aside: they have nothing to draw), tests the parent and, when it
    // agrees, replaces the children by it (and goes on upwards). Called for a group with an entry
    // decided this frame, and for every group every kCoarsenRetry frames (update()).
    template <bool kCount>
    void coarsen(const Frame& fr, const CenterExtentTest& boxTest) {
        for (;;) {
            CutEntry& last = next_.back();
            if (!last.lastChild) return;
            const auto p = static_cast<uint32_t>(hierarchy_->parent[last.node]);
            const uint32_t children = childCount_[p];
            if (next_.size() < children) return;
            const size_t first = next_.size() - children;
            if (next_[first].node != p + 1) return;  // a child is refined further: not one entry each
            CutVerdict v = CutVerdict::Drawn;  // none yet
            for (size_t k = first; k < next_.size(); ++k) {
                if (next_[k].empty) continue;
                if (next_[k].verdict == CutVerdict::Drawn || (v != CutVerdict::Drawn && next_[k].verdict != v)) return;
                v = next_[k].verdict;
            }
            if (v == CutVerdict::Drawn) return;  // only empty leaves: their parent is one too
            NodeTest t;
            const Classification c = test<kCount>(p, boxTest, t);
            if (c != (v == CutVerdict::Outside ? Classification::Outside : Classification::Inside)) return;
            next_.resize(first);
            appendEntry(p, t, fr);
            if (first == 0) return;
        }
    }

    void record(uint32_t node, Classification c) {
        if (verdicts_) (*verdicts_)[node] = static_cast<uint8_t>(c);
    }

    struct Counts {
        uint64_t tested = 0, outside = 0, inside = 0;
    };

    const bool adaptive_;
    const CullHierarchy* hierarchy_ = nullptr;
    HotTopology topology_;
    CenterExtentData boxes_;
    std::vector<uint32_t> childCount_;
    std::vector<uint8_t> lastChild_, emptyLeaf_;
    std::vector<uint8_t> moved_;  // volumesChanged()'s marks, all 0 between calls
    TemporalCoherence motion_;
    RepeatedView repeat_;
    TranslationSweep sweep_;
    SweepSchedule schedule_;
    std::vector<CutEntry> cut_, next_;
    size_t freshSize_ = 0;
    bool pendingGroup_ = false;  // an entry was decided since the last group was tried
    uint64_t tests_ = 0;          // node tests this frame
    uint64_t walkVisits_ = 0;     // node visits of the last walk
    uint32_t walkFramesLeft_ = 0, walkPeriod_ = kFirstWalkFrames;
    uint32_t frame_ = 0;
    std::vector<LeafRange> ranges_;  // RangeEmitter's buffer
    Counts counts_;
    std::vector<uint8_t>* verdicts_ = nullptr;
};

}  // namespace

std::unique_ptr<Culler> makeFrontierAabbCuller(FrontierPolicy policy) {
    return std::make_unique<FrontierAabbCuller>(policy);
}

}  // namespace vfc
