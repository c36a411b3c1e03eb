#pragma once
// Keeps a scene hierarchy's volumes around parts that move (scene_animation.h). After the scene's
// transforms change, refit() recomputes the volumes of the leaves whose parts moved and of their
// ancestors, and only those, and lists which nodes changed: what a culler must update and what
// its temporal caches must forget (Culler::volumesChanged). docs/culling.md "Moving objects".
//
// Leaves: from each part's geometry in its own (local) space, fitted once here. An AABB is either
// recomputed from the transformed vertices (as tight as a fresh build, a cost per vertex) or taken
// around the transformed local box (Arvo: a cost per part, looser once the part has turned); an
// OBB and a sphere are transformed with the part (the paper's section 5: an OBB "does not have to
// be updated when the object rotates"). Ancestors: the AABB and sphere enclose the children as the
// builder's do; the OBB keeps its axes (turned with the subtree when one transform moves all of
// it) and is fitted around the children's boxes.

#include "vfc/scene/scene.h"

#include <span>
#include <vector>

namespace vfc {

enum class AabbRefit : uint8_t {
    Vertices,  // the part's vertices transformed, then boxed
    LocalBox,  // the part's local box transformed (Arvo's method)
};

// Which volumes refit() keeps (the others stay as they were: a culler that reads only AABBs needs
// only those), and how the AABBs are recomputed.
struct RefitVolumes {
    bool aabb = true, obb = true, sphere = true;
    AabbRefit aabbMethod = AabbRefit::Vertices;
};

class HierarchyRefitter {
public:
    HierarchyRefitter() = default;
    // Prepares refits of `h` (a hierarchy of `scene`) for the parts whose transform is one of
    // `moving` (ascending). Reads the scene's vertices and current transforms; keeps no reference.
    HierarchyRefitter(const Scene& scene, const SceneHierarchy& h, std::span<const uint32_t> moving);

    // Refits `bvh` (the hierarchy given above, or a copy of it) to `transforms`. Returns the nodes
    // whose volumes changed, ascending: the moved leaves and all their ancestors.
    std::span<const uint32_t> refit(std::span<const glm::mat4> transforms, CullHierarchy& bvh,
                                    const RefitVolumes& volumes = {});
    // refit() in its two halves, for timing them apart: the moved leaves from their parts, then
    // their ancestors from their children (and the hierarchy's coordinateBound).
    void refitLeaves(std::span<const glm::mat4> transforms, CullHierarchy& bvh, const RefitVolumes& volumes = {});
    std::span<const uint32_t> refitAncestors(std::span<const glm::mat4> transforms, CullHierarchy& bvh,
                                             const RefitVolumes& volumes = {});

    [[nodiscard]] std::span<const uint32_t> changedNodes() const { return changed_; }
    [[nodiscard]] size_t movingLeafCount() const { return leaves_.size(); }
    [[nodiscard]] size_t movingPointCount() const { return points_.size(); }  // what AabbRefit::Vertices transforms

private:
    // The geometry of one leaf drawn with one transform, in that transform's space.
    struct Piece {
        uint32_t transform;
        uint32_t pointBegin, pointEnd;  // into points_
        float localReach;               // the largest |coordinate| of its points; NaN when one is not finite
        Aabb box;
        Obb obb;
        Sphere sphere;
    };
    struct MovingLeaf {
        uint32_t node;
        uint32_t pieceBegin, pieceEnd;
        glm::mat3 axes;  // a leaf of several pieces keeps its built OBB's axes
    };
    struct MovingInner {
        uint32_t node;
        int32_t rigid;   // the one transform that moves its whole subtree, or -1
        glm::mat3 axes;  // its OBB's axes: in that transform's space when rigid, else in the world's
    };
    void refitLeaf(const MovingLeaf& leaf, std::span<const glm::mat4> transforms, CullHierarchy& bvh,
                   const RefitVolumes& v);
    void refitInner(const MovingInner& inner, std::span<const glm::mat4> transforms, CullHierarchy& bvh,
                    const RefitVolumes& v);

    std::vector<glm::vec3> points_;
    std::vector<Piece> pieces_;
    std::vector<MovingLeaf> leaves_;
    std::vector<MovingInner> inner_;  // children before parents
    std::vector<uint32_t> changed_;
};

}  // namespace vfc
