#pragma once
// The command line of `vfcview gen-path KIND [--scene S | --bounds X0,Y0,Z0,X1,Y1,Z1] [--frames N]
// [--seed K] -o FILE.csv`, parsed and checked before anything is generated.

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "app/cli/command_parser.h"
#include "camera/path_generator.h"
#include "camera/path_io.h"
#include "scene/builtin_scenes.h"

namespace vfc {

// At most what the camera path reader takes back (about 320 MB of CSV, and never more than its
// 512 MiB): a written path that vfcview refused to read would be a trap.
inline constexpr int kMaxGenPathFrames = 2'000'000;
static_assert(kMaxGenPathFrames * kMaxWrittenKeyframeBytes <= kMaxCameraPathBytes);

struct GenPathOptions {
    NavigationKind kind = NavigationKind::General;
    std::string scene{kDefaultSceneName};
    std::optional<std::array<double, 6>> bounds;  // the world box, instead of the scene's
    int frames = 300;
    uint64_t seed = 1;
    std::string output;
};

[[nodiscard]] std::string_view genPathUsage();

// Parses the arguments after "gen-path": options, a request for the usage, or an error line.
[[nodiscard]] cli::ParseResult parseGenPathOptions(std::span<const std::string_view> args,
                                                   GenPathOptions& out);

}  // namespace vfc
