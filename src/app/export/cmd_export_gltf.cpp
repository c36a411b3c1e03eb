// vfcview export-gltf SCENE -o FILE.glb [--seed N]
#include "app/export/export_command.h"
#include "app/export/glb_export.h"

namespace vfc {

int runExportGltf(std::span<const std::string_view> args) {
    static constexpr std::string_view kUsage =
        "Usage: vfcview export-gltf SCENE -o FILE.glb [--seed N]\n"
        "Writes SCENE as binary glTF 2.0: its authored hierarchy as nodes, one mesh per geometry\n"
        "and material, base-colour materials (see docs/formats.md, Binary glTF).\n"
        "  -o, --output FILE.glb  the file to write (its name must end in .glb)\n"
        "  --seed N               the seed a built-in SCENE is generated from (default 1)\n";
    return runExport("export-gltf", kUsage, HierarchyOption::Refused, args,
                     [](const Scene& scene, const ExportRequest&) { return sceneToGlb(scene); }, ".glb");
}

}  // namespace vfc
