// A city for growth measurements: 16 x 16 districts of 8 x 8 blocks, each block a street and a
// sidewalk tile and 16 buildings of three instanced parts (plinth, tower, roof): 1,097,985
// hierarchy nodes. The scaling study grows and shrinks it by the number of blocks per side.
// Every leaf is a rigidly placed prototype whose box is known (direct_hierarchy.h).
#include "scene/builtin/builtin_generators.h"
#include "scene/builtin/direct_hierarchy.h"
#include "scene/builtin/mesh_builder.h"
#include "scene/builtin/rng.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <numbers>

namespace vfc {
namespace {

constexpr int kBlocks = 8, kLots = 4;  // blocks per district side, lots per block side
constexpr float kBlockPitch = 100.0f, kLotPitch = 20.0f;
constexpr float kFootprints[] = {12.0f, 15.0f, 18.0f};
constexpr float kHeights[] = {10.0f, 20.0f, 35.0f, 55.0f, 80.0f, 120.0f};
constexpr int kRoofKinds = 3;
constexpr float kPlinth = 4.0f;

}  // namespace

void makeCityScene(uint64_t seed, Scene& out) { makeCityOfBlocks(seed, kCityBlocksPerSide, out); }

void makeCityOfBlocks(uint64_t seed, int blocksPerSide, Scene& out) {
    out = Scene{};
    out.name = "city";
    out.source = "builtin:city";
    auto material = [&](const char* name, float r, float g, float b) {
        out.materials.push_back(Material{name, glm::vec4(r, g, b, 1.0f), -1});
        return static_cast<uint32_t>(out.materials.size() - 1);
    };
    const uint32_t asphalt = material("asphalt", 0.18f, 0.18f, 0.19f), pavement = material("pavement", 0.6f, 0.6f, 0.58f);
    const uint32_t facade[3] = {material("facade sand", 0.76f, 0.68f, 0.55f), material("facade glass", 0.35f, 0.48f, 0.6f),
                                material("facade brick", 0.55f, 0.28f, 0.2f)};
    const uint32_t roofMat = material("roof", 0.3f, 0.3f, 0.32f);

    DirectHierarchyWriter city(out);
    // Prototypes: one street tile; per footprint a plinth, a tower per height and a roof per
    // height and kind (the roof mesh sits on top of its tower, so all three share a transform).
    MeshBuilder street, sidewalk;
    street.box(translation({0, -0.05f, 0}), {kBlockPitch, 0.1f, kBlockPitch});
    sidewalk.box(translation({0, 0.1f, 0}), {kBlockPitch - 16.0f, 0.2f, kBlockPitch - 16.0f});
    const uint32_t streetProto = city.prototype(std::move(street), asphalt);
    const uint32_t sidewalkProto = city.prototype(std::move(sidewalk), pavement);
    constexpr int kF = std::size(kFootprints), kH = std::size(kHeights);
    uint32_t plinth[kF], tower[kF][kH][3], roof[kF][kH][kRoofKinds];
    for (int f = 0; f < kF; ++f) {
        const float w = kFootprints[f];
        MeshBuilder pb;
        pb.box(translation({0, kPlinth / 2 + 0.2f, 0}), {w, kPlinth, w});
        plinth[f] = city.prototype(std::move(pb), pavement);
        for (int hgt = 0; hgt < kH; ++hgt) {
            const float top = kPlinth + 0.2f + kHeights[hgt];
            for (int c = 0; c < 3; ++c) {
                MeshBuilder tb;
                tb.box(translation({0, (kPlinth + 0.2f + top) / 2, 0}), {0.85f * w, kHeights[hgt], 0.85f * w});
                tower[f][hgt][c] = city.prototype(std::move(tb), facade[c]);
            }
            MeshBuilder flat, pyramid, mast;
            flat.box(translation({0, top + 0.6f, 0}), {0.9f * w, 1.2f, 0.9f * w});
            pyramid.cylinder(translation({0, top, 0}) * rotationY(std::numbers::pi_v<float> / 4), 0.6f * w, 0.0f, 0.35f * w, 4);
            mast.box(translation({0, top + 1.5f, 0}), {0.4f * w, 3.0f, 0.4f * w});
            mast.cylinder(translation({0, top + 3.0f, 0}), 0.3f, 0.1f, 12.0f, 6);
            roof[f][hgt][0] = city.prototype(std::move(flat), roofMat);
            roof[f][hgt][1] = city.prototype(std::move(pyramid), roofMat);
            roof[f][hgt][2] = city.prototype(std::move(mast), roofMat);
        }
    }

    Rng rng(seed);
    const int sideBlocks = std::max(1, blocksPerSide);
    const int districts = (sideBlocks + kBlocks - 1) / kBlocks;  // the last row and column may be partial
    const size_t blocks = static_cast<size_t>(sideBlocks) * static_cast<size_t>(sideBlocks);
    city.reserve(1 + static_cast<size_t>(districts) * static_cast<size_t>(districts) + blocks * (3 + kLots * kLots * 4));
    out.transforms.reserve(blocks * (1 + kLots * kLots));
    out.drawItems.reserve(blocks * (2 + kLots * kLots * 3));
    const float half = 0.5f * kBlockPitch * static_cast<float>(sideBlocks);  // the city is centred on the origin
    const uint32_t root = city.open(-1);
    for (int dz = 0; dz < districts; ++dz)
        for (int dx = 0; dx < districts; ++dx) {
            const uint32_t district = city.open(static_cast<int32_t>(root));
            for (int bz = 0; bz < std::min(kBlocks, sideBlocks - dz * kBlocks); ++bz)
                for (int bx = 0; bx < std::min(kBlocks, sideBlocks - dx * kBlocks); ++bx) {
                    const uint32_t block = city.open(static_cast<int32_t>(district));
                    const glm::vec2 corner{-half + kBlockPitch * static_cast<float>(dx * kBlocks + bx),
                                           -half + kBlockPitch * static_cast<float>(dz * kBlocks + bz)};
                    const glm::vec2 centre = corner + glm::vec2(kBlockPitch / 2);
                    out.transforms.push_back(translation({centre.x, 0, centre.y}));
                    const auto blockXf = static_cast<uint32_t>(out.transforms.size() - 1);
                    city.leaf(static_cast<int32_t>(block), streetProto, blockXf);
                    city.leaf(static_cast<int32_t>(block), sidewalkProto, blockXf);
                    // Downtown is tall: the height class falls off with the distance to the centre.
                    const float nearness = 1.0f - std::min(1.0f, glm::length(centre) / half);
                    for (int lz = 0; lz < kLots; ++lz)
                        for (int lx = 0; lx < kLots; ++lx) {
                            const uint32_t building = city.open(static_cast<int32_t>(block));
                            const glm::vec2 lot = centre + kLotPitch * glm::vec2(static_cast<float>(lx) - 1.5f,
                                                                                 static_cast<float>(lz) - 1.5f);
                            const int f = static_cast<int>(rng.below(kF));
                            const float hv = nearness * nearness * static_cast<float>(kH) + rng.uniform(-1.5f, 1.5f);
                            const int hgt = std::clamp(static_cast<int>(hv), 0, kH - 1);
                            out.transforms.push_back(translation({lot.x, 0, lot.y}) *
                                                     rotationY(static_cast<float>(rng.below(4)) * std::numbers::pi_v<float> / 2));
                            const auto xf = static_cast<uint32_t>(out.transforms.size() - 1);
                            city.leaf(static_cast<int32_t>(building), plinth[f], xf);
                            city.leaf(static_cast<int32_t>(building), tower[f][hgt][rng.below(3)], xf);
                            city.leaf(static_cast<int32_t>(building), roof[f][hgt][rng.below(kRoofKinds)], xf);
                            city.close(building);
                        }
                    city.close(block);
                }
            city.close(district);
        }
    city.close(root);
    city.finish();

    auto view = [&](const char* name, glm::vec3 eye, glm::vec3 target) {
        Viewpoint v;
        v.name = name;
        v.pose.position = glm::dvec3(eye);
        v.pose.orientation = glm::quatLookAtRH(glm::normalize(glm::dvec3(target - eye)), glm::dvec3(0, 1, 0));
        v.farDist = 4.0 * half;
        out.viewpoints.push_back(v);
    };
    view("main street", {-half + 2.0f, 1.7f, 0.0f}, {half, 1.7f, 0.0f});
    view("overview", {-half, 400.0f, -half}, {0, 0, 0});
}

}  // namespace vfc
