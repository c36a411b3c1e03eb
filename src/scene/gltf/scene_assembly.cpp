#include "scene/gltf/scene_assembly.h"

#include "scene/gltf/bvh_builder.h"
#include "scene/gltf/camera_import.h"
#include "scene/gltf/in_parallel.h"
#include "scene/gltf/model_validation.h"
#include "scene/gltf/node_transform.h"
#include "scene/gltf/triangle_chunks.h"
#include "scene/huge_pages.h"
#include "vfc/scene/hierarchy_builder.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

namespace vfc {
namespace {

using std::to_string;

// The largest |m_r0 x| + |m_r1 y| + |m_r2 z| + |m_r3| over the rows r = 0..2: the scale at which a
// float evaluation of m * (x, y, z, 1) rounds, whatever the size of the result.
float transformTerms(const glm::mat4& m, const glm::vec3& p) {
    float most = 0.0f;
    for (int r = 0; r < 3; ++r)
        most = std::max(most, std::abs(m[0][r] * p.x) + std::abs(m[1][r] * p.y) + std::abs(m[2][r] * p.z) + std::abs(m[3][r]));
    return most;
}

struct LeafVolumes {
    Aabb aabb;
    Obb obb;
    Sphere sphere;
};

// The volumes of points transformed here, grown to hold them where a GPU draws them. The CPU and
// the vertex shader both evaluate m * p in float, each within 4 units of 2^-24 of the terms'
// magnitude of the exact value (in any order, fused or not), so they differ by at most 8; 10 leaves
// room for rounding the growth. Where nothing cancels that is 5 to 10 ulps of the coordinates; for
// vertices 10^6 m out that the node matrix brings back to the origin (georeferenced files), metres.
// docs/culling.md, "What every culler guarantees".
LeafVolumes volumesWhereTheGpuDraws(std::span<const glm::vec3> points, float terms) {
    LeafVolumes v{aabbFromPoints(points), obbFromPoints(points), sphereFromPoints(points)};
    const float e = 10.0f * 0x1p-24f * terms;
    if (!(e > 0.0f)) return v;
    if (!v.aabb.empty()) v.aabb = Aabb{v.aabb.min - e, v.aabb.max + e};
    // A point moved by at most e along each world axis moves by at most e (|a.x| + |a.y| + |a.z|)
    // along a unit axis a, and by at most sqrt(3) e in all.
    if (!v.obb.empty())
        for (int k = 0; k < 3; ++k) {
            const glm::vec3 a = glm::abs(v.obb.axes[k]);
            v.obb.half[k] += e * (a.x + a.y + a.z);
        }
    if (!v.sphere.empty()) v.sphere.radius += 1.7320508f * e;
    return v;
}

constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();
constexpr size_t kMaxNodeDepth = 10000;  // real files are < 100; deeper ones are refused as malformed

struct UploadedPrimitive {
    uint32_t baseVertex = 0, firstIndex = 0;
    uint32_t material = 0;
    std::vector<uint32_t> chunks;  // triangle boundaries, see chunkTriangles()
};

// What an authored-hierarchy builder handle stands for.
struct AuthoredNode {
    uint32_t gltfNode = kNone;  // groups
    uint32_t drawBegin = 0, drawEnd = 0;
    bool primitive = false;
};

bool finite(const glm::dmat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

class Assembler {
public:
    Assembler(const tinygltf::Model& model, GltfNodes& nodes, std::vector<DecodedMesh>& meshes, uint32_t defaultMaterial,
              Scene& out, std::vector<std::string>& warnings, GltfImportStats& stats)
        : model_(model), nodes_(nodes), meshes_(meshes), defaultMaterial_(defaultMaterial), out_(out), warnings_(warnings),
          stats_(stats), uploaded_(meshes.size()), isUploaded_(meshes.size(), false) {}

    std::optional<std::string> run() {
        for (size_t c = 0; c < model_.cameras.size(); ++c) {
            const auto why = unusableCamera(model_.cameras[c], static_cast<int>(c));
            if (why) warnings_.push_back(*why);
            cameraUsable_.push_back(!why);
        }
        // The authored tree is the glTF tree itself when the scene has one root node; several
        // roots (or none) need a synthetic root, since a CullHierarchy has exactly one.
        const std::vector<int> roots = shownRoots();
        int32_t top = DepthFirstHierarchyBuilder::kNoParent;
        reserveFor(roots);
        if (roots.size() != 1) top = addAuthored(DepthFirstHierarchyBuilder::kNoParent, AuthoredNode{});
        if (auto err = placeNodes(roots, top)) return err;
        // Placed: the file's nodes are no longer needed while the hierarchies are built.
        nodes_ = GltfNodes{};
        for (const auto& d : out_.drawItems) out_.triangleCount += d.indexCount / 3;
        if (out_.triangleCount == 0) warnings_.push_back("the shown scene has no triangles to draw");
        stats_.instancedTriangles = out_.triangleCount;
        buildHierarchies();
        return std::nullopt;
    }

private:
    // The root nodes of the default scene (or scene 0; or every parentless node when the file
    // has no scenes at all).
    std::vector<int> shownRoots() {
        const auto parents = nodeParents(nodes_);
        std::vector<int> roots;
        if (model_.scenes.empty()) {
            for (size_t i = 0; i < parents.size(); ++i)
                if (parents[i] < 0) roots.push_back(static_cast<int>(i));
            if (!roots.empty()) warnings_.push_back("the file has no scenes; every root node is shown");
            return roots;
        }
        const int s = model_.defaultScene >= 0 ? model_.defaultScene : 0;
        for (int n : model_.scenes[static_cast<size_t>(s)].nodes) {
            if (parents[static_cast<size_t>(n)] >= 0) {
                warnings_.push_back("scene " + to_string(s) + " lists node " + to_string(n) +
                                    ", which is not a root node (its parent is node " +
                                    to_string(parents[static_cast<size_t>(n)]) + "); ignored");
            } else if (std::find(roots.begin(), roots.end(), n) != roots.end()) {
                warnings_.push_back("scene " + to_string(s) + " lists node " + to_string(n) + " twice");
            } else {
                roots.push_back(n);
            }
        }
        return roots;
    }

    // Room for what placeNodes() will add, counted over the shown tree before anything is placed:
    // growing these arrays node by node copied each of them about twice over at 2 million nodes,
    // and the copies and fresh pages were a large part of the import (docs/benchmarks.md).
    void reserveFor(const std::vector<int>& roots) {
        size_t placements = 0, authored = roots.size() == 1 ? 0 : 1, leaves = 0;
        std::vector<int> stack(roots.begin(), roots.end());
        while (!stack.empty()) {
            const GltfNode& node = nodes_.nodes[static_cast<size_t>(stack.back())];
            const auto children = nodes_.childrenOf(static_cast<size_t>(stack.back()));
            stack.pop_back();
            size_t primitives = 0;
            if (node.mesh >= 0) {
                ++placements;
                for (const auto& p : meshes_[static_cast<size_t>(node.mesh)].primitives) primitives += !p.indices.empty();
            }
            leaves += primitives;
            authored += primitives + (children.empty() && primitives == 1 ? 0 : 1);  // see placeNodes()
            stack.insert(stack.end(), children.begin(), children.end());
        }
        out_.transforms.reserve(placements);
        out_.drawItems.reserve(leaves);  // one per chunk: exact when each primitive is one chunk
        chunkItems_.reserve(leaves);
        adviseHugePages(out_.transforms), adviseHugePages(out_.drawItems), adviseHugePages(chunkItems_);
        authoredNodes_.reserve(authored);
        authored_.reserve(authored);
    }

    // Walks the shown node tree below `top` (a builder handle, or kNoParent for the one root),
    // depth-first. One frame per level holds the parent's world transform and where its child
    // list stands: pushing every child with a copy of that transform took 300 MB for a root with
    // 2 million children.
    std::optional<std::string> placeNodes(const std::vector<int>& roots, int32_t top) {
        struct Frame {
            std::span<const int32_t> children;
            size_t next;
            int32_t parentHandle;
            glm::dmat4 parentWorld;
            size_t depth;  // of the children, in the authored hierarchy
        };
        std::vector<Frame> frames;
        const size_t rootDepth = top == DepthFirstHierarchyBuilder::kNoParent ? 0 : 1;
        frames.push_back({std::span<const int32_t>(roots.data(), roots.size()), 0, top, glm::dmat4(1.0), rootDepth});
        while (!frames.empty()) {
            Frame& f = frames.back();
            if (f.next == f.children.size()) {
                frames.pop_back();
                continue;
            }
            const int index = f.children[f.next++];
            const int32_t parentHandle = f.parentHandle;
            const size_t depth = f.depth;
            const GltfNode& node = nodes_.nodes[static_cast<size_t>(index)];
            auto name = [&] { return "node " + to_string(index); };
            if (depth > kMaxNodeDepth) return name() + ": the node hierarchy is deeper than " + to_string(kMaxNodeDepth);
            const glm::dmat4 world = f.parentWorld * nodeLocalMatrix(nodes_, static_cast<size_t>(index), warnings_);
            if (!finite(world)) return name() + ": world transform is not finite";
            if (node.camera >= 0 && cameraUsable_[static_cast<size_t>(node.camera)]) {
                const auto& cam = model_.cameras[static_cast<size_t>(node.camera)];
                if (auto vp = cameraViewpoint(cam, node.camera, world))
                    out_.viewpoints.push_back(*vp);
                else
                    warnings_.push_back(name() + ": camera transform has no orientation; camera skipped");
            }
            if (node.mesh >= 0)
                if (auto err = upload(node.mesh)) return name() + ": " + *err;
            // A childless node drawing one primitive is a leaf itself, so that a file written by
            // `export-gltf` (one node per hierarchy node) comes back with the same tree. Any other
            // node is a group; its own primitives become leaves under it.
            const size_t primitives = node.mesh >= 0 ? uploaded_[static_cast<size_t>(node.mesh)].size() : 0;
            const auto children = nodes_.childrenOf(static_cast<size_t>(index));
            if (children.empty() && primitives == 1) {
                if (auto err = placeMesh(node.mesh, world, parentHandle)) return name() + ": " + *err;
                continue;
            }
            const int32_t group = addAuthored(parentHandle, AuthoredNode{static_cast<uint32_t>(index)});
            if (primitives > 0)
                if (auto err = placeMesh(node.mesh, world, group)) return name() + ": " + *err;
            if (!children.empty()) frames.push_back({children, 0, group, world, depth + 1});  // f is stale now
        }
        return std::nullopt;
    }

    int32_t addAuthored(int32_t parent, const AuthoredNode& n) {
        const auto handle = static_cast<uint32_t>(authoredNodes_.size());
        authoredNodes_.push_back(n);
        return authored_.addGroup(parent, handle);
    }

    // Uploads a mesh's primitives on its first instance; later instances share the buffers.
    std::optional<std::string> upload(int mesh) {
        if (isUploaded_[static_cast<size_t>(mesh)]) return std::nullopt;
        isUploaded_[static_cast<size_t>(mesh)] = true;
        for (auto& p : meshes_[static_cast<size_t>(mesh)].primitives) {
            if (p.indices.empty()) continue;
            if (out_.vertices.size() + p.vertices.size() > kNone || out_.indices.size() + p.indices.size() > kNone)
                return std::string("the scene has more than 2^32 vertices or indices");
            UploadedPrimitive u;
            u.chunks = chunkTriangles(p.vertices, p.indices);
            u.baseVertex = static_cast<uint32_t>(out_.vertices.size());
            u.firstIndex = static_cast<uint32_t>(out_.indices.size());
            u.material = p.material >= 0 ? static_cast<uint32_t>(p.material) : defaultMaterial_;
            out_.vertices.insert(out_.vertices.end(), p.vertices.begin(), p.vertices.end());
            out_.indices.insert(out_.indices.end(), p.indices.begin(), p.indices.end());
            stats_.chunks += static_cast<uint32_t>(u.chunks.size() - 1);
            p = DecodedPrimitive{};  // the Scene holds the data now
            uploaded_[static_cast<size_t>(mesh)].push_back(std::move(u));
        }
        return std::nullopt;
    }

    // One leaf under `parent` per primitive of the (uploaded) mesh, drawing all its chunks.
    std::optional<std::string> placeMesh(int mesh, const glm::dmat4& world, int32_t parent) {
        const auto transform = static_cast<uint32_t>(out_.transforms.size());
        const glm::mat4 m(world);
        out_.transforms.push_back(m);
        std::vector<glm::vec3> primitivePoints, chunkPoints;
        for (const auto& u : uploaded_[static_cast<size_t>(mesh)]) {
            AuthoredNode leaf;
            leaf.primitive = true;
            leaf.drawBegin = static_cast<uint32_t>(out_.drawItems.size());
            primitivePoints.clear();
            float primitiveTerms = 0.0f;
            for (size_t c = 0; c + 1 < u.chunks.size(); ++c) {
                DrawItem d;
                d.firstIndex = u.firstIndex + 3 * u.chunks[c];
                d.indexCount = 3 * (u.chunks[c + 1] - u.chunks[c]);
                d.baseVertex = u.baseVertex;
                d.material = u.material;
                d.transform = transform;
                // Volumes from the transformed corners, in float like the renderer.
                chunkPoints.clear();
                float terms = 0.0f;
                for (uint32_t i = d.firstIndex; i < d.firstIndex + d.indexCount; ++i) {
                    const glm::vec3& local = out_.vertices[d.baseVertex + out_.indices[i]].position;
                    chunkPoints.push_back(glm::vec3(m * glm::vec4(local, 1.0f)));
                    terms = std::max(terms, transformTerms(m, local));
                }
                primitiveTerms = std::max(primitiveTerms, terms);
                if (!std::all_of(chunkPoints.begin(), chunkPoints.end(), [](const glm::vec3& p) {
                        return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
                    }))
                    return std::string("transformed positions overflow the float range");
                const LeafVolumes v = volumesWhereTheGpuDraws(chunkPoints, terms);
                BvhItem item{v.aabb, v.obb, v.sphere, d.indexCount / 3, static_cast<uint32_t>(out_.drawItems.size())};
                chunkItems_.push_back(item);
                primitivePoints.insert(primitivePoints.end(), chunkPoints.begin(), chunkPoints.end());
                out_.drawItems.push_back(d);
            }
            leaf.drawEnd = static_cast<uint32_t>(out_.drawItems.size());
            const auto handle = static_cast<uint32_t>(authoredNodes_.size());
            authoredNodes_.push_back(leaf);
            const auto triangles = static_cast<uint32_t>(primitivePoints.size() / 3);
            if (u.chunks.size() == 2) {  // one chunk: its item's volumes are the leaf's, fitted to the same points
                const BvhItem& only = chunkItems_.back();
                authored_.addLeafVolumes(parent, only.aabb, only.obb, only.sphere, triangles, handle);
            } else {
                const LeafVolumes v = volumesWhereTheGpuDraws(primitivePoints, primitiveTerms);
                authored_.addLeafVolumes(parent, v.aabb, v.obb, v.sphere, triangles, handle);
            }
        }
        return std::nullopt;
    }

    // Once every node is placed the two hierarchies are independent: a large scene finishes the
    // authored one on a second thread while this one builds the rebuilt BVH (the authored tree
    // of a 2 M-node file takes 0.9 s; docs/benchmarks.md). Small scenes stay on one thread,
    // where starting one would cost more than it saves.
    void buildHierarchies() {
        auto authored = [this] {
            finishAuthored();
            std::vector<AuthoredNode>().swap(authoredNodes_);
        };
        auto rebuilt = [this] { finishRebuilt(); };
        if (chunkItems_.size() >= kParallelImportMinItems) {
            inParallel(authored, rebuilt);
        } else {
            authored();
            rebuilt();
        }
    }

    void finishAuthored() {
        SceneHierarchy& h = out_.authored;
        h.bvh = authored_.build();
        h.leafDrawBegin.assign(1, 0);
        h.leafDrawItems.clear();
        for (uint32_t l = 0; l < h.bvh.leafCount(); ++l) {
            const AuthoredNode& n = authoredNodes_[h.bvh.nodePayload[h.bvh.leafNode[l]]];
            for (uint32_t d = n.drawBegin; d < n.drawEnd; ++d) h.leafDrawItems.push_back(d);
            h.leafDrawBegin.push_back(static_cast<uint32_t>(h.leafDrawItems.size()));
        }
        for (auto& payload : h.bvh.nodePayload) {
            const AuthoredNode& n = authoredNodes_[payload];
            payload = n.primitive ? n.drawBegin : n.gltfNode;
        }
    }

    void finishRebuilt() { out_.rebuilt = buildItemBvh(std::move(chunkItems_)); }

    const tinygltf::Model& model_;
    GltfNodes& nodes_;
    std::vector<DecodedMesh>& meshes_;
    uint32_t defaultMaterial_;
    Scene& out_;
    std::vector<std::string>& warnings_;
    GltfImportStats& stats_;
    std::vector<std::vector<UploadedPrimitive>> uploaded_;
    std::vector<bool> isUploaded_;
    std::vector<bool> cameraUsable_;
    DepthFirstHierarchyBuilder authored_;  // placeNodes() walks the tree depth-first
    std::vector<AuthoredNode> authoredNodes_;  // indexed by the builder payload
    std::vector<BvhItem> chunkItems_;
};

}  // namespace

std::optional<std::string> assembleScene(const tinygltf::Model& model, GltfNodes& nodes, std::vector<DecodedMesh>& meshes,
                                         uint32_t defaultMaterial, Scene& out, std::vector<std::string>& warnings,
                                         GltfImportStats& stats) {
    return Assembler(model, nodes, meshes, defaultMaterial, out, warnings, stats).run();
}

}  // namespace vfc
