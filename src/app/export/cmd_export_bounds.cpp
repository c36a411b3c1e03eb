// vfcview export-bounds SCENE -o FILE.json [--seed N] [--hierarchy authored|rebuilt]
#include "app/export/bounds_export.h"
#include "app/export/export_command.h"

namespace vfc {

int runExportBounds(std::span<const std::string_view> args) {
    static constexpr std::string_view kUsage =
        "Usage: vfcview export-bounds SCENE -o FILE.json [--seed N] [--hierarchy authored|rebuilt]\n"
        "Writes every node of SCENE's culling hierarchy with its world-space AABB, sphere and OBB\n"
        "and its triangle count, plus the totals, as JSON (see docs/formats.md, Bounds).\n"
        "  -o, --output FILE  the file to write\n"
        "  --seed N           the seed a built-in SCENE is generated from (default 1)\n"
        "  --hierarchy H      the scene's own nodes (authored, default) or the rebuilt BVH (glTF\n"
        "                     files only: a built-in scene has none)\n";
    return runExport("export-bounds", kUsage, HierarchyOption::Accepted, args,
                     [](const Scene& scene, const ExportRequest& r) { return boundsJson(scene, r.hierarchy); });
}

}  // namespace vfc
