// vfc_image_compare ACTUAL.png BASELINE.png [--tolerance C] [--threshold F]
// Exit 0 when at most F of the pixels differ by more than C in a channel, 1 otherwise (a diff
// image ACTUAL.diff.png is written), 2 on bad usage or an unreadable ACTUAL. A missing baseline
// is written from ACTUAL and the comparison fails (f3d-style: review it and commit it).
#include "app/common/atomic_file.h"
#include "app/headless/image_compare.h"
#include "gl/image_file.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: vfc_image_compare ACTUAL BASELINE [--tolerance C] [--threshold F]\n");
        return 2;
    }
    const std::string actualPath = argv[1], baselinePath = argv[2];
    int tolerance = 0;
    double threshold = 0.0;
    for (int i = 3; i + 1 < argc; i += 2) {
        const std::string a = argv[i];
        if (a == "--tolerance") tolerance = std::atoi(argv[i + 1]);
        else if (a == "--threshold") threshold = std::atof(argv[i + 1]);
        else return std::fprintf(stderr, "vfc_image_compare: unknown option %s\n", a.c_str()), 2;
    }
    std::string error;
    const auto actual = vfc::readPng(actualPath, error);
    if (!actual) return std::fprintf(stderr, "vfc_image_compare: %s\n", error.c_str()), 2;
    if (!std::filesystem::exists(baselinePath)) {
        std::filesystem::create_directories(std::filesystem::path(baselinePath).parent_path());
        std::filesystem::copy_file(actualPath, baselinePath);
        std::fprintf(stderr, "vfc_image_compare: baseline %s was missing: written from %s; review and commit it\n",
                     baselinePath.c_str(), actualPath.c_str());
        return 1;
    }
    const auto expected = vfc::readPng(baselinePath, error);
    if (!expected) return std::fprintf(stderr, "vfc_image_compare: %s\n", error.c_str()), 2;
    const vfc::ImageDiff d = vfc::compareImages(*actual, *expected, tolerance);
    std::printf("vfc_image_compare: %s vs %s: %llu of %llu pixels (%.4f%%) differ (max delta %d)\n",
                actualPath.c_str(), baselinePath.c_str(), static_cast<unsigned long long>(d.differing),
                static_cast<unsigned long long>(d.total), 100.0 * d.fraction(), d.maxChannelDelta);
    if (d.sameSize && d.fraction() <= threshold) return 0;
    const auto png = vfc::encodePng(vfc::diffImage(*actual, *expected, tolerance));
    const std::string diffPath = std::filesystem::path(actualPath).replace_extension(".diff.png").string();
    (void)vfc::writeFileAtomically(diffPath, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
    std::fprintf(stderr, "vfc_image_compare: mismatch%s; diff: %s\n", d.sameSize ? "" : " (sizes differ)",
                 diffPath.c_str());
    return 1;
}
