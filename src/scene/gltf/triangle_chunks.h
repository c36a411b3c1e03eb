#pragma once
// Splits a large triangle list into spatially coherent chunks, so that a culling hierarchy has
// leaves smaller than a whole primitive: a dream-apartment wall mesh of 40k triangles is useless
// to a culler as one leaf.

#include "vfc/scene/scene.h"

#include <cstdint>
#include <span>
#include <vector>

namespace vfc {

// Chunk size used by the importer: small enough that culling removes real work, large enough
// that a draw call (~0.2-0.5 us here) stays cheap next to the triangles it draws.
inline constexpr uint32_t kMaxChunkTriangles = 2048;

// Reorders the triangles of `indices` (a triangle list into `vertices`) so that every chunk is a
// contiguous run, by recursive median splits of the triangle centroids along the longest axis
// of their bounds until a run has at most `maxTriangles`. Returns the chunk boundaries in
// triangles: chunk c is triangles [result[c], result[c + 1]). Positions must be finite.
[[nodiscard]] std::vector<uint32_t> chunkTriangles(std::span<const Vertex> vertices, std::span<uint32_t> indices,
                                                   uint32_t maxTriangles = kMaxChunkTriangles);

}  // namespace vfc
