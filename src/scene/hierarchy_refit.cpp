#include "vfc/scene/hierarchy_refit.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vfc {
namespace {

constexpr int32_t kMixed = -2;  // a subtree moved by more than one transform
constexpr int32_t kNone = -1;   // a subtree with nothing to draw

// The refit's guard against a non-finite result: a piece whose local reach r and matrix entries e
// give 4 (e + 1) r >= this is given NaN volumes outright; below it a transformed coordinate may
// still overflow (through a huge translation), but only to +-inf, which the box's isFinite check
// catches. Either way the leaf is never culled.
constexpr float kNoOverflow = 1e37f;

// The largest |entry| of `m`, NaN if one is not finite (comparisons with it then fail).
float largestEntry(const glm::mat4& m) {
    float e = 0.0f;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) {
            const float a = std::fabs(m[c][r]);
            if (!(a <= std::numeric_limits<float>::max())) return std::numeric_limits<float>::quiet_NaN();
            e = std::max(e, a);
        }
    return e;
}

// Orthonormal axes along the images of `axes` under the linear part of `m` (Gram-Schmidt).
glm::mat3 turnedAxes(const glm::mat4& m, const glm::mat3& axes) {
    const glm::mat3 l{m};
    const glm::vec3 a0 = glm::normalize(l * axes[0]);
    const glm::vec3 a1 = glm::normalize(l * axes[1] - glm::dot(l * axes[1], a0) * a0);
    const glm::mat3 out{a0, a1, glm::cross(a0, a1)};
    return std::isfinite(out[2].x) && std::isfinite(out[2].y) && std::isfinite(out[2].z) ? out : glm::mat3(1.0f);
}

}  // namespace

HierarchyRefitter::HierarchyRefitter(const Scene& scene, const SceneHierarchy& h, std::span<const uint32_t> moving) {
    const CullHierarchy& bvh = h.bvh;
    const uint32_t n = bvh.nodeCount();
    auto isMoving = [&](uint32_t transform) { return std::binary_search(moving.begin(), moving.end(), transform); };
    // The transform that moves each subtree: bottom-up, a leaf's is its items' one transform, an
    // inner node's its children's when they agree.
    std::vector<int32_t> subtreeTransform(n, kNone);
    std::vector<uint8_t> moves(n, 0);
    for (uint32_t l = 0; l < bvh.leafCount(); ++l) {
        const uint32_t node = bvh.leafNode[l];
        int32_t t = kNone;
        for (uint32_t k = h.leafDrawBegin[l]; k < h.leafDrawBegin[l + 1]; ++k) {
            const uint32_t xf = scene.drawItems[h.leafDrawItems[k]].transform;
            t = (t == kNone || t == static_cast<int32_t>(xf)) ? static_cast<int32_t>(xf) : kMixed;
            moves[node] |= isMoving(xf) ? 1 : 0;
        }
        subtreeTransform[node] = t;
    }
    for (uint32_t i = n; i-- > 1;) {
        const auto p = static_cast<uint32_t>(bvh.parent[i]);
        moves[p] |= moves[i];
        const int32_t c = subtreeTransform[i], pt = subtreeTransform[p];
        if (c == kNone) continue;
        subtreeTransform[p] = (pt == kNone || pt == c) ? c : kMixed;
    }
    // The moving leaves' pieces: their items' referenced vertices, grouped by transform.
    std::vector<uint32_t> refs;
    for (uint32_t l = 0; l < bvh.leafCount(); ++l) {
        const uint32_t node = bvh.leafNode[l];
        if (!moves[node]) continue;
        MovingLeaf leaf{node, static_cast<uint32_t>(pieces_.size()), 0, bvh.obb[node].axes};
        std::vector<uint32_t> transforms;
        for (uint32_t k = h.leafDrawBegin[l]; k < h.leafDrawBegin[l + 1]; ++k)
            transforms.push_back(scene.drawItems[h.leafDrawItems[k]].transform);
        std::sort(transforms.begin(), transforms.end());
        transforms.erase(std::unique(transforms.begin(), transforms.end()), transforms.end());
        for (const uint32_t xf : transforms) {
            refs.clear();
            for (uint32_t k = h.leafDrawBegin[l]; k < h.leafDrawBegin[l + 1]; ++k) {
                const DrawItem& d = scene.drawItems[h.leafDrawItems[k]];
                if (d.transform != xf) continue;
                for (uint32_t i = 0; i < d.indexCount; ++i) refs.push_back(d.baseVertex + scene.indices[d.firstIndex + i]);
            }
            std::sort(refs.begin(), refs.end());
            refs.erase(std::unique(refs.begin(), refs.end()), refs.end());
            Piece piece{xf, static_cast<uint32_t>(points_.size()), 0, 0.0f, {}, {}, {}};
            for (const uint32_t v : refs) points_.push_back(scene.vertices[v].position);
            piece.pointEnd = static_cast<uint32_t>(points_.size());
            const std::span<const glm::vec3> local(points_.data() + piece.pointBegin, piece.pointEnd - piece.pointBegin);
            piece.box = aabbFromPoints(local);
            // Read off the box (NaN when a vertex is not finite): NaN keeps the leaf never culled.
            piece.localReach = !isFinite(piece.box) ? std::numeric_limits<float>::quiet_NaN()
                               : piece.box.empty()  ? 0.0f
                                                    : largestAbsCoordinate(piece.box);
            piece.obb = obbFromPoints(local);
            piece.sphere = sphereFromPoints(local);
            pieces_.push_back(piece);
        }
        leaf.pieceEnd = static_cast<uint32_t>(pieces_.size());
        leaves_.push_back(leaf);
    }
    // The moving leaves' ancestors, children first; a rigid one keeps its axes in its transform's
    // space, so that they turn with it.
    for (uint32_t i = n; i-- > 0;) {
        if (!moves[i] || bvh.isLeaf(i)) continue;
        MovingInner inner{i, subtreeTransform[i] >= 0 ? subtreeTransform[i] : -1, bvh.obb[i].axes};
        if (inner.rigid >= 0) {
            const glm::mat3 toLocal = glm::inverse(glm::mat3(scene.transforms[static_cast<size_t>(inner.rigid)]));
            inner.axes = turnedAxes(glm::mat4(toLocal), bvh.obb[i].axes);
        }
        inner_.push_back(inner);
    }
    for (uint32_t i = 0; i < n; ++i)
        if (moves[i]) changed_.push_back(i);
}

void HierarchyRefitter::refitLeaf(const MovingLeaf& leaf, std::span<const glm::mat4> transforms, CullHierarchy& bvh,
                                  const RefitVolumes& v) {
    constexpr float nan = std::numeric_limits<float>::quiet_NaN();
    const uint32_t i = leaf.node;
    Aabb box;
    Sphere sphere;
    ObbInAxes pieces(leaf.axes);
    // A piece whose geometry or transform is not finite makes the leaf's volume NaN, as the
    // builder does: where it is cannot be known, so it is never culled (and poisons the ancestors).
    bool badBox = false, badObb = false, badSphere = false;
    const bool single = leaf.pieceEnd - leaf.pieceBegin == 1;
    for (uint32_t k = leaf.pieceBegin; k < leaf.pieceEnd; ++k) {
        const Piece& piece = pieces_[k];
        const glm::mat4& m = transforms[piece.transform];
        if (v.aabb) {
            Aabb b;
            if (v.aabbMethod == AabbRefit::LocalBox) {
                b = transformAabb(m, piece.box);
            } else {
                // The expression the scene assembler fits its leaves with: the same bits at rest.
                // Aabb::expand passes over a NaN coordinate, so finiteness is settled per piece
                // instead of per point: finite local points through a finite matrix whose entries
                // cannot overflow them give finite points.
                // Min and max from the first point on, without Aabb::expand's emptiness test per
                // point: the same bits for finite points, and a loop without a branch.
                if (piece.pointEnd > piece.pointBegin) {
                    glm::vec3 lo{m * glm::vec4(points_[piece.pointBegin], 1.0f)}, hi = lo;
                    for (uint32_t p = piece.pointBegin + 1; p < piece.pointEnd; ++p) {
                        const glm::vec3 q{m * glm::vec4(points_[p], 1.0f)};
                        lo = glm::min(lo, q);
                        hi = glm::max(hi, q);
                    }
                    b = Aabb{lo, hi};
                }
                if (!(piece.localReach < kNoOverflow / (4.0f * (largestEntry(m) + 1.0f))))
                    b = Aabb{glm::vec3(nan), glm::vec3(nan)};
            }
            if (isFinite(b)) box.expand(b);
            else badBox = true;
        }
        if (v.sphere) {
            const Sphere s = transformSphere(m, piece.sphere);
            if (isFinite(s)) sphere = merge(sphere, s);
            else badSphere = true;
        }
        if (v.obb) {
            const Obb o = transformObb(m, piece.obb);
            if (!isFinite(o)) badObb = true;
            else if (single) bvh.obb[i] = o;
            else pieces.add(o);
        }
    }
    if (v.aabb) bvh.aabb[i] = badBox ? Aabb{glm::vec3(nan), glm::vec3(nan)} : box;
    if (v.sphere) bvh.sphere[i] = badSphere ? Sphere{glm::vec3(nan), nan} : sphere;
    if (v.obb) {
        if (badObb) bvh.obb[i] = Obb{glm::vec3(nan), glm::mat3(1.0f), glm::vec3(nan)};
        else if (!single) bvh.obb[i] = pieces.result();
    }
}

void HierarchyRefitter::refitInner(const MovingInner& inner, std::span<const glm::mat4> transforms,
                                   CullHierarchy& bvh, const RefitVolumes& v) {
    const uint32_t i = inner.node;
    Aabb box;
    Sphere sphere;
    bool poisoned = false;
    // The axes only when OBBs are refit: an AABB-only refit (the bench's AABB rows) pays nothing for them.
    const bool turned = v.obb && inner.rigid >= 0;
    ObbInAxes obb(turned ? turnedAxes(transforms[static_cast<size_t>(inner.rigid)], inner.axes) : inner.axes);
    // Like HierarchyBuilder::build: empty children add nothing, a non-finite one poisons.
    for (uint32_t c = i + 1; c < bvh.subtreeEnd[i]; c = bvh.subtreeEnd[c]) {
        if ((v.aabb && !isFinite(bvh.aabb[c])) || (v.sphere && !isFinite(bvh.sphere[c])) ||
            (v.obb && !isFinite(bvh.obb[c]))) {
            poisoned = true;
            continue;
        }
        if (v.aabb) box.expand(bvh.aabb[c]);
        if (v.sphere) sphere = merge(sphere, bvh.sphere[c]);
        if (v.obb) obb.add(bvh.obb[c]);
    }
    constexpr float nan = std::numeric_limits<float>::quiet_NaN();
    if (v.aabb) bvh.aabb[i] = poisoned ? Aabb{glm::vec3(nan), glm::vec3(nan)} : box;
    if (v.sphere) bvh.sphere[i] = poisoned ? Sphere{glm::vec3(nan), nan} : sphere;
    if (v.obb) bvh.obb[i] = poisoned ? Obb{glm::vec3(nan), glm::mat3(1.0f), glm::vec3(nan)} : obb.result();
}

std::span<const uint32_t> HierarchyRefitter::refit(std::span<const glm::mat4> transforms, CullHierarchy& bvh,
                                                   const RefitVolumes& volumes) {
    refitLeaves(transforms, bvh, volumes);
    return refitAncestors(transforms, bvh, volumes);
}

void HierarchyRefitter::refitLeaves(std::span<const glm::mat4> transforms, CullHierarchy& bvh,
                                    const RefitVolumes& volumes) {
    for (const MovingLeaf& leaf : leaves_) refitLeaf(leaf, transforms, bvh, volumes);
}

std::span<const uint32_t> HierarchyRefitter::refitAncestors(std::span<const glm::mat4> transforms, CullHierarchy& bvh,
                                                            const RefitVolumes& volumes) {
    for (const MovingInner& inner : inner_) refitInner(inner, transforms, bvh, volumes);
    // A frustum must be made with a coordinateBound at least the hierarchy's (culler.h); here the
    // bound only grows, by what the moved volumes reach.
    float bound = bvh.coordinateBound;
    for (const uint32_t i : changed_) {
        if (volumes.aabb) bound = std::max(bound, largestAbsCoordinate(bvh.aabb[i]));
        if (volumes.obb && isFinite(bvh.obb[i])) bound = std::max(bound, largestAbsCoordinate(aabbAround(bvh.obb[i])));
        if (volumes.sphere && isFinite(bvh.sphere[i]))
            bound = std::max(bound, largestAbsCoordinate(aabbAround(bvh.sphere[i])));
    }
    bvh.coordinateBound = bound;
    return changed_;
}

}  // namespace vfc
