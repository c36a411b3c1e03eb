#pragma once
// Triangle-mesh primitives with normals and texture coordinates, appended to one mesh in its own
// local space. Every primitive takes a placement matrix (rigid or uniformly scaled) so a part can
// be composed of several primitives; the part itself is then placed by a DrawItem transform.

#include "vfc/scene/scene.h"

#include <functional>
#include <vector>

namespace vfc {

struct MeshData {
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices;
    [[nodiscard]] uint32_t triangleCount() const { return static_cast<uint32_t>(indices.size() / 3); }
};

// Cross-section of a lofted shape at parameter t in [0, 1] along its X axis: centre height, half
// height and half width of a superellipse. Zero half-sizes close the shape at that station.
struct LoftSection {
    float centerY = 0.0f;
    float halfHeight = 0.0f;
    float halfWidth = 0.0f;
};
using LoftProfile = std::function<LoftSection(float t)>;

class MeshBuilder {
public:
    // Box of `size`, centred at the origin before `place`. 12 triangles.
    void box(const glm::mat4& place, const glm::vec3& size);
    // Truncated cone along +Y from y = 0 (radius r0) to y = height (radius r1), capped.
    // 4 * segments triangles (2 * segments when both caps are dropped with capped = false).
    void cylinder(const glm::mat4& place, float r0, float r1, float height, int segments, bool capped = true);
    // UV sphere centred at the origin: segments * (2 * rings - 2) triangles.
    void sphere(const glm::mat4& place, float radius, int segments, int rings);
    // A closed lofted body along X from -length/2 to +length/2 with superellipse sections
    // (exponent 2 / `squareness`): stations * ringSegments * 2 triangles.
    void loft(const glm::mat4& place, float length, const LoftProfile& profile, int stations, int ringSegments,
              float squareness);

    [[nodiscard]] MeshData take() { return std::move(mesh_); }
    [[nodiscard]] const MeshData& mesh() const { return mesh_; }

private:
    uint32_t addVertex(const glm::mat4& place, const glm::mat3& normalMatrix, const glm::vec3& p, const glm::vec3& n,
                       const glm::vec2& uv);
    void quad(uint32_t a, uint32_t b, uint32_t c, uint32_t d);  // counter-clockwise a b c d
    MeshData mesh_;
};

// Placement helpers (glm conventions, angles in radians).
[[nodiscard]] glm::mat4 translation(const glm::vec3& t);
[[nodiscard]] glm::mat4 rotationY(float angle);
[[nodiscard]] glm::mat4 rotationX(float angle);
[[nodiscard]] glm::mat4 rotationZ(float angle);

}  // namespace vfc
