#include "app/vfcview/subcommands.h"

#include <array>

namespace vfc {

// One line per subcommand; each handler is declared next to its entry.
// (Helpers adding a subcommand: declare `int runX(std::span<const std::string_view>);` here and
// add one row to the table.)

int runExportBounds(std::span<const std::string_view>);  // cmd_export_bounds.cpp
int runExportGltf(std::span<const std::string_view>);    // cmd_export_gltf.cpp
int runGenPath(std::span<const std::string_view>);       // cmd_gen_path.cpp
int runBench(std::span<const std::string_view>);         // bench/cmd_bench.cpp

std::span<const Subcommand> subcommands() {
    // A plain array: adding a row needs no size to be kept in step.
    static const Subcommand table[] = {
        {"export-bounds", "write every hierarchy node's AABB, sphere and OBB as JSON", runExportBounds},
        {"export-gltf", "write a scene as binary glTF 2.0 (.glb)", runExportGltf},
        {"bench", "reproduce the paper's Tables 1-9 on this machine (report, CSV, JSON, plots)", runBench},
        {"gen-path", "write a camera path for one of the paper's four navigation kinds", runGenPath},
    };
    return table;
}

}  // namespace vfc
