#include "scene/builtin/factory_kit.h"

#include "math/splitmix64.h"

#include <cstring>

namespace vfc {

FactoryKit::FactoryKit(SceneAssembler& a, const KitDetail& detail) : a_(a), detail_(detail) {
    auto m = [&](const char* name, float r, float g, float b) { return a_.material(name, glm::vec4(r, g, b, 1.0f)); };
    pal_.concrete = m("concrete floor", 0.55f, 0.55f, 0.52f);
    pal_.marking = m("floor marking", 0.95f, 0.80f, 0.10f);
    pal_.wall = m("wall cladding", 0.78f, 0.80f, 0.83f);
    pal_.roof = m("roof", 0.62f, 0.64f, 0.66f);
    pal_.steel = m("structural steel", 0.33f, 0.38f, 0.45f);
    pal_.pillar = m("pillar", 0.20f, 0.40f, 0.70f);
    pal_.lamp = m("lamp", 1.00f, 0.97f, 0.85f);
    pal_.robot = m("robot orange", 0.96f, 0.46f, 0.05f);
    pal_.robotDark = m("robot base", 0.18f, 0.18f, 0.20f);
    pal_.tool = m("tooling", 0.55f, 0.57f, 0.60f);
    pal_.conveyor = m("conveyor frame", 0.20f, 0.50f, 0.32f);
    pal_.belt = m("belt", 0.08f, 0.08f, 0.08f);
    pal_.fence = m("safety fence", 0.95f, 0.78f, 0.05f);
    pal_.cabinet = m("control cabinet", 0.72f, 0.73f, 0.75f);
    pal_.screen = m("screen", 0.10f, 0.20f, 0.35f);
    pal_.rackFrame = m("rack upright", 0.10f, 0.30f, 0.70f);
    pal_.rackBeam = m("rack beam", 0.92f, 0.42f, 0.08f);
    pal_.cardboard = m("cardboard", 0.72f, 0.56f, 0.36f);
    pal_.wood = m("pallet wood", 0.62f, 0.47f, 0.28f);
    pal_.crate = m("plastic crate", 0.15f, 0.45f, 0.75f);
    pal_.machine = m("machine body", 0.86f, 0.86f, 0.83f);
    pal_.machineAccent = m("machine accent", 0.10f, 0.55f, 0.45f);
    pal_.glass = m("glass", 0.15f, 0.22f, 0.28f);
    pal_.tyre = m("tyre", 0.05f, 0.05f, 0.05f);
    pal_.forklift = m("forklift", 0.95f, 0.70f, 0.00f);
    const float paints[6][3] = {{0.75f, 0.08f, 0.08f}, {0.10f, 0.25f, 0.65f}, {0.80f, 0.81f, 0.83f},
                                {0.95f, 0.95f, 0.95f}, {0.07f, 0.07f, 0.08f}, {0.20f, 0.45f, 0.25f}};
    for (int i = 0; i < 6; ++i) pal_.car[i] = m("car paint", paints[i][0], paints[i][1], paints[i][2]);
}

JointMotion FactoryKit::swing(float rest, float amplitude, uint64_t key) {
    SplitMix64 hash(key * 0x2545F4914F6CDD1Dull + 1);
    JointMotion m;
    m.offset = rest;
    m.amplitude = amplitude;
    m.omega = static_cast<float>(hash.uniform(0.4, 1.4));
    m.phase = static_cast<float>(hash.uniform(0.0, 6.283185307179586));
    return m;
}

std::string FactoryKit::key(std::string_view name, float size) const {
    // Exact bits of `size`, so two sizes never share a key through rounding.
    uint32_t bits = 0;
    std::memcpy(&bits, &size, sizeof bits);
    return std::string(name) + "@" + std::to_string(bits) + "/" + std::to_string(detail_.round) + "/" +
           std::to_string(detail_.sphereRings) + "/" + std::to_string(detail_.carStations) + "x" +
           std::to_string(detail_.carRing) + (detail_.extraParts ? "+" : "");
}

void FactoryKit::part(int32_t group, uint32_t xf, const std::string& meshKey, uint32_t material,
                      const std::function<void(MeshBuilder&)>& build) {
    a_.part(group, a_.mesh(meshKey, build), material, xf);
}

}  // namespace vfc
