// libFuzzer target: the glTF importer from bytes, .gltf JSON (with data URIs; external URIs are
// looked for in an empty folder) and .glb containers alike (the importer tells them apart by
// the GLB magic, as it does for files).
#include "scene/gltf/gltf_importer.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const std::filesystem::path folder = std::filesystem::temp_directory_path() / "vfc-fuzz-empty";
    // One input in seven is named .glb, so that a .glb file without the GLB magic is fuzzed too.
    const std::filesystem::path file = folder / (size % 7 == 0 ? "input.glb" : "input.gltf");
    vfc::Scene scene;
    std::vector<std::string> warnings;
    (void)vfc::importGltfBytes(file, {data, size}, scene, warnings);
    return 0;
}
