#include "app/export_command.h"

#include "app/atomic_file.h"
#include "scene/loader/scene_loader.h"

#include <charconv>
#include <cstdio>
#include <optional>

namespace vfc {
namespace {

int fail(std::string_view command, const std::string& message) {
    std::fprintf(stderr, "vfcview %.*s: %s\n", static_cast<int>(command.size()), command.data(), message.c_str());
    return 2;
}

std::optional<std::string> parse(std::span<const std::string_view> args, ExportRequest& r) {
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string_view a = args[i];
        const bool hasValue = i + 1 < args.size();
        if (a == "-o" || a == "--output") {
            if (!hasValue) return "-o needs a file name";
            r.output = std::string(args[++i]);
        } else if (a == "--seed") {
            if (!hasValue) return "--seed needs a number";
            const std::string_view v = args[++i];
            const auto res = std::from_chars(v.data(), v.data() + v.size(), r.seed);
            if (res.ec != std::errc() || res.ptr != v.data() + v.size()) return "--seed needs a number, not '" + std::string(v) + "'";
        } else if (a == "--hierarchy") {
            if (!hasValue) return "--hierarchy needs authored or rebuilt";
            const std::string_view v = args[++i];
            if (v == "authored")
                r.hierarchy = HierarchyKind::Authored;
            else if (v == "rebuilt")
                r.hierarchy = HierarchyKind::Rebuilt;
            else
                return "--hierarchy needs authored or rebuilt, not '" + std::string(v) + "'";
        } else if (a.starts_with("-") && a.size() > 1) {
            return "unknown option '" + std::string(a) + "'";
        } else if (r.scene.empty()) {
            r.scene = std::string(a);
        } else {
            return "unexpected argument '" + std::string(a) + "'";
        }
    }
    if (r.scene.empty()) return "missing SCENE (a built-in name or a .gltf/.glb file)";
    if (r.output.empty()) return "missing -o FILE";
    return std::nullopt;
}

std::optional<std::string> load(const ExportRequest& r, Scene& scene) {
    std::vector<std::string> warnings;
    SceneLoadOptions options;
    options.seed = r.seed;
    if (auto error = loadScene(r.scene, options, scene, warnings)) return error;
    for (const std::string& w : warnings) std::fprintf(stderr, "vfcview: warning: %s\n", w.c_str());
    return std::nullopt;
}

}  // namespace

int runExport(std::string_view command, std::string_view usage, std::span<const std::string_view> args,
              const std::function<std::string(const Scene&, const ExportRequest&)>& encode) {
    for (const std::string_view a : args)
        if (a == "--help" || a == "-h") {
            std::printf("%.*s", static_cast<int>(usage.size()), usage.data());
            return 0;
        }
    ExportRequest r;
    if (auto error = parse(args, r)) return fail(command, *error);
    Scene scene;
    if (auto error = load(r, scene)) return fail(command, *error);
    if (auto error = writeFileAtomically(r.output, encode(scene, r))) return fail(command, *error);
    return 0;
}

}  // namespace vfc
