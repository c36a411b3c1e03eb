#pragma once
// A max-depth pyramid (Greene's hierarchical z-buffer, kept conservatively): level 0 is a depth
// image in window coordinates (row 0 at the bottom, as GL reads it back), and each texel of level
// L + 1 holds the maximum of the (up to) 2x2 texels of level L it covers. So texel (i, j) of level
// L bounds from above every depth of the pixels [i 2^L, (i+1) 2^L) x [j 2^L, (j+1) 2^L): whatever
// lies behind that bound in such a rectangle is behind depth that real geometry wrote.
// GL-free: the occluders fill it from a read-back (or from GPU-reduced levels) and test against it.

#include <cstddef>
#include <cstdint>
#include <algorithm>
#include <vector>

namespace vfc {

class DepthPyramid {
public:
    // Builds every level from a width x height depth image (window depths in [0, 1]).
    void build(const float* depth, int width, int height);
    // Replaces level 0's pixels [x0, x1] x [y0, y1] (inclusive) by `depth` (that rectangle's rows,
    // bottom first) and reduces again the texels above them. False, changing nothing, when the
    // pyramid has no level 0 (empty or adopted) or the rectangle is not inside the image.
    [[nodiscard]] bool update(const float* depth, int x0, int y0, int x1, int y1);
    // Adopts levels reduced elsewhere (a GPU reduction): `levels[k]` is level `firstLevel + k` of a
    // pyramid whose level 0 is width x height; each must have the size the halving gives. The levels
    // below firstLevel are absent, so queries use firstLevel or coarser.
    void adopt(std::vector<std::vector<float>> levels, int firstLevel, int width, int height);

    // An upper bound of the depths of the pixels [x0, x1] x [y0, y1] (inclusive, clamped to the
    // image by the caller): the maximum over the texels of the finest level at which the rectangle
    // spans at most 32 x 32 of them. 1 (the far plane) for an empty pyramid.
    [[nodiscard]] float maxDepth(int x0, int y0, int x1, int y1) const;
    // The same bound, restricted to the texels a caller's shape may touch: `touches(x0, y0, x1, y1)`
    // gets each texel's pixel square (inclusive) of the level chosen as maxDepth chooses it (with
    // at most `maxSpan` texels across), and only the texels it accepts count. Returns as soon as the
    // bound reaches `stopAt` (the caller's question is then answered).
    template <class Touches>
    [[nodiscard]] float maxDepthWhere(int x0, int y0, int x1, int y1, int maxSpan, float stopAt,
                                      Touches&& touches) const {
        if (levels_.empty()) return 1.0f;
        const Level& l = levelFor(x0, y0, x1, y1, maxSpan);
        const int shift = l.shift;
        float m = 0.0f;
        for (int y = std::min(y0 >> shift, l.height - 1); y <= std::min(y1 >> shift, l.height - 1); ++y)
            for (int x = std::min(x0 >> shift, l.width - 1); x <= std::min(x1 >> shift, l.width - 1); ++x) {
                const float d = l.depth[static_cast<size_t>(y) * static_cast<size_t>(l.width) + static_cast<size_t>(x)];
                if (d <= m || !touches(x << shift, y << shift, ((x + 1) << shift) - 1, ((y + 1) << shift) - 1)) continue;
                m = d;
                if (m >= stopAt) return m;
            }
        return m;
    }

    // Whether every texel of [x0, x1] x [y0, y1] that `touches` accepts lies, by more than
    // `margin`, in front of the caller's geometry there: `lowerBound(x0, y0, x1, y1)` bounds from
    // below the depth that geometry can have at the pixels of a rectangle. Starts at the level where
    // the rectangle spans at most `span` texels; a texel that fails is tried again as its (up to)
    // 2x2 texels of the next finer level, down to the finest level present (Greene's recursion).
    // After `budget` texel reads the answer is false (unproven).
    template <class Bound, class Touches>
    [[nodiscard]] bool behindEverywhere(int x0, int y0, int x1, int y1, int span, float margin, Bound&& lowerBound,
                                        Touches&& touches, int budget) const {
        if (levels_.empty()) return false;
        const Level& l = levelFor(x0, y0, x1, y1, span);
        const auto k = static_cast<size_t>(&l - levels_.data());
        const Rect rect{x0, y0, x1, y1};
        return texelsBehind(k, {x0 >> l.shift, y0 >> l.shift, x1 >> l.shift, y1 >> l.shift}, rect, margin, lowerBound,
                            touches, budget);
    }

    // Level 0, the depth image itself (rows bottom first); null when it is absent (adopted levels).
    [[nodiscard]] const float* finestLevel() const {
        return levels_.empty() || firstLevel_ != 0 ? nullptr : levels_.front().depth.data();
    }
    [[nodiscard]] int width() const { return width_; }
    [[nodiscard]] int height() const { return height_; }
    [[nodiscard]] bool empty() const { return levels_.empty(); }
    [[nodiscard]] int levelCount() const { return firstLevel_ + static_cast<int>(levels_.size()); }

    // The size of level `level` of a width x height pyramid (each halving rounds up).
    [[nodiscard]] static int levelSize(int size, int level);

private:
    struct Level {
        int width = 0, height = 0;
        int shift = 0;             // its level number: a texel covers 2^shift pixels across
        std::vector<float> depth;  // row-major, row 0 at the bottom
    };
    struct Rect {
        int x0, y0, x1, y1;  // inclusive
    };
    // behindEverywhere over the texels `texels` of level levels_[k], clipped to the pixels `rect`.
    template <class Bound, class Touches>
    bool texelsBehind(size_t k, Rect texels, const Rect& rect, float margin, Bound& lowerBound, Touches& touches,
                      int& budget) const {
        const Level& l = levels_[k];
        const int s = l.shift;
        for (int ty = texels.y0; ty <= std::min(texels.y1, l.height - 1); ++ty)
            for (int tx = texels.x0; tx <= std::min(texels.x1, l.width - 1); ++tx) {
                const Rect px{std::max(tx << s, rect.x0), std::max(ty << s, rect.y0),
                              std::min(((tx + 1) << s) - 1, rect.x1), std::min(((ty + 1) << s) - 1, rect.y1)};
                if (px.x0 > px.x1 || px.y0 > px.y1 || !touches(px.x0, px.y0, px.x1, px.y1)) continue;
                if (--budget < 0) return false;
                const float d = l.depth[static_cast<size_t>(ty) * static_cast<size_t>(l.width) + static_cast<size_t>(tx)];
                if (lowerBound(px.x0, px.y0, px.x1, px.y1) > d + margin) continue;
                if (k == 0 ||
                    !texelsBehind(k - 1, {2 * tx, 2 * ty, 2 * tx + 1, 2 * ty + 1}, rect, margin, lowerBound, touches,
                                  budget))
                    return false;
            }
        return true;
    }
    // The finest level at which [x0, x1] x [y0, y1] spans at most maxSpan texels each way.
    [[nodiscard]] const Level& levelFor(int x0, int y0, int x1, int y1, int maxSpan) const;
    void reduceFrom(size_t level);  // appends level + 1
    // Level `level` + 1's texels [tx0, tx1] x [ty0, ty1] from the level below.
    void reduceTexels(size_t level, int tx0, int ty0, int tx1, int ty1);
    std::vector<Level> levels_;     // levels_[k] is level firstLevel_ + k
    int firstLevel_ = 0;
    int width_ = 0, height_ = 0;
};

}  // namespace vfc
