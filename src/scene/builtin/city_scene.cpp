// A city for growth measurements: 16 x 16 districts of 8 x 8 blocks, each block a street and a
// sidewalk tile and 16 buildings of three instanced parts (plinth, tower, roof): 1,097,985
// hierarchy nodes.
// A million nodes through HierarchyBuilder would fit PCA boxes to every leaf; here every leaf is
// a rigidly placed prototype whose box is known, so the arrays are written directly in
// depth-first order and finalizeHierarchy() fills the rest.
#include "scene/builtin/builtin_generators.h"
#include "scene/builtin/mesh_builder.h"
#include "scene/builtin/rng.h"
#include "vfc/scene/hierarchy_builder.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <numbers>

namespace vfc {
namespace {

constexpr int kDistricts = 16, kBlocks = 8, kLots = 4;
constexpr float kBlockPitch = 100.0f, kLotPitch = 20.0f;
constexpr float kFootprints[] = {12.0f, 15.0f, 18.0f};
constexpr float kHeights[] = {10.0f, 20.0f, 35.0f, 55.0f, 80.0f, 120.0f};
constexpr int kRoofKinds = 3;
constexpr float kPlinth = 4.0f;

struct Prototype {
    uint32_t firstIndex, indexCount, baseVertex, material;
    Obb local;  // box of the mesh in its own space
};

class CityBuilder {
public:
    explicit CityBuilder(Scene& s) : s_(s) {}

    uint32_t prototype(MeshBuilder&& b, uint32_t material) {
        MeshData m = b.take();
        std::vector<glm::vec3> pts(m.vertices.size());
        for (size_t i = 0; i < pts.size(); ++i) pts[i] = m.vertices[i].position;
        protos_.push_back(Prototype{static_cast<uint32_t>(s_.indices.size()), static_cast<uint32_t>(m.indices.size()),
                                    static_cast<uint32_t>(s_.vertices.size()), material, obbFromAabb(aabbFromPoints(pts))});
        s_.vertices.insert(s_.vertices.end(), m.vertices.begin(), m.vertices.end());
        s_.indices.insert(s_.indices.end(), m.indices.begin(), m.indices.end());
        return static_cast<uint32_t>(protos_.size() - 1);
    }

    uint32_t open(int32_t parent) {
        const auto i = push(parent);
        h().nodePayload[i] = 0;
        return i;
    }
    void close(uint32_t group) { h().subtreeEnd[group] = h().nodeCount(); }

    // A leaf drawing prototype `p` with transform `xf` (rigid): its OBB is the prototype's box
    // moved by the transform, its AABB and sphere enclose that OBB.
    void leaf(int32_t parent, uint32_t p, uint32_t xf) {
        const uint32_t i = push(parent);
        CullHierarchy& hh = h();
        hh.subtreeEnd[i] = i + 1;
        const Prototype& pr = protos_[p];
        const glm::mat4& m = s_.transforms[xf];
        Obb o;
        o.center = glm::vec3(m * glm::vec4(pr.local.center, 1.0f));
        o.axes = glm::mat3(m) * pr.local.axes;
        const float mag = std::max({std::fabs(o.center.x), std::fabs(o.center.y), std::fabs(o.center.z)});
        o.half = pr.local.half + glm::vec3(16.0f * FLT_EPSILON * (mag + glm::length(pr.local.half)));
        hh.obb[i] = o;
        hh.aabb[i] = aabbAround(o);
        hh.sphere[i] = sphereAround(o);
        hh.nodePayload[i] = static_cast<uint32_t>(s_.drawItems.size());
        hh.leafTriangles.push_back(pr.indexCount / 3);
        s_.drawItems.push_back(DrawItem{pr.firstIndex, pr.indexCount, pr.baseVertex, pr.material, xf});
    }

    // Inner volumes bottom-up: children follow their parent, so walking backwards merges every
    // child before its parent is itself merged upwards.
    void finish() {
        CullHierarchy& hh = h();
        for (uint32_t i = hh.nodeCount(); i-- > 0;) {
            if (!hh.isLeaf(i)) hh.obb[i] = obbFromAabb(hh.aabb[i]);
            if (i == 0) break;
            const auto p = static_cast<uint32_t>(hh.parent[i]);
            hh.aabb[p].expand(hh.aabb[i]);
            hh.sphere[p] = merge(hh.sphere[p], hh.sphere[i]);
        }
        finalizeHierarchy(hh);
        SceneHierarchy& sh = s_.authored;
        sh.leafDrawBegin.resize(hh.leafCount() + 1);
        sh.leafDrawItems.resize(hh.leafCount());
        for (uint32_t l = 0; l <= hh.leafCount(); ++l) sh.leafDrawBegin[l] = l;
        for (uint32_t l = 0; l < hh.leafCount(); ++l) sh.leafDrawItems[l] = hh.nodePayload[hh.leafNode[l]];
        s_.triangleCount = hh.leafTrianglePrefix.back();
    }

    void reserve(size_t nodes) {
        CullHierarchy& hh = h();
        hh.subtreeEnd.reserve(nodes), hh.parent.reserve(nodes), hh.depth.reserve(nodes), hh.aabb.reserve(nodes);
        hh.obb.reserve(nodes), hh.sphere.reserve(nodes), hh.nodePayload.reserve(nodes);
    }

private:
    CullHierarchy& h() { return s_.authored.bvh; }
    uint32_t push(int32_t parent) {
        CullHierarchy& hh = h();
        const uint32_t i = hh.nodeCount();
        hh.subtreeEnd.push_back(i + 1);
        hh.parent.push_back(parent);
        hh.depth.push_back(parent < 0 ? 0 : static_cast<uint16_t>(hh.depth[parent] + 1));
        hh.aabb.emplace_back();
        hh.obb.emplace_back();
        hh.sphere.emplace_back();
        hh.nodePayload.push_back(0);
        return i;
    }
    Scene& s_;
    std::vector<Prototype> protos_;
};

}  // namespace

void makeCityScene(uint64_t seed, Scene& out) {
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

    CityBuilder city(out);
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
    const size_t blocks = static_cast<size_t>(kDistricts) * kDistricts * kBlocks * kBlocks;
    city.reserve(1 + kDistricts * kDistricts + blocks * (3 + kLots * kLots * 4));
    out.transforms.reserve(blocks * (1 + kLots * kLots));
    out.drawItems.reserve(blocks * (2 + kLots * kLots * 3));
    const float half = 0.5f * kBlockPitch * kDistricts * kBlocks;  // the city is centred on the origin
    const uint32_t root = city.open(-1);
    for (int dz = 0; dz < kDistricts; ++dz)
        for (int dx = 0; dx < kDistricts; ++dx) {
            const uint32_t district = city.open(static_cast<int32_t>(root));
            for (int bz = 0; bz < kBlocks; ++bz)
                for (int bx = 0; bx < kBlocks; ++bx) {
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
