#include "scene/builtin/mesh_builder.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <numbers>

namespace vfc {
namespace {

constexpr float kTau = 2.0f * std::numbers::pi_v<float>;

glm::mat3 normalMatrixOf(const glm::mat4& place) { return glm::transpose(glm::inverse(glm::mat3(place))); }

// sign(v) * |v|^e: the superellipse parameterisation.
float signedPow(float v, float e) { return std::copysign(std::pow(std::fabs(v), e), v); }

}  // namespace

glm::mat4 translation(const glm::vec3& t) { return glm::translate(glm::mat4(1.0f), t); }
glm::mat4 rotationY(float angle) { return glm::rotate(glm::mat4(1.0f), angle, glm::vec3(0, 1, 0)); }
glm::mat4 rotationX(float angle) { return glm::rotate(glm::mat4(1.0f), angle, glm::vec3(1, 0, 0)); }
glm::mat4 rotationZ(float angle) { return glm::rotate(glm::mat4(1.0f), angle, glm::vec3(0, 0, 1)); }

uint32_t MeshBuilder::addVertex(const glm::mat4& place, const glm::mat3& normalMatrix, const glm::vec3& p,
                                const glm::vec3& n, const glm::vec2& uv) {
    mesh_.vertices.push_back(Vertex{glm::vec3(place * glm::vec4(p, 1.0f)), glm::normalize(normalMatrix * n), uv});
    return static_cast<uint32_t>(mesh_.vertices.size() - 1);
}

void MeshBuilder::quad(uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
    mesh_.indices.insert(mesh_.indices.end(), {a, b, c, a, c, d});
}

void MeshBuilder::box(const glm::mat4& place, const glm::vec3& size) {
    // Per face: outward normal n and in-plane axes u, v with u x v = n (counter-clockwise quads).
    struct Face {
        glm::vec3 n, u, v;
    };
    static constexpr Face kFaces[6] = {
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
    };
    const glm::vec3 h = size * 0.5f;
    const glm::mat3 nm = normalMatrixOf(place);
    for (const Face& f : kFaces) {
        const glm::vec3 c = f.n * glm::dot(glm::abs(f.n), h);
        const glm::vec3 u = f.u * glm::dot(glm::abs(f.u), h);
        const glm::vec3 v = f.v * glm::dot(glm::abs(f.v), h);
        const uint32_t a = addVertex(place, nm, c - u - v, f.n, {0, 0});
        const uint32_t b = addVertex(place, nm, c + u - v, f.n, {1, 0});
        const uint32_t cc = addVertex(place, nm, c + u + v, f.n, {1, 1});
        const uint32_t d = addVertex(place, nm, c - u + v, f.n, {0, 1});
        quad(a, b, cc, d);
    }
}

void MeshBuilder::cylinder(const glm::mat4& place, float r0, float r1, float height, int segments, bool capped) {
    const glm::mat3 nm = normalMatrixOf(place);
    const glm::vec2 slope = glm::normalize(glm::vec2(height, r0 - r1));  // (radial, y) of the side normal
    auto dir = [&](int i) {
        const float a = kTau * static_cast<float>(i) / static_cast<float>(segments);
        return glm::vec3(std::cos(a), 0.0f, -std::sin(a));
    };
    const auto first = static_cast<uint32_t>(mesh_.vertices.size());
    for (int i = 0; i <= segments; ++i) {  // seam duplicated so u runs 0..1
        const glm::vec3 d = dir(i);
        const glm::vec3 n = d * slope.x + glm::vec3(0, slope.y, 0);
        const float u = static_cast<float>(i) / static_cast<float>(segments);
        addVertex(place, nm, d * r0, n, {u, 0});
        addVertex(place, nm, d * r1 + glm::vec3(0, height, 0), n, {u, 1});
    }
    for (int i = 0; i < segments; ++i) {
        const uint32_t b0 = first + 2 * i, t0 = b0 + 1, b1 = b0 + 2, t1 = b0 + 3;
        quad(b0, b1, t1, t0);
    }
    if (!capped) return;
    for (int cap = 0; cap < 2; ++cap) {
        const float r = cap == 0 ? r0 : r1;
        const glm::vec3 n{0, cap == 0 ? -1.0f : 1.0f, 0};
        const glm::vec3 y{0, cap == 0 ? 0.0f : height, 0};
        const uint32_t center = addVertex(place, nm, y, n, {0.5f, 0.5f});
        for (int i = 0; i <= segments; ++i) {
            const glm::vec3 d = dir(i);
            addVertex(place, nm, y + d * r, n, {0.5f + 0.5f * d.x, 0.5f - 0.5f * d.z});
        }
        for (int i = 0; i < segments; ++i) {
            const uint32_t a = center + 1 + i, b = a + 1;
            if (cap == 0)
                mesh_.indices.insert(mesh_.indices.end(), {center, b, a});
            else
                mesh_.indices.insert(mesh_.indices.end(), {center, a, b});
        }
    }
}

void MeshBuilder::sphere(const glm::mat4& place, float radius, int segments, int rings) {
    const glm::mat3 nm = normalMatrixOf(place);
    const auto first = static_cast<uint32_t>(mesh_.vertices.size());
    const auto row = static_cast<uint32_t>(segments + 1);
    for (int j = 0; j <= rings; ++j) {
        const float phi = std::numbers::pi_v<float> * static_cast<float>(j) / static_cast<float>(rings);
        for (int i = 0; i <= segments; ++i) {
            const float theta = kTau * static_cast<float>(i) / static_cast<float>(segments);
            const glm::vec3 n{std::sin(phi) * std::cos(theta), std::cos(phi), -std::sin(phi) * std::sin(theta)};
            addVertex(place, nm, n * radius, n,
                      {static_cast<float>(i) / static_cast<float>(segments), static_cast<float>(j) / static_cast<float>(rings)});
        }
    }
    // The first and last rows touch the poles: one triangle per cell there, not two.
    for (int j = 0; j < rings; ++j) {
        for (int i = 0; i < segments; ++i) {
            const uint32_t a = first + j * row + i, b = a + row, c = b + 1, d = a + 1;
            if (j != rings - 1) mesh_.indices.insert(mesh_.indices.end(), {a, b, c});
            if (j != 0) mesh_.indices.insert(mesh_.indices.end(), {a, c, d});
        }
    }
}

void MeshBuilder::loft(const glm::mat4& place, float length, const LoftProfile& profile, int stations,
                       int ringSegments, float squareness) {
    const glm::mat3 nm = normalMatrixOf(place);
    const float e = 2.0f / squareness;
    const int nu = stations, nv = ringSegments;
    std::vector<glm::vec3> grid(static_cast<size_t>(nu + 1) * nv);
    auto at = [&](int k, int i) -> glm::vec3& { return grid[static_cast<size_t>(k) * nv + ((i + nv) % nv)]; };
    for (int k = 0; k <= nu; ++k) {
        const float t = static_cast<float>(k) / static_cast<float>(nu);
        const LoftSection s = profile(t);
        for (int i = 0; i < nv; ++i) {
            const float a = kTau * static_cast<float>(i) / static_cast<float>(nv);
            at(k, i) = {(t - 0.5f) * length, s.centerY + s.halfHeight * signedPow(std::sin(a), e),
                        s.halfWidth * signedPow(std::cos(a), e)};
        }
    }
    const auto first = static_cast<uint32_t>(mesh_.vertices.size());
    for (int k = 0; k <= nu; ++k) {
        for (int i = 0; i < nv; ++i) {
            // Smooth normal from central differences along the body and around the section.
            const glm::vec3 along = at(std::min(k + 1, nu), i) - at(std::max(k - 1, 0), i);
            const glm::vec3 around = at(k, i + 1) - at(k, i - 1);
            glm::vec3 n = glm::cross(along, around);
            if (glm::dot(n, n) < 1e-20f) n = glm::vec3(k == 0 ? -1.0f : 1.0f, 0, 0);
            addVertex(place, nm, at(k, i), n,
                      {static_cast<float>(k) / static_cast<float>(nu), static_cast<float>(i) / static_cast<float>(nv)});
        }
    }
    for (int k = 0; k < nu; ++k)
        for (int i = 0; i < nv; ++i) {
            const uint32_t a = first + k * nv + i, d = first + k * nv + (i + 1) % nv;
            quad(a, a + nv, d + nv, d);
        }
    // End caps: flat fans facing -X and +X.
    for (int end = 0; end < 2; ++end) {
        const int k = end == 0 ? 0 : nu;
        const glm::vec3 n{end == 0 ? -1.0f : 1.0f, 0, 0};
        glm::vec3 centre{0.0f};
        for (int i = 0; i < nv; ++i) centre += at(k, i);
        const uint32_t c = addVertex(place, nm, centre / static_cast<float>(nv), n, {0.5f, 0.5f});
        for (int i = 0; i < nv; ++i) addVertex(place, nm, at(k, i), n, {0.5f, 0.5f});
        for (int i = 0; i < nv; ++i) {
            const uint32_t a = c + 1 + i, b = c + 1 + (i + 1) % nv;
            if (end == 0)
                mesh_.indices.insert(mesh_.indices.end(), {c, a, b});
            else
                mesh_.indices.insert(mesh_.indices.end(), {c, b, a});
        }
    }
}

}  // namespace vfc
