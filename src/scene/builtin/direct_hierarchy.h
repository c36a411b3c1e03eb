#pragma once
// Writes a scene's hierarchy arrays directly, in depth-first order, for generated scenes whose
// leaves are placed prototypes with known boxes (the city, the scaling study's random boxes).
// A million leaves through HierarchyBuilder would fit PCA boxes to every leaf; here each leaf's
// box is its prototype's box moved by the leaf's transform, and finish() merges the inner volumes
// and calls finalizeHierarchy().

#include "vfc/scene/scene.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace vfc {

class MeshBuilder;

class DirectHierarchyWriter {
public:
    explicit DirectHierarchyWriter(Scene& s) : s_(s) {}

    // Appends the mesh to the scene's buffers; returns the prototype's index for leaf().
    uint32_t prototype(MeshBuilder&& mesh, uint32_t material);

    // An inner node under `parent` (-1: the root); close() it after its last child.
    uint32_t open(int32_t parent);
    void close(uint32_t group);

    // A leaf drawing prototype `p` with the scene's transform `xf`, which may rotate, translate and
    // scale along the prototype's box axes (no shear): the leaf's OBB is the prototype's box moved
    // by it, its AABB and sphere enclose that OBB.
    void leaf(int32_t parent, uint32_t p, uint32_t xf);

    // Inner volumes bottom-up, the leaf tables, the triangle count.
    void finish();

    void reserve(size_t nodes);

private:
    struct Prototype {
        uint32_t firstIndex, indexCount, baseVertex, material;
        Obb local;  // box of the mesh in its own space
    };
    CullHierarchy& h() { return s_.authored.bvh; }
    uint32_t push(int32_t parent);

    Scene& s_;
    std::vector<Prototype> protos_;
};

}  // namespace vfc
