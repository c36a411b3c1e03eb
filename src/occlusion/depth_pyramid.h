#pragma once
// A max-depth pyramid (Greene's hierarchical z-buffer, kept conservatively): level 0 is a depth
// image in window coordinates (row 0 at the bottom, as GL reads it back), and each texel of level
// L + 1 holds the maximum of the (up to) 2x2 texels of level L it covers. So texel (i, j) of level
// L bounds from above every depth of the pixels [i 2^L, (i+1) 2^L) x [j 2^L, (j+1) 2^L): whatever
// lies behind that bound in such a rectangle is behind depth that real geometry wrote.
// GL-free: the occluders fill it from a read-back (or from GPU-reduced levels) and test against it.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace vfc {

class DepthPyramid {
public:
    // Builds every level from a width x height depth image (window depths in [0, 1]).
    void build(const float* depth, int width, int height);
    // Adopts levels reduced elsewhere (a GPU reduction): `levels[k]` is level `firstLevel + k` of a
    // pyramid whose level 0 is width x height; each must have the size the halving gives. The levels
    // below firstLevel are absent, so queries use firstLevel or coarser.
    void adopt(std::vector<std::vector<float>> levels, int firstLevel, int width, int height);

    // An upper bound of the depths of the pixels [x0, x1] x [y0, y1] (inclusive, clamped to the
    // image by the caller): the maximum over the texels of the finest level at which the rectangle
    // spans at most 32 x 32 of them. 1 (the far plane) for an empty pyramid.
    [[nodiscard]] float maxDepth(int x0, int y0, int x1, int y1) const;

    [[nodiscard]] int width() const { return width_; }
    [[nodiscard]] int height() const { return height_; }
    [[nodiscard]] bool empty() const { return levels_.empty(); }
    [[nodiscard]] int levelCount() const { return firstLevel_ + static_cast<int>(levels_.size()); }

    // The size of level `level` of a width x height pyramid (each halving rounds up).
    [[nodiscard]] static int levelSize(int size, int level);

private:
    struct Level {
        int width = 0, height = 0;
        std::vector<float> depth;  // row-major, row 0 at the bottom
    };
    void reduceFrom(size_t level);  // appends level + 1
    std::vector<Level> levels_;     // levels_[k] is level firstLevel_ + k
    int firstLevel_ = 0;
    int width_ = 0, height_ = 0;
};

}  // namespace vfc
