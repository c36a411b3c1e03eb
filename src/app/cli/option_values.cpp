#include "app/cli/option_values.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "app/common/resolution.h"
#include "vfc/cull/registry.h"

namespace vfc::cli {

std::string badValue(std::string_view option, std::string_view expected, std::string_view value) {
    return std::string(option) + " must be " + std::string(expected) + ", not '" +
           std::string(value) + "'";
}

bool isLargeWholeNumber(std::string_view text) {
    if (text.starts_with('+')) text.remove_prefix(1);
    if (text.empty() || text.find_first_not_of("0123456789") != std::string_view::npos) return false;
    int64_t n = 0;
    return !parseNumber(text, n) || n > std::numeric_limits<int32_t>::max();
}

Setter realNumber(double& out, std::string expected, bool (*accept)(double)) {
    return [&out, expected = std::move(expected), accept](
               std::string_view option, const std::string& value) -> std::optional<std::string> {
        double x = 0;
        if (!parseNumber(value, x) || !std::isfinite(x) || !accept(x))
            return badValue(option, expected, value);
        out = x;
        return std::nullopt;
    };
}

Setter nonEmptyText(std::string& out, bool* given) {
    return [&out, given](std::string_view option, const std::string& value) -> std::optional<std::string> {
        if (value.empty()) return std::string(option) + " needs a value, not an empty one";
        out = value;
        if (given) *given = true;
        return std::nullopt;
    };
}

Setter hierarchyKind(HierarchyKind& out) {
    return [&out](std::string_view option, const std::string& value) -> std::optional<std::string> {
        if (value != "authored" && value != "rebuilt")
            return badValue(option, "authored or rebuilt", value);
        out = value == "rebuilt" ? HierarchyKind::Rebuilt : HierarchyKind::Authored;
        return std::nullopt;
    };
}

Setter submitMode(SubmitMode& out) {
    return [&out](std::string_view option, const std::string& value) -> std::optional<std::string> {
        const auto mode = parseSubmitMode(value);
        if (!mode) return badValue(option, "auto, indirect, per-leaf or gpu", value);
        out = *mode;
        return std::nullopt;
    };
}

Setter resolution(int& width, int& height) {
    return [&width, &height](std::string_view option,
                             const std::string& value) -> std::optional<std::string> {
        if (!parseResolution(value, width, height))
            return badValue(option, "WxH, each 1..16384 (e.g. 1280x720)", value);
        return std::nullopt;
    };
}

std::optional<std::string> cullerSpecError(std::string_view spec) {
    std::string why;
    if (!createCuller(spec, why)) return why;
    return std::nullopt;
}

Setter cullerSpec(std::string& out) {
    return [&out](std::string_view, const std::string& value) -> std::optional<std::string> {
        if (auto error = cullerSpecError(value)) return error;
        out = value;
        return std::nullopt;
    };
}

bool endsWithIgnoringCase(std::string_view name, std::string_view suffix) {
    if (name.size() < suffix.size()) return false;
    const std::string_view tail = name.substr(name.size() - suffix.size());
    return std::equal(tail.begin(), tail.end(), suffix.begin(), [](char a, char b) {
        return std::tolower(static_cast<unsigned char>(a)) == std::tolower(static_cast<unsigned char>(b));
    });
}

std::vector<std::string> splitList(std::string_view text) {
    std::vector<std::string> out;
    if (text.empty()) return out;
    // Every comma separates two items, so "a," is "a" and an empty one (which each list rejects),
    // not "a" alone.
    while (true) {
        const size_t comma = text.find(',');
        out.emplace_back(text.substr(0, comma));
        if (comma == std::string_view::npos) break;
        text = text.substr(comma + 1);
    }
    return out;
}

}  // namespace vfc::cli
