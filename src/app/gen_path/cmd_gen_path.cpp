// `vfcview gen-path`: write a camera path for one of the paper's navigation kinds (the command
// line: gen_path_options.h).
#include <cstdio>
#include <span>
#include <string>
#include <vector>

#include "app/cli/command_parser.h"
#include "app/common/atomic_file.h"
#include "app/common/distinct_files.h"
#include "app/gen_path/gen_path_options.h"
#include "app/common/scene_source.h"
#include "camera/path_io.h"

namespace vfc {
namespace {

const std::string kCommand = cli::commandName("gen-path");

// The generator's view of a scene: its world bounds (the root of the authored hierarchy) and its
// first viewpoint.
std::optional<std::string> sceneBoundsFor(const std::string& scene, const std::string& output, PathRequest& r) {
    Scene s;
    std::vector<std::string> warnings;
    if (auto e = loadCliScene(scene, s, warnings)) return e;
    cli::warn(kCommand, warnings);
    std::vector<NamedFile> sceneFiles;
    for (const std::string& f : s.sideFiles) sceneFiles.push_back({"--scene's buffer or image", f});
    const NamedFile out{"-o", output};
    if (auto e = collidingFiles(sceneFiles, {&out, 1})) return e;
    const CullHierarchy& h = s.hierarchy(HierarchyKind::Authored).bvh;
    if (h.nodeCount() == 0 || h.aabb[0].empty())
        return scene + ": scene has no geometry to walk through";
    r.sceneMin = glm::dvec3(h.aabb[0].min);
    r.sceneMax = glm::dvec3(h.aabb[0].max);
    if (!s.viewpoints.empty()) r.start = s.viewpoints.front().pose;
    return std::nullopt;
}

}  // namespace

int runGenPath(std::span<const std::string_view> args) {
    GenPathOptions a;
    if (auto exit = cli::finishParse(parseGenPathOptions(args, a), kCommand, genPathUsage()))
        return *exit;

    // Before the scene is loaded: a run that cannot write, or would write over its scene, fails first.
    const NamedFile input{"--scene", a.bounds ? std::string() : existingFile(a.scene)};
    const NamedFile output{"-o", a.output};
    if (auto e = collidingFiles({&input, 1}, {&output, 1})) return cli::fail(kCommand, *e);
    if (auto e = checkOutputFolder(a.output)) return cli::fail(kCommand, *e);
    PathRequest request;
    request.frames = a.frames;
    request.seed = a.seed;
    if (a.bounds) {
        const auto& b = *a.bounds;
        request.sceneMin = {b[0], b[1], b[2]};
        request.sceneMax = {b[3], b[4], b[5]};
    } else if (auto e = sceneBoundsFor(a.scene, a.output, request)) {
        return cli::fail(kCommand, *e);
    }
    if (auto e = pathRequestError(request)) return cli::fail(kCommand, *e);

    const CameraPath path = generatePath(a.kind, request);
    if (auto e = pathError(path))
        return cli::fail(kCommand, "internal error: generated path is invalid: " + *e);
    if (auto e = prepareOutputFolder(a.output)) return cli::fail(kCommand, *e);
    if (auto e = writeFileAtomically(a.output, formatCameraPath(a.output, path))) return cli::fail(kCommand, *e);
    std::fprintf(stderr, "%s: wrote %d frames of %s navigation to %s\n", kCommand.c_str(), a.frames,
                 std::string(navigationKindName(a.kind)).c_str(), a.output.c_str());
    return 0;
}

}  // namespace vfc
