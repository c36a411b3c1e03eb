#pragma once
// glTF 2.0 import (.gltf with external or embedded buffers, .glb) into a Scene, for files of any
// quality: our own reader takes the nodes out of the JSON (node_reader.h: millions of them cost
// tinygltf 600 bytes each), tinygltf 2.7 parses the rest, and our own checks (container, URIs,
// bounds, references, node graph) stand between it and every byte we read.
//
// The Scene it produces:
// - vertices/indices: each decoded primitive once (instances share it), its triangles reordered
//   into spatially coherent chunks of at most kMaxChunkTriangles (triangle_chunks.h);
// - drawItems: one per (node instance, primitive, chunk), transform = the node's world matrix;
// - materials: glTF material i is Scene material i; the last one is the default material;
// - authored: the glTF node tree of the shown scene, node for node where it can be. A childless
//   node whose mesh has exactly one drawable primitive is a leaf itself; any other node is a
//   group (nodePayload = glTF node index) with one leaf per drawable primitive of its own mesh
//   before its child nodes. A leaf stands for one primitive instance (nodePayload = its first
//   draw item) and draws all of that primitive's chunks. A childless node drawing nothing is an
//   empty leaf (payload = node index, no draw items). The scene's root node is the root; only a
//   scene with several root nodes (or none) gets a synthetic root (payload UINT32_MAX) above
//   them. So a file written by `vfcview export-gltf` comes back with the exported tree;
// - rebuilt: a SAH BVH (bvh_builder.h) over the chunks: a leaf draws one chunk, or a few small
//   ones (nodePayload = its first draw item, UINT32_MAX for inner nodes);
// - viewpoints: the perspective cameras placed by nodes.

#include "vfc/scene/scene.h"

#include <cstdint>
#include <filesystem>
#include <span>
#include <optional>
#include <string>
#include <vector>

namespace vfc {

struct GltfImportStats {
    uint32_t nodes = 0;                // glTF nodes in the file
    uint32_t meshes = 0;
    uint32_t primitives = 0;           // in all meshes, drawable or not
    uint32_t skippedPrimitives = 0;    // not triangle lists, or without POSITION
    uint64_t uniqueTriangles = 0;      // in all decoded primitives, counted once
    uint64_t instancedTriangles = 0;   // as drawn by the shown scene (= Scene::triangleCount)
    uint32_t chunks = 0;               // unique chunks over all drawn primitives
};

// Imports `file` into `out` (replaced). Returns the reason the file cannot be loaded (without
// the file name), or nothing; recoverable problems go to `warnings`. Never throws.
[[nodiscard]] std::optional<std::string> importGltf(const std::filesystem::path& file, Scene& out,
                                                    std::vector<std::string>& warnings,
                                                    GltfImportStats* stats = nullptr);
// The same for a file's bytes already in memory (the fuzzer's entry point): `file` names it in
// messages, and its folder is where external URIs are looked for.
[[nodiscard]] std::optional<std::string> importGltfBytes(const std::filesystem::path& file,
                                                         std::span<const uint8_t> bytes, Scene& out,
                                                         std::vector<std::string>& warnings,
                                                         GltfImportStats* stats = nullptr);

}  // namespace vfc
