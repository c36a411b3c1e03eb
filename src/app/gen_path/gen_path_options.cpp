#include "app/gen_path/gen_path_options.h"

#include <cmath>

#include "app/cli/option_values.h"

namespace vfc {
namespace {

std::optional<std::string> parseBounds(std::string_view option, std::string_view text,
                                       std::array<double, 6>& out) {
    const std::vector<std::string> parts = cli::splitList(text);
    bool ok = parts.size() == out.size();
    for (size_t i = 0; ok && i < out.size(); ++i)
        ok = cli::parseNumber(parts[i], out[i]) && std::isfinite(out[i]);
    if (!ok) return cli::badValue(option, "six finite numbers X0,Y0,Z0,X1,Y1,Z1", text);
    return std::nullopt;
}

}  // namespace

std::string_view genPathUsage() {
    return "Usage: vfcview gen-path KIND [--scene SCENE | --bounds X0,Y0,Z0,X1,Y1,Z1] [--frames N] "
           "[--seed K]\n"
           "                        -o FILE.csv|FILE.path\n"
           "Writes a camera path (docs/formats.md, Camera paths) for one of the paper's navigation "
           "kinds:\n"
           "  general      a walk from one end of the scene to the other, translating and rotating "
           "every "
           "frame\n"
           "  random       a simulated user: pure rotations, pure translations, combined motion "
           "and "
           "pauses\n"
           "  rotation     standing still, each frame rotating about one camera axis\n"
           "  translation  sliding through the scene, the orientation never changing\n"
           "The route follows SCENE's bounds (default: the built-in factory) and starts at its "
           "first\n"
           "viewpoint; --bounds gives the world box directly instead. N frames (default 300; 2 to\n"
           "2000000, what a camera path file may hold) at 30 per second; the same KIND, scene, N and\n"
           "K always give the same file: CSV, or an OpenSceneGraph animation path for a .path name\n"
           "(docs/formats.md). -o is also --output.\n";
}

cli::ParseResult parseGenPathOptions(std::span<const std::string_view> args, GenPathOptions& o) {
    bool kindGiven = false;
    cli::CommandParser p{std::string(genPathUsage())};
    p.positional("KIND", [&](std::string_view, const std::string& v) -> std::optional<std::string> {
        const auto kind = parseNavigationKind(v);
        if (!kind)
            return "unknown KIND '" + v + "' (one of " + std::string(kNavigationKindList) + ")";
        o.kind = *kind;
        kindGiven = true;
        return std::nullopt;
    });
    p.option("-o,--output", o.output);
    bool sceneGiven = false;
    p.option("--scene", cli::nonEmptyText(o.scene, &sceneGiven));
    p.option("--bounds", [&](std::string_view option, const std::string& v) {
        return parseBounds(option, v, o.bounds.emplace());
    });
    p.option("--frames", cli::wholeNumber(o.frames, 2, kMaxGenPathFrames));
    p.option("--seed", cli::wholeNumber<uint64_t>(o.seed));
    cli::ParseResult r = p.parse(args);
    if (r.help || r.error) return r;
    if (!kindGiven)
        r.error = "missing KIND (one of " + std::string(kNavigationKindList) + ")";
    else if (o.output.empty())
        r.error = "missing -o FILE.csv (or FILE.path)";
    else if (o.bounds && sceneGiven)
        r.error = "--scene and --bounds both give the world box: choose one";
    return r;
}

}  // namespace vfc
