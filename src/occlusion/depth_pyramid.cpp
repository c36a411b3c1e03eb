#include "occlusion/depth_pyramid.h"

#include "occlusion/image_rect.h"

#include <algorithm>
#include <cassert>

namespace vfc {

int DepthPyramid::levelSize(int size, int level) {
    for (int l = 0; l < level; ++l) size = (size + 1) / 2;
    return size;
}

void DepthPyramid::build(const float* depth, int width, int height) {
    firstLevel_ = 0;
    width_ = width;
    height_ = height;
    if (width <= 0 || height <= 0) {
        levels_.clear();
        return;
    }
    // The levels' storage is kept from the previous build: a pyramid rebuilt every frame at the
    // same size touches no fresh memory (at 1280x720, first-touch page faults cost more than the
    // reduction itself).
    size_t count = 1;
    while (levelSize(width, static_cast<int>(count) - 1) > 1 || levelSize(height, static_cast<int>(count) - 1) > 1) ++count;
    levels_.resize(count);
    for (size_t k = 0; k < count; ++k) {
        Level& l = levels_[k];
        l.shift = static_cast<int>(k);
        l.width = levelSize(width, l.shift);
        l.height = levelSize(height, l.shift);
        l.depth.resize(static_cast<size_t>(l.width) * static_cast<size_t>(l.height));
    }
    std::copy_n(depth, levels_[0].depth.size(), levels_[0].depth.data());
    for (size_t k = 0; k + 1 < count; ++k) reduceTexels(k, 0, 0, levels_[k + 1].width - 1, levels_[k + 1].height - 1);
}

void DepthPyramid::adopt(std::vector<std::vector<float>> levels, int firstLevel, int width, int height) {
    levels_.clear();
    firstLevel_ = firstLevel;
    width_ = width;
    height_ = height;
    for (size_t k = 0; k < levels.size(); ++k) {
        Level l;
        l.shift = firstLevel + static_cast<int>(k);
        l.width = levelSize(width, l.shift);
        l.height = levelSize(height, l.shift);
        assert(levels[k].size() == static_cast<size_t>(l.width) * static_cast<size_t>(l.height));
        l.depth = std::move(levels[k]);
        levels_.push_back(std::move(l));
    }
    // The caller may stop early; the coarse end is cheap to finish here.
    while (!levels_.empty() && (levels_.back().width > 1 || levels_.back().height > 1)) reduceFrom(levels_.size() - 1);
}

void DepthPyramid::reduceFrom(size_t level) {
    const Level& src = levels_[level];
    Level dst;
    dst.shift = src.shift + 1;
    dst.width = (src.width + 1) / 2;
    dst.height = (src.height + 1) / 2;
    dst.depth.resize(static_cast<size_t>(dst.width) * static_cast<size_t>(dst.height));
    levels_.push_back(std::move(dst));
    reduceTexels(level, 0, 0, levels_.back().width - 1, levels_.back().height - 1);
}

void DepthPyramid::reduceTexels(size_t level, int tx0, int ty0, int tx1, int ty1) {
    const Level& src = levels_[level];
    Level& dst = levels_[level + 1];
    for (int y = ty0; y <= ty1; ++y) {
        // An odd last row or column has no partner: it is its own maximum.
        const int y0 = 2 * y, y1 = std::min(2 * y + 1, src.height - 1);
        const float* r0 = src.depth.data() + static_cast<size_t>(y0) * static_cast<size_t>(src.width);
        const float* r1 = src.depth.data() + static_cast<size_t>(y1) * static_cast<size_t>(src.width);
        float* out = dst.depth.data() + static_cast<size_t>(y) * static_cast<size_t>(dst.width);
        for (int x = tx0; x <= tx1; ++x) {
            const int x0 = 2 * x, x1 = std::min(2 * x + 1, src.width - 1);
            out[x] = std::max(std::max(r0[x0], r0[x1]), std::max(r1[x0], r1[x1]));
        }
    }
}

bool DepthPyramid::update(const float* depth, int x0, int y0, int x1, int y1) {
    if (levels_.empty() || firstLevel_ != 0 || x0 < 0 || y0 < 0 || x0 > x1 || y0 > y1 || x1 >= width_ || y1 >= height_)
        return false;
    Level& base = levels_[0];
    copyRectInto(depth, x0, y0, x1, y1, base.depth.data(), base.width);
    for (size_t level = 0; level + 1 < levels_.size(); ++level) {
        x0 >>= 1, y0 >>= 1, x1 >>= 1, y1 >>= 1;
        reduceTexels(level, x0, y0, x1, y1);
    }
    return true;
}

const DepthPyramid::Level& DepthPyramid::levelFor(int x0, int y0, int x1, int y1, int maxSpan) const {
    int level = 0;
    while (((x1 >> level) - (x0 >> level)) >= maxSpan || ((y1 >> level) - (y0 >> level)) >= maxSpan) ++level;
    level = std::max(level, firstLevel_);
    return levels_[static_cast<size_t>(std::min(level - firstLevel_, static_cast<int>(levels_.size()) - 1))];
}

float DepthPyramid::maxDepth(int x0, int y0, int x1, int y1) const {
    if (levels_.empty()) return 1.0f;
    // The finest level at which the rectangle spans at most kMaxSpan texels in each direction: a
    // texel there covers little beyond the rectangle, so the bound stays close to the rectangle's
    // own maximum, at up to kMaxSpan^2 reads. Measured on the bench's walks (1280x720): 8
    // kept 6 % more factory leaves than 32, and 128 no fewer than 32; the test's time (under 1 ms a
    // frame) did not change.
    constexpr int kMaxSpan = 32;
    return maxDepthWhere(x0, y0, x1, y1, kMaxSpan, 1.0f, [](int, int, int, int) { return true; });
}

}  // namespace vfc
