#include "app/headless/image_compare.h"

#include <algorithm>
#include <cstdlib>

namespace vfc {
namespace {
int maxDelta(const uint8_t* a, const uint8_t* b) {
    int d = 0;
    for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(int{a[c]} - int{b[c]}));
    return d;
}
}  // namespace

ImageDiff compareImages(const Image& actual, const Image& expected, int tolerance) {
    ImageDiff d;
    d.total = static_cast<uint64_t>(actual.width) * static_cast<uint64_t>(actual.height);
    d.sameSize = actual.width == expected.width && actual.height == expected.height;
    if (!d.sameSize) {
        d.differing = d.total;
        d.maxChannelDelta = 255;
        return d;
    }
    for (uint64_t i = 0; i < d.total; ++i) {
        const int delta = maxDelta(&actual.rgba[i * 4], &expected.rgba[i * 4]);
        d.maxChannelDelta = std::max(d.maxChannelDelta, delta);
        if (delta > tolerance) ++d.differing;
    }
    return d;
}

Image diffImage(const Image& actual, const Image& expected, int tolerance) {
    Image out = actual;
    const bool sameSize = actual.width == expected.width && actual.height == expected.height;
    const size_t n = static_cast<size_t>(actual.width) * static_cast<size_t>(actual.height);
    for (size_t i = 0; i < n; ++i) {
        uint8_t* p = &out.rgba[i * 4];
        const int delta = sameSize ? maxDelta(&actual.rgba[i * 4], &expected.rgba[i * 4]) : 255;
        if (delta > tolerance) {
            p[0] = static_cast<uint8_t>(std::clamp(128 + delta, 0, 255));
            p[1] = p[2] = 0;
        } else {
            const auto grey = static_cast<uint8_t>((p[0] + p[1] + p[2]) / 9);  // a third of the luminance
            p[0] = p[1] = p[2] = grey;
        }
        p[3] = 255;
    }
    return out;
}

}  // namespace vfc
