// The scaling study's structureless scene: boxes scattered uniformly at random over a square as
// dense as the city (200 m² of ground per leaf), under a generic binary hierarchy: the leaves in
// Morton order of their centres, every inner node splitting its range in halves. It shows what
// the cullers make of a deep binary tree that nobody authored, next to the city's wide, shallow one.
#include "scene/builtin/builtin_generators.h"
#include "scene/builtin/direct_hierarchy.h"
#include "scene/builtin/mesh_builder.h"
#include "scene/builtin/rng.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vfc {
namespace {

constexpr float kGroundPerLeaf = 200.0f;  // m², as the city's blocks (100 m x 100 m, 50 leaves)

// Interleaves the low 16 bits of x and z: nearby centres get nearby codes.
uint32_t morton2(uint32_t x, uint32_t z) {
    auto spread = [](uint32_t v) {
        v &= 0xffff;
        v = (v | (v << 8)) & 0x00ff00ff;
        v = (v | (v << 4)) & 0x0f0f0f0f;
        v = (v | (v << 2)) & 0x33333333;
        return (v | (v << 1)) & 0x55555555;
    };
    return spread(x) | (spread(z) << 1);
}

// The subtree over leaves [begin, end) of `order`: a leaf, or an inner node over two halves.
void build(DirectHierarchyWriter& w, int32_t parent, const std::vector<uint32_t>& order, size_t begin, size_t end,
           uint32_t proto) {
    if (end - begin == 1) {
        w.leaf(parent, proto, order[begin]);
        return;
    }
    const uint32_t node = w.open(parent);
    const size_t mid = begin + (end - begin) / 2;
    build(w, static_cast<int32_t>(node), order, begin, mid, proto);
    build(w, static_cast<int32_t>(node), order, mid, end, proto);
    w.close(node);
}

}  // namespace

void makeRandomBoxesScene(uint64_t seed, uint32_t leaves, Scene& out) {
    out = Scene{};
    out.name = "random-boxes";
    out.source = "builtin:random-boxes";
    out.materials.push_back(Material{"box", glm::vec4(0.6f, 0.55f, 0.5f, 1.0f), -1});
    const uint32_t n = std::max<uint32_t>(1, leaves);
    DirectHierarchyWriter w(out);
    MeshBuilder cube;
    cube.box(translation({0, 0.5f, 0}), {1, 1, 1});  // standing on y = 0
    const uint32_t proto = w.prototype(std::move(cube), 0);

    const float half = 0.5f * std::sqrt(kGroundPerLeaf * static_cast<float>(n));
    Rng rng(seed);
    out.transforms.reserve(n);
    std::vector<uint32_t> code(n);
    for (uint32_t i = 0; i < n; ++i) {
        const float x = rng.uniform(-half, half), z = rng.uniform(-half, half);
        const glm::vec3 size{rng.uniform(2.0f, 14.0f), rng.uniform(2.0f, 60.0f), rng.uniform(2.0f, 14.0f)};
        const float angle = rng.uniform(0.0f, std::numbers::pi_v<float>);
        out.transforms.push_back(translation({x, 0, z}) * rotationY(angle) * glm::scale(glm::mat4(1.0f), size));
        const auto cell = [&](float v) { return static_cast<uint32_t>((v + half) / (2.0f * half) * 65535.0f); };
        code[i] = morton2(cell(x), cell(z));
    }
    std::vector<uint32_t> order(n);
    for (uint32_t i = 0; i < n; ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return code[a] < code[b]; });

    w.reserve(2 * static_cast<size_t>(n) - 1);
    out.drawItems.reserve(n);
    if (n == 1) {
        // A hierarchy is a root with leaves below it: one box still gets its root.
        const uint32_t root = w.open(-1);
        w.leaf(static_cast<int32_t>(root), proto, 0);
        w.close(root);
    } else {
        build(w, -1, order, 0, n, proto);
    }
    w.finish();

    Viewpoint v;
    v.name = "corner";
    const glm::vec3 eye{-half, 30.0f, -half}, target{0, 0, 0};
    v.pose.position = glm::dvec3(eye);
    v.pose.orientation = glm::quatLookAtRH(glm::normalize(glm::dvec3(target - eye)), glm::dvec3(0, 1, 0));
    v.farDist = 4.0 * half;
    out.viewpoints.push_back(v);
}

}  // namespace vfc
