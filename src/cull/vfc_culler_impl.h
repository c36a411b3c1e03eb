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
    uint8_t* cachedPlane = kPc ? st.cachedPlane.data() : nullptr;
    TrEntry* tr = kTr ? st.tr.data() : nullptr;
    const uint32_t epoch = fr.motion.epoch;
    const MotionMode mode = fr.motion.mode;
    const bool octant = kOct && fr.octantUsable;
    uint64_t planeTests = 0, coherencyHits = 0, octantUses = 0, masked = 0, trEarlyOuts = 0;

    auto test = [&](uint32_t i, uint8_t mask, uint8_t& childMask) -> Classification {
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
        const uint8_t cached = kPc ? cachedPlane[i] : kNoPlane;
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
        for (uint32_t j = 0; j < count; ++j) {
            const PlaneRecord& pl = planes[j];
            if constexpr (kMask) {
                if (mask & pl.bit) {
                    if constexpr (kCount) ++masked;
                    continue;
                }
            }
            float lo, hi;
            Kind::template extent<kNp>(data, i, pl, lo, hi);
            if constexpr (kCount) ++planeTests;
            if (lo + pl.dOut > 0.0f) {
                if constexpr (kPc) {
                    if constexpr (kCount) coherencyHits += (j == 0 && cached == pl.id) ? 1 : 0;
                    cachedPlane[i] = pl.id;
                }
                if constexpr (kTr) {
                    const float shift = mode == MotionMode::Translation ? fr.motion.deltaD[pl.id] : 0.0f;
                    tr[i] = TrEntry{lo + pl.d - shift, (epoch << 3) | pl.id};
                }
                return Classification::Outside;
            }
            // Written as !(<=) so that a NaN volume straddles rather than counts as inside.
            if (!(hi + pl.dIn <= 0.0f)) {
                straddles = true;
            } else if constexpr (kMask) {
                childMask = static_cast<uint8_t>(childMask | pl.bit);
            }
            if constexpr (kTr) {
                if (translating) {
                    const float shift = mode == MotionMode::Translation ? fr.motion.deltaD[pl.id] : 0.0f;
                    insideMargin = std::min(insideMargin, -(hi + pl.d) + shift);
                }
            }
        }
        if (straddles) return Classification::Intersecting;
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
    }
}

template <class Kind>
using VfcCullFn = void (*)(typename VfcCuller<Kind>::State&, VisibleSet&, CullStats*);

// table[counting][options]; options a kind does not allow map to nullptr.
template <class Kind, size_t... I>
constexpr std::array<std::array<VfcCullFn<Kind>, sizeof...(I)>, 2> makeVfcTable(std::index_sequence<I...>) {
    constexpr uint32_t allowed = VfcCuller<Kind>::kAllowedOptions;
    return {{{((I & ~allowed) ? nullptr : &cullWith<Kind, static_cast<uint32_t>(I) & allowed, false>)...},
             {((I & ~allowed) ? nullptr : &cullWith<Kind, static_cast<uint32_t>(I) & allowed, true>)...}}};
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
std::string VfcCuller<Kind>::spec() const {
    return formatCullerSpec(Kind::kName, options_);
}

template <class Kind>
void VfcCuller<Kind>::cullView(const Frustum& f, VisibleSet& out, CullStats* stats) {
    static constexpr auto kTable = makeVfcTable<Kind>(std::make_index_sequence<1u << kVfcOptionCount>{});
    prepareVfcFrame(f, baseOrder_, (options_ & kOctant) != 0, state_.frame);
    if (options_ & kTrCoherency) {
        state_.frame.motion = state_.motion.update(f);
        // An epoch counter that wrapped would let stale entries match: clear them instead.
        if (state_.frame.motion.epoch >= (1u << 29)) {
            std::fill(state_.tr.begin(), state_.tr.end(), TrEntry{0.0f, 0u});
            state_.motion = TemporalCoherence{};
            state_.frame.motion = state_.motion.update(f);
        }
    }
    kTable[stats ? 1 : 0][options_](state_, out, stats);
    if (stats) countVisible(*state_.topology.hierarchy, out, *stats);
}

}  // namespace vfc
