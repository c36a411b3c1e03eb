#pragma once
// The glTF file's nodes, in the compact form the importer keeps them in: what placing a node
// needs (its mesh, camera, children and local transform) and nothing else, about 50 bytes a node
// where tinygltf's Node takes about 600. Files exported node by node from plants and cities hold
// millions of them (docs/benchmarks.md, "Large glTF files"). Filled by readNodes()
// (node_reader.h), which takes the nodes out of the JSON before tinygltf parses the rest.

#include <cstdint>
#include <span>
#include <vector>

namespace vfc {

struct GltfNode {
    int32_t mesh = -1, camera = -1;  // -1: none (as tinygltf reports an absent index)
    uint32_t firstChild = 0, childCount = 0;
    uint32_t firstValue = 0;  // the transform's numbers: matrix (16), translation (3), rotation (4), scale (3),
    uint8_t transform = 0;    // those of them the node has (the bits below), in that order
};

enum GltfTransformBits : uint8_t { kHasMatrix = 1, kHasTranslation = 2, kHasRotation = 4, kHasScale = 8 };

// The numbers of one node's transform properties; empty spans for those it does not have.
struct GltfNodeTransform {
    std::span<const double> matrix, translation, rotation, scale;
};

struct GltfNodes {
    std::vector<GltfNode> nodes;
    std::vector<int32_t> children;  // GltfNode::firstChild indexes here
    std::vector<double> values;     // GltfNode::firstValue indexes here

    [[nodiscard]] size_t size() const { return nodes.size(); }
    [[nodiscard]] std::span<const int32_t> childrenOf(size_t node) const {
        const GltfNode& n = nodes[node];
        return {children.data() + n.firstChild, n.childCount};
    }
    [[nodiscard]] GltfNodeTransform transformOf(size_t node) const {
        const GltfNode& n = nodes[node];
        GltfNodeTransform t;
        const double* v = values.data() + n.firstValue;
        auto take = [&](uint8_t bit, size_t count, std::span<const double>& out) {
            if (!(n.transform & bit)) return;
            out = {v, count};
            v += count;
        };
        take(kHasMatrix, 16, t.matrix);
        take(kHasTranslation, 3, t.translation);
        take(kHasRotation, 4, t.rotation);
        take(kHasScale, 3, t.scale);
        return t;
    }
};

}  // namespace vfc
