// Checks of a viewer screenshot against the layout the viewer dumped for the same frame
// (`ui-layout FILE`, src/ui/ui_layout.h). Exit 0 when the check holds, 1 when it does not (one
// line per failure on stderr), 2 on bad usage or unreadable files.
//
//   vfc_ui_check plots SHOT.png LAYOUT.txt
//     Every plot ("plot.*" with a curve colour) shows its curve: curve-coloured pixels in most of
//     its columns (the curve spans the width) and over several rows (not a flat line). Timings
//     differ from run to run, so this asserts presence and spread, never values.
//   vfc_ui_check viewport SHOT.png LAYOUT.txt RRGGBB
//     A screenshot without the HUD: every pixel outside the "scene" rectangle has the clear colour
//     RRGGBB (nothing is drawn under the side bar), and most of the scene rectangle does not.
//   vfc_ui_check scene-equals SHOT.png LAYOUT.txt REFERENCE.png
//     The "scene" rectangle of SHOT equals REFERENCE (the same view rendered into a window of
//     exactly that size), within a small tolerance: the scene's aspect follows its viewport.
#include "app/headless/image_compare.h"
#include "gl/image_file.h"
#include "ui/ui_layout.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace {

using vfc::Image;
using vfc::UiRect;

constexpr int kCurveTolerance = 40;       // per channel: the curve's anti-aliased core
constexpr double kMinCurveColumns = 0.8;  // of the plot's width
constexpr int kClearTolerance = 2;

int usage() {
    std::fprintf(stderr,
                 "usage: vfc_ui_check plots SHOT.png LAYOUT.txt\n"
                 "       vfc_ui_check viewport SHOT.png LAYOUT.txt RRGGBB\n"
                 "       vfc_ui_check scene-equals SHOT.png LAYOUT.txt REFERENCE.png\n");
    return 2;
}

bool near(const Image& img, int x, int y, uint32_t rgb, int tolerance) {
    const uint8_t* p = &img.rgba[(static_cast<size_t>(y) * img.width + x) * 4];
    const int want[3] = {int(rgb >> 16) & 0xff, int(rgb >> 8) & 0xff, int(rgb) & 0xff};
    for (int c = 0; c < 3; ++c)
        if (std::abs(p[c] - want[c]) > tolerance) return false;
    return true;
}

bool inside(const Image& img, const UiRect& r) {
    return r.x >= 0 && r.y >= 0 && r.w > 0 && r.h > 0 && r.x + r.w <= img.width && r.y + r.h <= img.height;
}

int checkPlots(const Image& shot, const vfc::UiLayout& layout) {
    int plots = 0, failures = 0;
    for (const UiRect& r : layout.rects) {
        if (r.name.rfind("plot.", 0) != 0 || !r.curveRgb) continue;
        ++plots;
        if (!inside(shot, r)) {
            std::fprintf(stderr, "%s: %dx%d at %d,%d is not inside the %dx%d screenshot\n", r.name.c_str(), r.w, r.h,
                         r.x, r.y, shot.width, shot.height);
            ++failures;
            continue;
        }
        int columns = 0, top = r.h, bottom = -1;
        for (int x = r.x; x < r.x + r.w; ++x) {
            bool any = false;
            for (int y = r.y; y < r.y + r.h; ++y) {
                if (!near(shot, x, y, *r.curveRgb, kCurveTolerance)) continue;
                any = true;
                top = std::min(top, y - r.y);
                bottom = std::max(bottom, y - r.y);
            }
            columns += any;
        }
        const double covered = static_cast<double>(columns) / r.w;
        const int spread = bottom - top, minSpread = std::max(3, r.h / 10);
        std::printf("%s: curve in %.0f%% of %d columns, rows %d..%d of %d\n", r.name.c_str(), 100.0 * covered, r.w, top,
                    bottom, r.h);
        if (covered < kMinCurveColumns) {
            std::fprintf(stderr, "%s: the curve covers %.0f%% of the plot's columns, expected >= %.0f%%\n",
                         r.name.c_str(), 100.0 * covered, 100.0 * kMinCurveColumns);
            ++failures;
        } else if (spread < minSpread) {
            std::fprintf(stderr, "%s: the curve spans %d rows, expected >= %d (a flat line)\n", r.name.c_str(), spread,
                         minSpread);
            ++failures;
        }
    }
    if (plots == 0) {
        std::fprintf(stderr, "no plots in the layout\n");
        return 1;
    }
    return failures ? 1 : 0;
}

int checkViewport(const Image& shot, const vfc::UiLayout& layout, uint32_t clear) {
    const UiRect* scene = layout.find("scene");
    if (!scene || !inside(shot, *scene)) return std::fprintf(stderr, "no scene rectangle inside the screenshot\n"), 1;
    uint64_t drawnOutside = 0, clearInside = 0;
    for (int y = 0; y < shot.height; ++y)
        for (int x = 0; x < shot.width; ++x) {
            const bool in = x >= scene->x && x < scene->x + scene->w && y >= scene->y && y < scene->y + scene->h;
            const bool isClear = near(shot, x, y, clear, kClearTolerance);
            if (!in && !isClear) ++drawnOutside;
            if (in && isClear) ++clearInside;
        }
    const double sceneClear = static_cast<double>(clearInside) / (static_cast<double>(scene->w) * scene->h);
    std::printf("outside the scene: %llu drawn pixels; inside: %.1f%% clear colour\n",
                static_cast<unsigned long long>(drawnOutside), 100.0 * sceneClear);
    if (drawnOutside)
        return std::fprintf(stderr, "%llu pixels drawn outside the scene viewport\n",
                            static_cast<unsigned long long>(drawnOutside)),
               1;
    if (sceneClear > 0.5) return std::fprintf(stderr, "the scene viewport is mostly empty\n"), 1;
    return 0;
}

Image crop(const Image& img, const UiRect& r) {
    Image out{r.w, r.h, std::vector<uint8_t>(static_cast<size_t>(r.w) * r.h * 4)};
    for (int y = 0; y < r.h; ++y)
        std::copy_n(&img.rgba[(static_cast<size_t>(r.y + y) * img.width + r.x) * 4], static_cast<size_t>(r.w) * 4,
                    &out.rgba[static_cast<size_t>(y) * r.w * 4]);
    return out;
}

int checkSceneEquals(const Image& shot, const vfc::UiLayout& layout, const Image& reference) {
    const UiRect* scene = layout.find("scene");
    if (!scene || !inside(shot, *scene)) return std::fprintf(stderr, "no scene rectangle inside the screenshot\n"), 1;
    // Rasterizing at another window offset may round a few edge pixels differently.
    const vfc::ImageDiff d = vfc::compareImages(crop(shot, *scene), reference, 16);
    std::printf("scene %dx%d vs reference %dx%d: %.3f%% of pixels differ\n", scene->w, scene->h, reference.width,
                reference.height, 100.0 * d.fraction());
    if (!d.sameSize) return std::fprintf(stderr, "the scene viewport and the reference differ in size\n"), 1;
    if (d.fraction() > 0.005) return std::fprintf(stderr, "the scene viewport does not show the reference view\n"), 1;
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 4) return usage();
    const std::string mode = argv[1];
    std::string error;
    const auto shot = vfc::readPng(argv[2], error);
    if (!shot) return std::fprintf(stderr, "vfc_ui_check: %s\n", error.c_str()), 2;
    std::ifstream in(argv[3]);
    std::stringstream text;
    text << in.rdbuf();
    if (!in) return std::fprintf(stderr, "vfc_ui_check: cannot read %s\n", argv[3]), 2;
    const auto layout = vfc::parseUiLayout(text.str(), error);
    if (!layout) return std::fprintf(stderr, "vfc_ui_check: %s: %s\n", argv[3], error.c_str()), 2;
    if (mode == "plots" && argc == 4) return checkPlots(*shot, *layout);
    if (mode == "viewport" && argc == 5) return checkViewport(*shot, *layout, std::strtoul(argv[4], nullptr, 16));
    if (mode == "scene-equals" && argc == 5) {
        const auto reference = vfc::readPng(argv[4], error);
        if (!reference) return std::fprintf(stderr, "vfc_ui_check: %s\n", error.c_str()), 2;
        return checkSceneEquals(*shot, *layout, *reference);
    }
    return usage();
}
