#include "app/bench/bench_options.h"

#include "app/cli/option_values.h"
#include "camera/path_generator.h"

namespace vfc {

std::optional<std::string> parseBenchOptions(std::span<const std::string_view> args,
                                             BenchOptions& o) {
    bool repeatsGiven = false;
    cli::CommandParser p(kBenchUsage);
    p.option("--scenes",
             [&](std::string_view option, const std::string& v) -> std::optional<std::string> {
                 o.scenes = cli::splitList(v);
                 if (o.scenes.empty() || o.scenes[0].empty())
                     return cli::badValue(option, "at least one scene", v);
                 return std::nullopt;
             });
    p.option("--nav",
             [&](std::string_view option, const std::string& v) -> std::optional<std::string> {
                 o.navigation = cli::splitList(v);
                 for (const std::string& n : o.navigation)
                     if (!parseNavigationKind(n))
                         return cli::badValue(option,
                                              "a list of " + std::string(kNavigationKindList), v);
                 return std::nullopt;
             });
    const cli::Setter frames = cli::wholeNumber(o.frames, 2);
    p.option("--frames", [&](std::string_view option, const std::string& v) {
        o.framesGiven = true;
        return frames(option, v);
    });
    const cli::Setter repeats = cli::wholeNumber(o.repeats, 1);
    p.option("--repeats", [&](std::string_view option, const std::string& v) {
        repeatsGiven = true;
        return repeats(option, v);
    });
    p.option("--camera-path", o.cameraPath);
    p.option("--seed", cli::wholeNumber<uint64_t>(o.seed));
    p.option("--hierarchy", cli::hierarchyKind(o.hierarchy));
    p.option("--resolution", cli::resolution(o.width, o.height));
    p.option("--output", o.output);
    p.flag("--frame-counters", o.frameCounters);
    p.flag("--quick", o.quick);
    const cli::ParseResult r = p.parse(args);
    o.help = r.help;
    if (r.error) return r.error;
    // --quick sets only the defaults: --frames and --repeats win wherever they stand.
    if (o.quick && !o.framesGiven) o.frames = 60;
    if (o.quick && !repeatsGiven) o.repeats = 3;
    return std::nullopt;
}

}  // namespace vfc
