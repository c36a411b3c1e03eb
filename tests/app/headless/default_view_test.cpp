// Where a scene without cameras opens, checked on frames the headless capture renders of an
// imported glTF part modelled far from the origin under a translated, rotated and scaled node,
// tiny, CAD-sized and huge: wholly in the frame and centred. The viewpoint itself (its frustum
// holds the part's bounding sphere) is checked GL-free in tests/camera/default_viewpoint_test.cpp.
#include "app/export/glb_export.h"
#include "app/headless/headless_capture.h"
#include "app/common/scene_source.h"
#include "gl/image_file.h"
#include "test_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace vfc::test {
namespace {
namespace fs = std::filesystem;

constexpr float kScales[] = {1e-5f, 0.01f, 100.0f};  // a 40 um part, a 40 unit one, a 400 km one

// The bounding box of the pixels that are not the renderer's clear colour.
struct PixelBox {
    int minX = 1 << 30, minY = 1 << 30, maxX = -1, maxY = -1;
    [[nodiscard]] bool empty() const { return maxX < 0; }
};

PixelBox modelPixels(const Image& img) {
    PixelBox b;
    const uint8_t background[3] = {158, 173, 191};  // Renderer's glClearColor(0.62, 0.68, 0.75)
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const uint8_t* p = &img.rgba[4 * (static_cast<size_t>(y) * img.width + x)];
            int diff = 0;
            for (int c = 0; c < 3; ++c) diff += std::abs(int(p[c]) - int(background[c]));
            if (diff <= 6) continue;
            b.minX = std::min(b.minX, x), b.maxX = std::max(b.maxX, x);
            b.minY = std::min(b.minY, y), b.maxY = std::max(b.maxY, y);
        }
    return b;
}

TEST(DefaultViewpoint, ImportedOffCentrePartIsWhollyInTheFrameAndCentred) {
    const fs::path dir = fs::temp_directory_path() / ("vfc-default-view-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    for (const float scale : kScales) {
        const fs::path model = dir / ("part-" + std::to_string(scale) + ".glb");
        std::ofstream(model, std::ios::binary) << sceneToGlb(makeOffCentrePartScene(scale));
        for (const auto& [w, h] : {std::pair{120, 240}, std::pair{200, 200}, std::pair{320, 180}}) {
            SCOPED_TRACE("scale " + std::to_string(scale) + ", " + std::to_string(w) + "x" + std::to_string(h));
            HeadlessOptions o;
            o.scene = model.string();  // imported as any .glb: no camera, so the default viewpoint
            o.backend = HeadlessBackend::OsMesa;
            o.width = w;
            o.height = h;
            o.warmup = 0;
            o.quiet = true;
            o.output = (dir / "frame.png").string();
            ASSERT_EQ(runHeadlessCapture(o), 0);
            std::string error;
            const auto img = readPng(o.output, error);
            ASSERT_TRUE(img) << error;
            const PixelBox b = modelPixels(*img);
            ASSERT_FALSE(b.empty()) << "the model is not in the frame";
            // Not cut by the image border...
            EXPECT_GT(b.minX, 0);
            EXPECT_GT(b.minY, 0);
            EXPECT_LT(b.maxX, w - 1);
            EXPECT_LT(b.maxY, h - 1);
            // ... roughly centred, and large enough to be seen.
            EXPECT_NEAR(0.5 * (b.minX + b.maxX), 0.5 * w, 0.12 * w);
            EXPECT_NEAR(0.5 * (b.minY + b.maxY), 0.5 * h, 0.12 * h);
            EXPECT_GT(std::max(double(b.maxX - b.minX) / w, double(b.maxY - b.minY) / h), 0.3);
        }
    }
    fs::remove_all(dir);
}

}  // namespace
}  // namespace vfc::test
