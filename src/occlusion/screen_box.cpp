#include "occlusion/screen_box.h"

#include <algorithm>
#include <cmath>

namespace vfc {

Aabb grownForRounding(const Aabb& b) {
    const glm::vec3 size = b.max - b.min;
    const float scale = std::max({std::abs(b.min.x), std::abs(b.min.y), std::abs(b.min.z), std::abs(b.max.x),
                                  std::abs(b.max.y), std::abs(b.max.z), 1.0f});
    const glm::vec3 grow = size * 1e-4f + glm::vec3(scale * 1e-5f);
    return {b.min - grow, b.max + grow};
}

double clipDepthRounding(const Aabb& grown, const glm::dmat4& viewProjection) {
    // A float dot product of four terms, summed in any order, with or without fused multiply-adds,
    // rounds to within 4 units of 2^-24 of the sum of the terms' absolute values; one more for the
    // rest (a box query's own shift of z, box_query.vert.glsl; the divide and the viewport
    // transform are within the depth margin). The matrix is the one the GPU has, already rounded
    // to float. This takes float + and * as correctly rounded, which GLSL 4.x promises and every
    // driver vfcview runs on does.
    constexpr double kUlps = 5.0 * 0x1p-24;
    const glm::dmat4& m = viewProjection;  // column-major: m[column][row]
    double magnitude = 0.0, nearestW = INFINITY;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec3 p{corner & 1 ? grown.max.x : grown.min.x, corner & 2 ? grown.max.y : grown.min.y,
                           corner & 4 ? grown.max.z : grown.min.z};
        double z = std::abs(m[3][2]), w = std::abs(m[3][3]);
        for (int i = 0; i < 3; ++i) {
            z += std::abs(m[i][2] * p[i]);
            w += std::abs(m[i][3] * p[i]);
        }
        // Each term's magnitude is a convex function of the point, so the corners bound the box's.
        magnitude = std::max(magnitude, z + w);
        nearestW = std::min(nearestW, m[0][3] * p.x + m[1][3] * p.y + m[2][3] * p.z + m[3][3]);
    }
    if (!(nearestW > 0.0)) return INFINITY;
    // NDC z = z / w: an error e_z in z and e_w in w move it by at most (e_z + |z / w| e_w) / w,
    // |z / w| <= 1 in front of the near plane; window depth is half of NDC.
    return 0.5 * kUlps * magnitude / nearestW;
}

double sampleSpreadFor(int subpixelBits) { return std::ldexp(1.0, 1 - std::clamp(subpixelBits, 4, 8)); }

ScreenBox projectBox(const Aabb& unrounded, const glm::dmat4& viewProjection, int width, int height,
                     double sampleSpread) {
    if (unrounded.empty()) return {};
    return projectGrownBox(grownForRounding(unrounded), viewProjection, width, height, sampleSpread);
}

ScreenBox projectGrownBox(const Aabb& box, const glm::dmat4& viewProjection, int width, int height,
                          double sampleSpread) {
    ScreenBox s;
    s.sampleSpread = sampleSpread;
    if (box.empty() || width <= 0 || height <= 0) return s;
    double minX = INFINITY, minY = INFINITY, maxX = -INFINITY, maxY = -INFINITY, minZ = INFINITY;
    bool bounded = true, allBeforeNear = true, allBeyondFar = true;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec4 world{corner & 1 ? box.max.x : box.min.x, corner & 2 ? box.max.y : box.min.y,
                               corner & 4 ? box.max.z : box.min.z, 1.0};
        const glm::dvec4 clip = viewProjection * world;
        // The clip planes z = -w and z = w, with a tolerance for the GPU's float transform.
        const double tolerance = 1e-6 * (std::abs(clip.z) + std::abs(clip.w));
        allBeforeNear = allBeforeNear && clip.z + clip.w < -tolerance;
        allBeyondFar = allBeyondFar && clip.z - clip.w > tolerance;
        // In front of the near plane (z > -w) with w > 0, or the projection is unbounded.
        if (!(clip.w > 0.0 && clip.z > -clip.w)) {
            bounded = false;
            continue;
        }
        const double invW = 1.0 / clip.w;
        const double x = clip.x * invW, y = clip.y * invW, z = clip.z * invW;
        s.corners[static_cast<size_t>(corner)] = {(x + 1.0) * 0.5 * width, (y + 1.0) * 0.5 * height};
        minX = std::min(minX, x), maxX = std::max(maxX, x);
        minY = std::min(minY, y), maxY = std::max(maxY, y);
        minZ = std::min(minZ, z);
    }
    // Wholly on the clipped side of the near or the far plane: the GL clips all of it away.
    if (allBeforeNear || allBeyondFar) {
        s.noPixels = true;
        return s;
    }
    if (!bounded) return s;
    // NDC -> window: x_w = (x + 1) / 2 * width. Pixel i is rasterized where its centre i + 1/2
    // lies inside a primitive; a centre further than the sample spread outside the box's
    // projection cannot be.
    auto first = [&](double ndc, int size) { return std::ceil((ndc + 1.0) * 0.5 * size - 0.5 - sampleSpread); };
    auto last = [&](double ndc, int size) { return std::floor((ndc + 1.0) * 0.5 * size - 0.5 + sampleSpread); };
    const double px0 = first(minX, width), px1 = last(maxX, width);
    const double py0 = first(minY, height), py1 = last(maxY, height);
    // No pixel centre inside, or the rectangle wholly off the image.
    if (px0 > px1 || py0 > py1 || px1 < 0.0 || py1 < 0.0 || px0 > width - 1.0 || py0 > height - 1.0) {
        s.noPixels = true;
        return s;
    }
    s.x0 = static_cast<int>(std::max(px0, 0.0));
    s.y0 = static_cast<int>(std::max(py0, 0.0));
    s.x1 = static_cast<int>(std::min(px1, width - 1.0));
    s.y1 = static_cast<int>(std::min(py1, height - 1.0));
    // The depth of a point depends only on its eye-space z, monotonically, so the nearest corner
    // bounds every point of the box from in front; the GPU's rounding of it may be nearer still.
    // Rounded down to a float.
    s.depthRounding = clipDepthRounding(box, viewProjection);
    const double depth = std::clamp(minZ * 0.5 + 0.5 - s.depthRounding, 0.0, 1.0);
    s.nearDepth = std::nextafter(static_cast<float>(depth), 0.0f);
    s.bounded = true;
    return s;
}

SilhouetteTest::SilhouetteTest(const ScreenBox& s) {
    // Andrew's monotone chain over the 8 corners, counter-clockwise.
    std::array<glm::dvec2, 8> p = s.corners;
    std::sort(p.begin(), p.end(), [](const glm::dvec2& a, const glm::dvec2& b) {
        return a.x != b.x ? a.x < b.x : a.y < b.y;
    });
    auto cross = [](const glm::dvec2& o, const glm::dvec2& a, const glm::dvec2& b) {
        return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
    };
    std::array<glm::dvec2, 17> hull{};
    int k = 0;
    for (int i = 0; i < 8; ++i) {
        while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
        hull[k++] = p[i];
    }
    for (int i = 6, lower = k + 1; i >= 0; --i) {
        while (k >= lower && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
        hull[k++] = p[i];
    }
    const int n = k - 1;  // the last point repeats the first
    for (int i = 0; i < n && edgeCount_ < 8; ++i) {
        const glm::dvec2 d = hull[i + 1] - hull[i];
        const double len = std::sqrt(d.x * d.x + d.y * d.y);
        if (len < 1e-9) continue;
        const glm::dvec2 normal{d.y / len, -d.x / len};  // outward for a counter-clockwise hull
        edges_[static_cast<size_t>(edgeCount_++)] = {normal, glm::dot(normal, hull[i]) + s.sampleSpread};
    }
}

bool SilhouetteTest::touches(int x0, int y0, int x1, int y1) const {
    // Pixel centres of the square: its corners' centres bound them all.
    const glm::dvec2 lo{x0 + 0.5, y0 + 0.5}, hi{x1 + 0.5, y1 + 0.5};
    for (int e = 0; e < edgeCount_; ++e) {
        const Edge& edge = edges_[static_cast<size_t>(e)];
        // The square's point furthest against the normal, i.e. nearest the hull.
        const glm::dvec2 nearest{edge.normal.x > 0 ? lo.x : hi.x, edge.normal.y > 0 ? lo.y : hi.y};
        if (glm::dot(edge.normal, nearest) > edge.offset) return false;
    }
    return true;
}

}  // namespace vfc
