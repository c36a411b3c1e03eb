#include "occlusion/screen_box.h"

#include <algorithm>
#include <cmath>

namespace vfc {

ScreenBox projectBox(const Aabb& box, const glm::dmat4& viewProjection, int width, int height) {
    ScreenBox s;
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
    // NDC -> window: x_w = (x + 1) / 2 * width; pixel i covers [i, i + 1). One pixel of margin.
    auto pixel = [](double ndc, int size) { return std::floor((ndc + 1.0) * 0.5 * size); };
    const double px0 = pixel(minX, width) - 1.0, px1 = pixel(maxX, width) + 1.0;
    const double py0 = pixel(minY, height) - 1.0, py1 = pixel(maxY, height) + 1.0;
    if (px1 < 0.0 || py1 < 0.0 || px0 > width - 1.0 || py0 > height - 1.0) {  // wholly off the image
        s.noPixels = true;
        return s;
    }
    s.x0 = static_cast<int>(std::max(px0, 0.0));
    s.y0 = static_cast<int>(std::max(py0, 0.0));
    s.x1 = static_cast<int>(std::min(px1, width - 1.0));
    s.y1 = static_cast<int>(std::min(py1, height - 1.0));
    // The depth of a point depends only on its eye-space z, monotonically, so the nearest corner
    // bounds every point of the box from in front. Rounded down to a float.
    const double depth = std::clamp(minZ * 0.5 + 0.5, 0.0, 1.0);
    s.nearDepth = std::nextafter(static_cast<float>(depth), 0.0f);
    s.bounded = true;
    return s;
}

}  // namespace vfc
