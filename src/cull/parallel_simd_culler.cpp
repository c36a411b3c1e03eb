// Beyond the paper: simd-aabb's traversal on several threads. The hierarchy is cut at bind time
// into pieces of similar size (runs of consecutive sibling subtrees, several pieces per thread so
// that uneven visibility balances); each frame the nodes above the pieces are walked first, on
// the calling thread, and decide which pieces are visited at all; the visited pieces are walked
// in parallel (ForkJoinPool), each into its own visible set, and the sets are merged in leaf
// order. Below kMinParallelNodes the fork would cost more than it saves, and the culler walks on
// one thread; after a fork no worker joined it does so for a while too. docs/culling.md "Threads".
#include "cull/baseline_cullers.h"
#include "cull/center_extent.h"
#include "cull/fork_join_pool.h"
#include "cull/traversal.h"

#include <algorithm>

namespace vfc {
namespace {

// Hierarchies with fewer nodes are culled on one thread: a fork costs a few microseconds (about
// 2 us for 16 tasks on the project's machine), the whole cull of factory (3,735 nodes) 1.3 us.
// The value is an estimate, not yet the result of a sweep over sizes (docs/culling.md "Threads").
constexpr uint32_t kMinParallelNodes = 40000;
constexpr uint32_t kPiecesPerThread = 8;
constexpr uint32_t kMinPieceNodes = 1024;
// A fork whose pieces the caller walked alone: the workers were asleep and did not wake before the
// caller had taken every piece (on the project's virtual machine the worker first ran 5-16 ms after
// the last fork of a 7 ms bench path of city frames, 27 ms after its wake-up in a scheduler trace:
// it joined none of their forks). Such a fork only adds
// its wake-up and merge to a one-thread walk, so the next culls walk on one thread; the next cull
// that reaches two pieces after 32 of them forks again, after twice as many following each next
// unjoined fork (up to 1024), after none once one is joined. In a walkthrough's cadence (a cull
// every 15-30 ms) the workers sleep at every fork, and where they wake too late the fork is then
// tried every 15-30 s.
constexpr uint32_t kFirstOneThreadCulls = 32, kMaxOneThreadCulls = 1024;

// What one piece's walk writes, a cache line (or more) apart from the next piece's: two threads
// appending to visible sets whose vector headers share a line slowed the walk down twice over.
struct alignas(64) PieceOutput {
    VisibleSet visible;
    TraversalCounts counts;
};

class ParallelSimdAabbCuller final : public Culler {
public:
    ParallelSimdAabbCuller(ForkJoinPool& pool, ForkPolicy policy) : pool_(pool), alwaysFork_(policy == ForkPolicy::AlwaysFork) {}
    void bind(const CullHierarchy& h) override {
        // Whether workers join depends on the pieces' size too: a new hierarchy starts afresh.
        oneThreadCullsLeft_ = 0;
        oneThreadPeriod_ = kFirstOneThreadCulls;
        hierarchy_ = &h;
        topology_.build(h);
        boxes_.build(h);
        partition(h);
    }
    void invalidate() override {}
    [[nodiscard]] std::string spec() const override { return "simd-aabb-mt"; }
    void recordVerdicts(std::vector<uint8_t>* v) override { verdicts_ = v; }

private:
    // Splits the largest subtree into its children until there are enough subtrees or the
    // largest is small, then groups consecutive siblings into pieces of about the same size (a
    // node with hundreds of children would otherwise give hundreds of tiny pieces).
    void partition(const CullHierarchy& h) {
        pieces_.clear();
        pieceOf_.clear();
        if (h.nodeCount() < kMinParallelNodes) return;
        const uint32_t wanted = kPiecesPerThread * pool_.threads();
        std::vector<uint32_t> roots{0};
        auto size = [&](uint32_t n) { return h.subtreeEnd[n] - n; };
        while (roots.size() < wanted) {
            const auto largest = std::max_element(roots.begin(), roots.end(),
                                                  [&](uint32_t a, uint32_t b) { return size(a) < size(b); });
            if (size(*largest) < 2 * kMinPieceNodes || h.isLeaf(*largest)) break;
            std::vector<uint32_t> children;
            for (uint32_t c = *largest + 1; c < h.subtreeEnd[*largest]; c = h.subtreeEnd[c]) children.push_back(c);
            const auto at = roots.erase(largest);
            roots.insert(at, children.begin(), children.end());
        }
        if (roots.size() < 2) return;
        const uint64_t target = uint64_t(h.nodeCount()) / wanted + 1;
        pieceOf_.assign(h.nodeCount(), -1);
        for (size_t r = 0; r < roots.size(); ++r) {
            const bool joins = !pieces_.empty() && h.parent[roots[r]] == h.parent[roots[r - 1]] &&
                               pieces_.back().end == roots[r] && pieces_.back().end - pieces_.back().begin < target;
            if (joins) pieces_.back().end = h.subtreeEnd[roots[r]];
            else pieces_.push_back({roots[r], h.subtreeEnd[roots[r]]});
            pieceOf_[roots[r]] = static_cast<int32_t>(pieces_.size() - 1);
        }
        if (pieces_.size() < 2) {
            pieces_.clear();
            pieceOf_.clear();
            return;
        }
        pieceOut_.resize(pieces_.size());
    }

    void cullView(const Frustum& f, VisibleSet& out, CullStats* stats) override {
        if (stats) run<true>(f, out, stats);
        else run<false>(f, out, nullptr);
    }

    template <bool kCount>
    void run(const Frustum& f, VisibleSet& out, CullStats* stats) {
        const PlaneLanes lanes = planeLanes(f);
        const CenterExtentTest boxTest(lanes);
        const CenterExtent* boxes = boxes_.box.data();
        auto test = [&](uint32_t i, uint8_t, uint8_t&) { return boxTest.classify(boxes[i]); };
        const uint32_t n = hierarchy_->nodeCount();
        uint8_t* verdicts = nullptr;
        if constexpr (kCount) {
            if (verdicts_) {
                verdicts_->assign(n, kNotVisited);
                verdicts = verdicts_->data();
            }
        }
        TraversalCounts counts;
        out.clear();
        const bool oneThread = pieces_.empty() || oneThreadCullsLeft_ > 0;
        if (oneThread) {
            if (oneThreadCullsLeft_ > 0) --oneThreadCullsLeft_;
            traverseRange<false, kCount>(topology_.nodes.data(), topology_.leafEnd.data(), nullptr, 0, n, test, out,
                                         verdicts, counts);
        } else {
            // The nodes above the pieces; the subtrees of a piece the walk reaches are put aside,
            // not tested (the piece's walk tests them).
            pending_.clear();
            uint64_t putAside = 0;
            auto topTest = [&](uint32_t i, uint8_t m, uint8_t& cm) {
                const int32_t k = pieceOf_[i];
                if (k < 0) return test(i, m, cm);
                if (pending_.empty() || pending_.back() != static_cast<uint32_t>(k)) pending_.push_back(k);
                ++putAside;
                return Classification::Outside;
            };
            topOut_.clear();
            traverseRange<false, kCount>(topology_.nodes.data(), topology_.leafEnd.data(), nullptr, 0, n, topTest,
                                         topOut_, verdicts, counts);
            if constexpr (kCount) counts.outside -= putAside;  // not culled
            auto walkPiece = [&](uint32_t j) {
                const uint32_t k = pending_[j];
                PieceOutput& piece = pieceOut_[k];
                piece.visible.clear();
                piece.counts = {};
                traverseRange<false, kCount>(topology_.nodes.data(), topology_.leafEnd.data(), nullptr,
                                             pieces_[k].begin, pieces_[k].end, test, piece.visible, verdicts,
                                             piece.counts);
            };
            const auto pieces = static_cast<uint32_t>(pending_.size());
            const bool joined = pool_.forEach(pieces, walkPiece) > 0;
            if (pieces > 1 && !alwaysFork_) {  // one piece runs inline: no help was asked for
                oneThreadCullsLeft_ = joined ? 0 : oneThreadPeriod_;
                oneThreadPeriod_ = joined ? kFirstOneThreadCulls : std::min(2 * oneThreadPeriod_, kMaxOneThreadCulls);
            }
            merge(out);
            if constexpr (kCount) {
                for (uint32_t k : pending_) counts += pieceOut_[k].counts;
            }
        }
        if constexpr (kCount) {
            counts.addTo(*stats);
            stats->planeTests += stats->nodesVisited * kPlaneCount;
            countVisible(*hierarchy_, out, *stats);
        }
    }

    // The top walk's ranges and the visited pieces' (in depth-first order, each sorted and within
    // its piece's leaves), merged by their first leaf.
    void merge(VisibleSet& out) const {
        const std::vector<LeafRange>& top = topOut_.ranges();
        size_t t = 0;
        for (uint32_t k : pending_) {
            const std::vector<LeafRange>& piece = pieceOut_[k].visible.ranges();
            if (piece.empty()) continue;
            for (; t < top.size() && top[t].begin < piece.front().begin; ++t) out.addRange(top[t].begin, top[t].end);
            for (const LeafRange& r : piece) out.addRange(r.begin, r.end);
        }
        for (; t < top.size(); ++t) out.addRange(top[t].begin, top[t].end);
    }

    ForkJoinPool& pool_;
    const bool alwaysFork_;
    uint32_t oneThreadCullsLeft_ = 0, oneThreadPeriod_ = kFirstOneThreadCulls;
    const CullHierarchy* hierarchy_ = nullptr;
    HotTopology topology_;
    CenterExtentData boxes_;
    struct Piece {
        uint32_t begin, end;  // nodes: consecutive sibling subtrees
    };
    std::vector<Piece> pieces_;     // depth-first order; empty: one thread
    std::vector<int32_t> pieceOf_;  // a piece's subtree roots -> the piece, else -1
    std::vector<uint32_t> pending_;  // this frame's pieces to walk, in order
    VisibleSet topOut_;
    std::vector<PieceOutput> pieceOut_;
    std::vector<uint8_t>* verdicts_ = nullptr;
};

}  // namespace

std::unique_ptr<Culler> makeParallelSimdAabbCuller(ForkJoinPool* pool, ForkPolicy policy) {
    return std::make_unique<ParallelSimdAabbCuller>(pool ? *pool : ForkJoinPool::shared(), policy);
}

}  // namespace vfc
