#include "scene/loader/scene_loader.h"

#include "scene/builtin_scenes.h"
#include "scene/gltf/gltf_importer.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace vfc {
namespace {

bool hasGltfExtension(std::string_view path) {
    std::string lower(path);
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
    return lower.ends_with(".gltf") || lower.ends_with(".glb");
}

}  // namespace

std::optional<std::string> sceneNameError(std::string_view nameOrPath) {
    const auto names = builtinSceneNames();
    if (std::find(names.begin(), names.end(), nameOrPath) != names.end()) return std::nullopt;
    const std::string file(nameOrPath);
    if (!hasGltfExtension(file)) return file + ": not a built-in scene name or a .gltf/.glb file";
    std::error_code ec;
    if (std::filesystem::is_directory(file, ec)) return file + ": is a folder, not a glTF file";
    if (!std::filesystem::exists(file, ec)) return file + ": no such file";
    return std::nullopt;
}

std::optional<std::string> loadScene(std::string_view nameOrPath, const SceneLoadOptions& options, Scene& out,
                                     std::vector<std::string>& warnings) {
    if (makeBuiltinScene(nameOrPath, options.seed, out)) return std::nullopt;
    const std::string file(nameOrPath);
    if (!hasGltfExtension(file)) return file + ": not a built-in scene name or a .gltf/.glb file";
    std::vector<std::string> local;
    const auto err = importGltf(file, out, local);
    for (const auto& w : local) warnings.push_back(file + ": " + w);
    if (err) return file + ": " + *err;
    return std::nullopt;
}

}  // namespace vfc
