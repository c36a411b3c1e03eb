#include "scene/gltf/triangle_chunks.h"

#include "vfc/math/bounds.h"

#include <algorithm>
#include <cassert>

namespace vfc {

std::vector<uint32_t> chunkTriangles(std::span<const Vertex> vertices, std::span<uint32_t> indices,
                                     uint32_t maxTriangles) {
    assert(maxTriangles > 0 && indices.size() % 3 == 0);
    const auto triangles = static_cast<uint32_t>(indices.size() / 3);
    if (triangles <= maxTriangles) return {0, triangles};

    std::vector<glm::vec3> centroid(triangles);
    for (uint32_t t = 0; t < triangles; ++t)
        centroid[t] = (vertices[indices[3 * t]].position + vertices[indices[3 * t + 1]].position +
                       vertices[indices[3 * t + 2]].position) / 3.0f;
    std::vector<uint32_t> order(triangles);
    for (uint32_t t = 0; t < triangles; ++t) order[t] = t;

    // Depth-first over ranges, left before right, so that chunks come out in spatial order.
    std::vector<uint32_t> bounds{0};
    std::vector<std::pair<uint32_t, uint32_t>> stack{{0, triangles}};
    while (!stack.empty()) {
        const auto [begin, end] = stack.back();
        stack.pop_back();
        if (end - begin <= maxTriangles) {
            bounds.push_back(end);
            continue;
        }
        Aabb box;
        for (uint32_t i = begin; i < end; ++i) box.expand(centroid[order[i]]);
        const glm::vec3 size = box.max - box.min;
        const int axis = size.x >= size.y && size.x >= size.z ? 0 : (size.y >= size.z ? 1 : 2);
        // Split at a multiple of maxTriangles where possible, so chunks are full rather than
        // all just over half size.
        const uint32_t count = end - begin;
        const uint32_t chunks = (count + maxTriangles - 1) / maxTriangles;
        const uint32_t mid = begin + (chunks / 2) * (count / chunks) + std::min(chunks / 2, count % chunks);
        std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end,
                         [&](uint32_t a, uint32_t b) { return centroid[a][axis] < centroid[b][axis]; });
        stack.push_back({mid, end});
        stack.push_back({begin, mid});
    }
    std::vector<uint32_t> reordered(indices.size());
    for (uint32_t i = 0; i < triangles; ++i)
        for (int k = 0; k < 3; ++k) reordered[3 * i + k] = indices[3 * order[i] + k];
    std::copy(reordered.begin(), reordered.end(), indices.begin());
    return bounds;
}

}  // namespace vfc
