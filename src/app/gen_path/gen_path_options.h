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
#include "scene/builtin_scenes.h"

namespace vfc {

inline constexpr int kMaxGenPathFrames =
    10'000'000;  // 720 MB of keyframes: beyond that it is a typo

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
