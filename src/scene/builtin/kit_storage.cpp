#include "scene/builtin/factory_kit.h"

#include <numbers>

namespace vfc {
namespace {

constexpr float kHalfPi = std::numbers::pi_v<float> * 0.5f;
constexpr float kBay = 2.7f, kDepth = 1.1f, kLevel = 1.5f;

}  // namespace

int32_t FactoryKit::rack(int32_t parent, const glm::mat4& place, int bays, int levels, Rng& rng) {
    const int32_t g = a_.group(parent);
    const float height = kLevel * static_cast<float>(levels) + 0.3f;
    const uint32_t xf = a_.transform(place);
    part(g, xf, key("rack-frame", static_cast<float>(bays * 100 + levels)), pal_.rackFrame, [&](MeshBuilder& b) {
        for (int i = 0; i <= bays; ++i)
            for (float z : {-kDepth / 2, kDepth / 2})
                b.box(translation({kBay * static_cast<float>(i), height / 2, z}), {0.08f, height, 0.08f});
    });
    for (int l = 0; l < levels; ++l) {
        const float y = kLevel * static_cast<float>(l) + 0.15f;
        const uint32_t lx = a_.transform(place * translation({0, y, 0}));
        part(g, lx, key("rack-beams", static_cast<float>(bays)), pal_.rackBeam, [&](MeshBuilder& b) {
            for (float z : {-kDepth / 2, kDepth / 2})
                b.box(translation({kBay * static_cast<float>(bays) / 2, 0, z}), {kBay * static_cast<float>(bays), 0.12f, 0.06f});
        });
        for (int i = 0; i < bays; ++i) {
            const uint32_t sx = a_.transform(place * translation({kBay * (static_cast<float>(i) + 0.5f), y + 0.06f, 0}));
            // Three load kinds with the same part count, so the rack's node count never varies.
            switch (rng.below(3)) {
                case 0:
                    part(g, sx, key("load-cartons"), pal_.cardboard, [&](MeshBuilder& b) {
                        b.box(translation({0, 0.07f, 0}), {1.2f, 0.14f, 1.0f});
                        for (float x : {-0.3f, 0.3f})
                            for (float z : {-0.25f, 0.25f}) b.box(translation({x, 0.47f, z}), {0.58f, 0.66f, 0.48f});
                    });
                    break;
                case 1:
                    part(g, sx, key("load-crates"), pal_.crate, [&](MeshBuilder& b) {
                        b.box(translation({0, 0.07f, 0}), {1.2f, 0.14f, 1.0f});
                        b.box(translation({0, 0.40f, 0}), {1.2f, 0.5f, 1.0f});
                        b.box(translation({0, 0.91f, 0}), {1.2f, 0.5f, 1.0f});
                    });
                    break;
                default:
                    part(g, sx, key("load-pallet-box"), pal_.wood, [&](MeshBuilder& b) {
                        for (float z : {-0.4f, 0.0f, 0.4f}) b.box(translation({0, 0.05f, z}), {1.2f, 0.1f, 0.15f});
                        b.box(translation({0, 0.6f, 0}), {1.1f, 1.0f, 0.95f});
                    });
            }
        }
    }
    return g;
}

int32_t FactoryKit::forklift(int32_t parent, const glm::mat4& place, const Joint* motion) {
    const int32_t g = a_.group(parent);
    const uint32_t xf = a_.transform(place);
    if (motion) {
        Joint j = *motion;
        j.transform = static_cast<int32_t>(xf);
        a_.joint(j);
    }
    part(g, xf, key("forklift-chassis"), pal_.forklift, [&](MeshBuilder& b) {
        b.box(translation({0, 0.55f, 0}), {2.0f, 0.7f, 1.1f});
        b.box(translation({-0.85f, 0.95f, 0}), {0.4f, 0.6f, 1.05f});  // counterweight
        b.box(translation({-0.1f, 1.05f, 0}), {0.5f, 0.3f, 0.5f});    // seat
    });
    part(g, xf, key("forklift-guard"), pal_.robotDark, [&](MeshBuilder& b) {
        for (float x : {-0.6f, 0.5f})
            for (float z : {-0.5f, 0.5f}) b.box(translation({x, 1.5f, z}), {0.06f, 1.3f, 0.06f});
        b.box(translation({-0.05f, 2.17f, 0}), {1.2f, 0.05f, 1.06f});
    });
    part(g, xf, key("forklift-mast"), pal_.robotDark, [&](MeshBuilder& b) {
        for (float z : {-0.35f, 0.35f}) b.box(translation({1.1f, 1.3f, z}), {0.1f, 2.5f, 0.1f});
    });
    part(g, xf, key("forklift-forks"), pal_.tool, [&](MeshBuilder& b) {
        for (float z : {-0.3f, 0.3f}) b.box(translation({1.7f, 0.15f, z}), {1.1f, 0.05f, 0.12f});
        b.box(translation({1.18f, 0.5f, 0}), {0.05f, 0.7f, 0.9f});
    });
    part(g, xf, key("forklift-wheels"), pal_.tyre, [&](MeshBuilder& b) {
        for (float x : {-0.6f, 0.7f})
            for (float z : {-0.5f, 0.5f})
                b.cylinder(translation({x, 0.3f, z}) * rotationX(kHalfPi) * translation({0, -0.1f, 0}), 0.3f, 0.3f, 0.2f,
                           detail_.round);
    });
    return g;
}

}  // namespace vfc
