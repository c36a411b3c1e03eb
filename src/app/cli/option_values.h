#pragma once
// The kinds of option value several vfcview commands take, checked in one place so that they
// accept the same text and say the same thing about a bad one: "--frames must be a whole number
// >= 1, not 'x'" (the option, what it needs, what it got).

#include <charconv>
#include <concepts>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "app/cli/command_parser.h"
#include "draw/submit_mode.h"
#include "vfc/scene/scene.h"

namespace vfc::cli {

// The whole of `text` as a number (decimal; a double also in exponent form); false otherwise.
template <class T>
[[nodiscard]] bool parseNumber(std::string_view text, T& out) {
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
    return !text.empty() && ec == std::errc() && end == text.data() + text.size();
}

// Whether `text` is a whole number (digits, an optional leading +) too large for a 64-bit signed
// integer or above 2^31 - 1: one that an option may refuse for its size alone.
[[nodiscard]] bool isLargeWholeNumber(std::string_view text);

// "OPTION must be EXPECTED, not 'VALUE'": the one form of a bad-value message.
[[nodiscard]] std::string badValue(std::string_view option, std::string_view expected,
                                   std::string_view value);

// A whole number in [min, max], stored into `out` (an integer or an optional one). Says "a whole
// number", "a whole number >= 2" or "a whole number from 0 to 255".
template <std::integral T, class Target>
[[nodiscard]] Setter wholeNumber(Target& out, T min = std::numeric_limits<T>::lowest(),
                                 T max = std::numeric_limits<T>::max()) {
    return [&out, min, max](std::string_view option,
                            const std::string& value) -> std::optional<std::string> {
        T n{};
        if (!parseNumber(value, n) || n < min || n > max) {
            const bool lowest = min == std::numeric_limits<T>::lowest();
            // A number too large for the type is told the type's limit, not only its lower bound.
            const bool highest = max == std::numeric_limits<T>::max() && !isLargeWholeNumber(value);
            return badValue(option,
                            lowest && highest && std::is_signed_v<T> ? "a whole number"
                            : highest ? "a whole number >= " + std::to_string(min)
                                      : "a whole number from " + std::to_string(min) + " to " +
                                            std::to_string(max),
                            value);
        }
        out = n;
        return std::nullopt;
    };
}

// A finite number that `accept`s, e.g. "a fraction in [0, 1]".
[[nodiscard]] Setter realNumber(double& out, std::string expected, bool (*accept)(double));

// Text that names something (a file, a folder, a scene): any but the empty one, which would read
// as "not given" or as the current folder. `given`, when not null, is set once a value is taken.
// CommandParser::option(names, std::string&) uses it.
[[nodiscard]] Setter nonEmptyText(std::string& out, bool* given = nullptr);

// authored | rebuilt.
[[nodiscard]] Setter hierarchyKind(HierarchyKind& out);
// auto, indirect, per-leaf or gpu (docs/drawing.md).
[[nodiscard]] Setter submitMode(SubmitMode& out);

// WxH, each 1..16384.
[[nodiscard]] Setter resolution(int& width, int& height);

// A culler spec NAME[:OPTIONS] the registry can build; its error names the culler.
[[nodiscard]] std::optional<std::string> cullerSpecError(std::string_view spec);
[[nodiscard]] Setter cullerSpec(std::string& out);

// Whether `name` ends in `suffix`, ASCII letters compared without case ("Frame.PNG", ".png"): an
// output's extension, where the command writes one format only.
[[nodiscard]] bool endsWithIgnoringCase(std::string_view name, std::string_view suffix);

// "a,b,c" -> {"a", "b", "c"}; "a," -> {"a", ""} (for the list to refuse); "" -> {}.
[[nodiscard]] std::vector<std::string> splitList(std::string_view text);

}  // namespace vfc::cli
