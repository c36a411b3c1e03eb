#include "app/bench/bench_options.h"

#include "app/resolution.h"

#include <algorithm>
#include <charconv>

namespace vfc {
namespace {

std::vector<std::string> splitList(std::string_view s) {
    std::vector<std::string> out;
    while (!s.empty()) {
        const size_t comma = s.find(',');
        out.emplace_back(s.substr(0, comma));
        s = comma == std::string_view::npos ? std::string_view{} : s.substr(comma + 1);
    }
    return out;
}

template <class T>
bool parseNumber(std::string_view s, T& out) {
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return ec == std::errc{} && end == s.data() + s.size();
}

}  // namespace

std::optional<std::string> parseBenchOptions(std::span<const std::string_view> args, BenchOptions& o) {
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string_view a = args[i];
        auto value = [&]() -> std::optional<std::string_view> {
            if (i + 1 >= args.size()) return std::nullopt;
            return args[++i];
        };
        if (a == "--help" || a == "-h") {
            o.help = true;
            continue;
        }
        if (a == "--frame-counters") {
            o.frameCounters = true;
            continue;
        }
        if (a == "--quick") {
            o.quick = true;
            if (!o.framesGiven) o.frames = 60;
            o.repeats = 3;
            continue;
        }
        static constexpr std::string_view kValued[] = {"--scenes", "--nav",  "--frames", "--repeats",
                                                        "--camera-path", "--seed", "--output",
                                                        "--hierarchy", "--resolution"};
        if (std::find(std::begin(kValued), std::end(kValued), a) == std::end(kValued))
            return "unknown option '" + std::string(a) + "'";
        const auto v = value();
        if (!v) return std::string(a) + " needs a value";
        if (a == "--scenes") {
            o.scenes = splitList(*v);
        } else if (a == "--nav") {
            o.navigation = splitList(*v);
            for (const auto& n : o.navigation)
                if (n != "general" && n != "random" && n != "rotation" && n != "translation")
                    return "--nav: unknown navigation kind '" + n + "' (general, random, rotation, translation)";
        } else if (a == "--frames") {
            if (!parseNumber(*v, o.frames) || o.frames < 2) return "--frames: expected a whole number >= 2";
            o.framesGiven = true;
        } else if (a == "--repeats") {
            if (!parseNumber(*v, o.repeats) || o.repeats < 1) return "--repeats: expected a whole number >= 1";
        } else if (a == "--camera-path") {
            o.cameraPath = std::string(*v);
        } else if (a == "--seed") {
            if (!parseNumber(*v, o.seed)) return "--seed: expected a whole number";
        } else if (a == "--hierarchy") {
            if (*v != "authored" && *v != "rebuilt") return "--hierarchy: expected authored or rebuilt";
            o.hierarchy = *v == "rebuilt" ? HierarchyKind::Rebuilt : HierarchyKind::Authored;
        } else if (a == "--resolution") {
            if (!parseResolution(*v, o.width, o.height))
                return "--resolution: expected WxH, each 1..16384, not '" + std::string(*v) + "'";
        } else if (a == "--output") {
            o.output = std::string(*v);
        }
    }
    if (o.scenes.empty() || o.scenes[0].empty()) return "--scenes: expected at least one scene";
    return std::nullopt;
}

}  // namespace vfc
