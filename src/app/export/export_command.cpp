#include "app/export/export_command.h"

#include "app/cli/command_parser.h"
#include "app/cli/option_values.h"
#include "app/common/atomic_file.h"
#include "app/common/distinct_files.h"
#include "app/common/scene_source.h"
#include "scene/builtin_scenes.h"
#include "scene/loader/scene_loader.h"

#include <algorithm>

#include <cstdio>
#include <optional>

namespace vfc {
namespace {

std::optional<std::string> load(const std::string& command, const ExportRequest& r, Scene& scene) {
    std::vector<std::string> warnings;
    SceneLoadOptions options;
    options.seed = r.seed;
    if (auto error = loadScene(r.scene, options, scene, warnings)) return error;
    cli::warn(command, warnings);
    return missingHierarchy(scene, r.hierarchy);
}

}  // namespace

cli::ParseResult parseExportRequest(std::span<const std::string_view> args, std::string_view usage,
                                    HierarchyOption hierarchy, ExportRequest& r, std::string_view extension) {
    cli::CommandParser p{std::string(usage)};
    p.positional("SCENE", r.scene);
    p.option("-o,--output", r.output);
    bool seedGiven = false;
    const cli::Setter seed = cli::wholeNumber<uint64_t>(r.seed);
    p.option("--seed", [&](std::string_view option, const std::string& v) {
        seedGiven = true;
        return seed(option, v);
    });
    if (hierarchy == HierarchyOption::Accepted) p.option("--hierarchy", cli::hierarchyKind(r.hierarchy));
    cli::ParseResult result = p.parse(args);
    if (result.help || result.error) return result;
    const auto builtins = builtinSceneNames();
    if (r.scene.empty())
        result.error = "missing SCENE (a built-in name or a .gltf/.glb file)";
    else if (r.output.empty())
        result.error = "missing -o FILE";
    else if (!extension.empty() && !cli::endsWithIgnoringCase(r.output, extension) && !writtenInPlace(r.output))
        result.error = "-o " + r.output + ": this writes a " + std::string(extension) + " file; the name must end in " +
                       std::string(extension);
    else if (seedGiven && std::find(builtins.begin(), builtins.end(), r.scene) == builtins.end())
        // A misspelt built-in name is said as such, not as a file.
        result.error = sceneNameError(r.scene).value_or("--seed generates a built-in scene; " + r.scene + " is a file");
    return result;
}

int runExport(std::string_view subcommand, std::string_view usage, HierarchyOption hierarchy,
              std::span<const std::string_view> args,
              const std::function<std::string(const Scene&, const ExportRequest&)>& encode,
              std::string_view extension) {
    const std::string command = cli::commandName(subcommand);
    ExportRequest r;
    if (auto exit = cli::finishParse(parseExportRequest(args, usage, hierarchy, r, extension), command, usage))
        return *exit;
    // Before a load that may take seconds, not after it; the folder is made only to write.
    const NamedFile input{"SCENE", existingFile(r.scene)};
    const NamedFile output{"-o", r.output};
    if (auto error = collidingFiles({&input, 1}, {&output, 1})) return cli::fail(command, *error);
    if (auto error = checkOutputFolder(r.output)) return cli::fail(command, *error);
    Scene scene;
    if (auto error = load(command, r, scene)) return cli::fail(command, *error);
    std::vector<NamedFile> sceneFiles;
    for (const std::string& f : scene.sideFiles) sceneFiles.push_back({"SCENE's buffer or image", f});
    if (auto error = collidingFiles(sceneFiles, {&output, 1})) return cli::fail(command, *error);
    if (auto error = prepareOutputFolder(r.output)) return cli::fail(command, *error);
    if (auto error = writeFileAtomically(r.output, encode(scene, r)))
        return cli::fail(command, *error);
    return 0;
}

}  // namespace vfc
