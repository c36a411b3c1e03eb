#pragma once
// What the two export subcommands share: `SCENE -o FILE [--seed N]`, `--hierarchy KIND` where the
// output depends on it, loading the scene and writing the result atomically. Errors are one line
// naming the file and reason.

#include <functional>
#include <span>
#include <string>
#include <string_view>

#include "app/cli/command_parser.h"
#include "vfc/scene/scene.h"

namespace vfc {

struct ExportRequest {
    std::string scene;
    std::string output;
    uint64_t seed = 1;
    HierarchyKind hierarchy = HierarchyKind::Authored;
};

// Whether the subcommand takes --hierarchy: export-gltf writes the authored nodes whatever it
// says, so there it is an unknown option rather than one silently ignored.
enum class HierarchyOption { Accepted, Refused };

// Parses the arguments after the subcommand's name (`usage` is what --help asks for). With an
// `extension` (".glb"), the output must end in it (any case): a file named otherwise would be
// taken for another format. --seed is refused for a SCENE that is a file: only the built-in
// scenes are generated from it.
[[nodiscard]] cli::ParseResult parseExportRequest(std::span<const std::string_view> args,
                                                  std::string_view usage, HierarchyOption hierarchy,
                                                  ExportRequest& out, std::string_view extension = {});

// Parses the arguments, checks that the output could be written (making no folder yet), loads
// the scene, calls `encode` and writes its bytes to the output (making its folder if missing).
// Returns the exit code (0 ok, 2 bad input, usage or I/O, with one line on stderr); --help prints
// `usage` and returns 0.
int runExport(std::string_view subcommand, std::string_view usage, HierarchyOption hierarchy,
              std::span<const std::string_view> args,
              const std::function<std::string(const Scene&, const ExportRequest&)>& encode,
              std::string_view extension = {});

int runExportBounds(std::span<const std::string_view> args);
int runExportGltf(std::span<const std::string_view> args);

}  // namespace vfc
