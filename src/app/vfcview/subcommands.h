#pragma once
// Subcommands of vfcview (`vfcview NAME ARGS...`). Each lives in its own cmd_*.cpp and is listed
// in subcommands.cpp. A handler gets the arguments after NAME and returns the exit code
// (0 ok, 1 check failed, 2 bad input/usage with a one-line message on stderr).

#include <span>
#include <string_view>

namespace vfc {

using SubcommandFn = int (*)(std::span<const std::string_view> args);

struct Subcommand {
    std::string_view name;
    std::string_view summary;  // one line for --help
    SubcommandFn run;
};

[[nodiscard]] std::span<const Subcommand> subcommands();

}  // namespace vfc
