#pragma once
// The instantiated part of VfcCuller: the node test for one combination of options, and the
// dispatch table over all combinations. Included by one .cpp per BV kind.

#include "cull/vfc_culler.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace vfc {

template <class Kind, uint32_t kOpts, bool kCount>
void cullWith(typename VfcCuller<Kind>::State& st, VisibleSet& out, CullStats* stats) {
    constexpr bool kPc = (kOpts & kPlaneCoherency) != 0;
    constexpr bool kOct = (kOpts & kOctant) != 0;
    constexpr bool kMask = (kOpts & kMasking) != 0;
    constexpr bool kTr = (kOpts & kTrCoherency) != 0;
    constexpr bool kNp = (kOpts & kPrecomputedNp) != 0;
    const VfcFrame& fr = st.frame;
    const typename Kind::Data& data = st.data;
    // Section 5's variants (docs/culling.md "Section 5's variants"); `io` only reorders the planes.
    constexpr bool kNf = (kOpts & kNearFarPair) != 0;
    constexpr bool kIc = (kOpts & kIntersectCache) != 0;
    constexpr bool kCone = (kOpts & kViewCone) != 0;
    constexpr bool kReadCache = kPc || kIc;  // the per-node plane slot: pc's rejecting plane, ic's straddled one
    uint8_t* cachedPlane = kReadCache ? st.cachedPlane.data() : nullptr;
    TrEntry* tr = kTr ? st.tr.data() : nullptr;
    const uint32_t epoch = fr.motion.epoch;
    const MotionMode mode = fr.motion.mode;
    const bool octant = kOct && fr.octantUsable;
    uint64_t planeTests = 0, coherencyHits = 0, octantUses = 0, masked = 0, trEarlyOuts = 0;
    uint64_t pairedPlanes = 0, coneRejects = 0;

    // Forced inline: the node test is the traversal's inner loop, and with every option on it grows
    // past GCC's inlining limits (a call per node, its captures through memory: 20-30 % slower).
    auto test = [&](uint32_t i, uint8_t mask, uint8_t& childMask) __attribute__((always_inline)) -> Classification {
        if constexpr (kTr) {
            const TrEntry e = tr[i];
            if ((e.epochPlane >> 3) == epoch) {
                const uint32_t p = e.epochPlane & 7u;
                if (p == kTrInside) {
                    if (mode == MotionMode::Translation &&
                        e.distance - fr.motion.maxDeltaD > fr.motion.insideThreshold) {
                        if constexpr (kCount) ++trEarlyOuts;
                        return Classification::Inside;
                    }
                } else {
                    const bool still =
                        mode == MotionMode::Translation
                            ? e.distance + fr.motion.deltaD[p] > fr.motion.translationThreshold[p]
                            : (mode == MotionMode::Rotation && ((fr.motion.trailingPlanes >> p) & 1u) &&
                               e.distance > fr.motion.rotationThreshold);
                    if (still) {
                        if constexpr (kCount) ++trEarlyOuts;
                        return Classification::Outside;
                    }
                }
            }
        }
        if constexpr (kCone) {
            const glm::vec4 s = Kind::boundingSphere(data, i);
            const ConeFrame& cone = fr.cone;
            const glm::vec3 v = glm::vec3(s) - cone.apex;
            const float along = glm::dot(v, cone.axis);
            const float fromAxis = glm::length(glm::cross(v, cone.axis));
            if (fromAxis * cone.cosHalf - along * cone.sinHalf > s.w + cone.slack) {
                if constexpr (kCount) ++coneRejects;
                return Classification::Outside;
            }
        }
        const uint8_t cached = kReadCache ? cachedPlane[i] : kNoPlane;
        const PlaneRecord* planes = fr.ordered[cached].data();
        uint32_t count = kPlaneCount;
        if constexpr (kOct) {
            if (octant) {
                const glm::vec4 s = Kind::boundingSphere(data, i);
                const OctantFrame& oc = fr.octant;
                const glm::vec3 rel = glm::vec3(s) - oc.center;
                const float x = glm::dot(rel, oc.rightAxis);
                const float y = glm::dot(rel, oc.upAxis);
                const float z = glm::dot(rel, oc.forwardAxis);
                // Valid only when the BV cannot reach an inner plane (see OctantFrame::radiusSlope).
                const bool applies = !Kind::kOctantNeedsRadiusCheck ||
                                     (s.w <= oc.halfDepth && s.w <= oc.radiusSlope * (oc.midDepth + z));
                if (applies) {
                    const uint32_t o = (x >= 0 ? 1u : 0u) | (y >= 0 ? 2u : 0u) | (z > 0 ? 4u : 0u);
                    planes = fr.octantOrdered[o][cached].data();
                    count = fr.octantCount[o][cached];
                    if constexpr (kCount) ++octantUses;
                }
            }
        }
        bool straddles = false;
        // TR: the least inside margin over the planes (normalized by each plane's deltaD), for
        // caching an INSIDE verdict; only when all six planes were tested.
        float insideMargin = INFINITY;
        const bool translating = kTr && mode != MotionMode::Rotation;
        // `ic`: the straddled plane the volume is nearest to leaving by, and how near.
        uint8_t nearestExit = kNoPlane;
        float nearestExitDistance = -INFINITY;
        // One plane's verdict from the volume's range [lo, hi] along its normal; true: OUTSIDE.
        auto outsidePlane = [&](const PlaneRecord& pl, float lo, float hi, bool first) __attribute__((always_inline)) {
            if (lo + pl.dOut > 0.0f) {
                if constexpr (kCount) coherencyHits += (first && cached == pl.id) ? 1 : 0;
                if constexpr (kPc) cachedPlane[i] = pl.id;
                if constexpr (kTr) {
                    const float shift = mode == MotionMode::Translation ? fr.motion.deltaD[pl.id] : 0.0f;
                    tr[i] = TrEntry{lo + pl.d - shift, (epoch << 3) | pl.id};
                }
                return true;
            }
            // Written as !(<=) so that a NaN volume straddles rather than counts as inside.
            if (!(hi + pl.dIn <= 0.0f)) {
                straddles = true;
                if constexpr (kIc) {
                    if (lo + pl.dOut > nearestExitDistance) {
                        nearestExitDistance = lo + pl.dOut;
                        nearestExit = pl.id;
                    }
                }
            } else if constexpr (kMask) {
                childMask = static_cast<uint8_t>(childMask | pl.bit);
            }
            if constexpr (kTr) {
                if (translating) {
                    const float shift = mode == MotionMode::Translation ? fr.motion.deltaD[pl.id] : 0.0f;
                    insideMargin = std::min(insideMargin, -(hi + pl.d) + shift);
                }
            }
            return false;
        };
        // `nf` pairs near and far only when the list holds both (not under the octant test).
        const bool pairing = kNf && count == kPlaneCount;
        bool pairDone = false;
        for (uint32_t j = 0; j < count; ++j) {
            const PlaneRecord& pl = planes[j];
            if constexpr (kMask) {
                if (mask & pl.bit) {
                    if constexpr (kCount) ++masked;
                    continue;
                }
            }
            const bool pairs = pairing && pl.id >= kNear;
            if (pairs && pairDone) continue;  // its partner answered for it
            float lo, hi;
            Kind::template extent<kNp>(data, i, pl, lo, hi);
            if constexpr (kCount) ++planeTests;
            if (outsidePlane(pl, lo, hi, j == 0)) return Classification::Outside;
            if (pairs) {
                // Near and far normals are exact negatives (frustum.cpp), so the partner's range is
                // [-hi, -lo] bit for bit: the same verdict as its own extent, without computing it.
                pairDone = true;
                const PlaneRecord& partner = fr.byId[pl.id ^ 1u];  // kNear = 4, kFar = 5
                if (!kMask || !(mask & partner.bit)) {
                    if constexpr (kCount) ++pairedPlanes;
                    if (outsidePlane(partner, -hi, -lo, false)) return Classification::Outside;
                }
            }
        }
        if (straddles) {
            if constexpr (kIc) cachedPlane[i] = nearestExit;
            return Classification::Intersecting;
        }
        if constexpr (kTr) {
            // Every plane tested (none masked, not the octant shortcut): the margin covers them all.
            if (translating && count == kPlaneCount && (!kMask || mask == 0))
                tr[i] = TrEntry{insideMargin, (epoch << 3) | kTrInside};
        }
        return Classification::Inside;
    };
    traverseHierarchy<kMask, kCount>(st.topology, test, out, stats);
    if constexpr (kCount) {
        stats->planeTests += planeTests;
        stats->coherencyHits += coherencyHits;
        stats->octantUses += octantUses;
        stats->maskedPlanes += masked;
        stats->trEarlyOuts += trEarlyOuts;
        stats->pairedPlanes += pairedPlanes;
        stats->coneRejects += coneRejects;
    }
}

template <class Kind>
using VfcCullFn = void (*)(typename VfcCuller<Kind>::State&, VisibleSet&, CullStats*);

// table[counting][options]: one instantiation per combination of the options that change the node
// test; `io` (the order only) and options a kind does not allow map to nullptr.
template <class Kind, bool kCount, size_t... I>
constexpr std::array<VfcCullFn<Kind>, sizeof...(I)> makeVfcRow(std::index_sequence<I...>) {
    constexpr uint32_t compiled = VfcCuller<Kind>::kAllowedOptions & ~kIndexOrder;
    return {((I & ~compiled) ? nullptr : &cullWith<Kind, static_cast<uint32_t>(I), kCount>)...};
}
template <class Kind>
constexpr auto makeVfcTable() {
    constexpr auto all = std::make_index_sequence<1u << kVfcOptionCount>{};
    using Row = decltype(makeVfcRow<Kind, false>(all));
    return std::array<Row, 2>{{makeVfcRow<Kind, false>(all), makeVfcRow<Kind, true>(all)}};
}

template <class Kind>
VfcCuller<Kind>::VfcCuller(uint32_t options) : options_(options & kAllowedOptions) {}

template <class Kind>
void VfcCuller<Kind>::bind(const CullHierarchy& h) {
    state_.topology.build(h);
    state_.data.build(h);
    state_.cachedPlane.assign(h.nodeCount(), kNoPlane);
    state_.tr.assign(h.nodeCount(), TrEntry{0.0f, 0u});
    state_.motion.invalidate();
}

template <class Kind>
void VfcCuller<Kind>::invalidate() {
    std::fill(state_.cachedPlane.begin(), state_.cachedPlane.end(), kNoPlane);
    state_.motion.invalidate();
}

template <class Kind>
void VfcCuller<Kind>::volumesChanged(const CullHierarchy& h, std::span<const uint32_t> changed) {
    // The k-DOPs derive every node's slabs from the leaves' boxes in one pass: rebuilt whole.
    if constexpr (requires { state_.data.update(h, changed); }) state_.data.update(h, changed);
    else state_.data.build(h);
    // A moved node's cached verdict and rejecting plane say nothing of where it is now; every
    // other node's still hold (the camera's motion epoch goes on).
    for (const uint32_t i : changed) {
        state_.cachedPlane[i] = kNoPlane;
        state_.tr[i] = TrEntry{0.0f, 0u};
    }
}

template <class Kind>
std::string VfcCuller<Kind>::spec() const {
    return formatCullerSpec(Kind::kName, options_);
}

template <class Kind>
void VfcCuller<Kind>::cullView(const Frustum& f, VisibleSet& out, CullStats* stats) {
    static constexpr auto kTable = makeVfcTable<Kind>();
    prepareVfcFrame(f, (options_ & kIndexOrder) ? kIndexPlaneOrder : baseOrder_, (options_ & kOctant) != 0,
                    state_.frame);
    uint32_t compiled = options_ & ~kIndexOrder;
    if (options_ & kViewCone) {
        state_.frame.cone = prepareConeFrame(f);
        if (!state_.frame.cone.usable) compiled &= ~kViewCone;  // this frame runs without the pre-test
    }
    // A kind with per-frame tables of its own (the k-DOPs' n/p selection).
    if constexpr (requires { state_.data.prepareFrame(f); }) state_.data.prepareFrame(f);
    if (options_ & kTrCoherency) {
        state_.frame.motion = state_.motion.update(f);
        // An epoch counter that wrapped would let stale entries match: clear them instead.
        if (state_.frame.motion.epoch >= (1u << 29)) {
            std::fill(state_.tr.begin(), state_.tr.end(), TrEntry{0.0f, 0u});
            state_.motion = TemporalCoherence{};
            state_.frame.motion = state_.motion.update(f);
        }
    }
    kTable[stats ? 1 : 0][compiled](state_, out, stats);
    if (stats) countVisible(*state_.topology.hierarchy, out, *stats);
}

}  // namespace vfc
