#include "camera/path_text.h"

#include <charconv>
#include <cstdio>
#include <cmath>

namespace vfc::path_text {
namespace {

bool isBlank(char c) {
    return c == ' ' || c == '\t' || c == '\r';
}

// "'field' what", built by appending: GCC 12 warns falsely (-Wrestrict) about the same built by
// operator+ chains at -O2.
std::string quotedReason(std::string_view field, std::string_view what) {
    std::string s;
    s.reserve(field.size() + what.size() + 3);
    s += '\'';
    s.append(field);
    s += "' ";
    s.append(what);
    return s;
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && isBlank(s.front())) s.remove_prefix(1);
    while (!s.empty() && isBlank(s.back())) s.remove_suffix(1);
    return s;
}

}  // namespace

std::vector<Line> contentLines(std::string_view text) {
    std::vector<Line> lines;
    // A byte-order mark, as some editors and spreadsheets write UTF-8: not part of the first line
    // (an error quoting the header would show it invisibly, identical to the expected one).
    if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
    int number = 0;
    while (!text.empty()) {
        const size_t end = text.find('\n');
        const std::string_view raw = text.substr(0, end);
        text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
        ++number;
        const std::string_view line = trim(raw);
        if (line.empty() || line.front() == '#') continue;
        lines.push_back({number, line});
    }
    return lines;
}

std::vector<std::string_view> splitFields(std::string_view line, char separator) {
    std::vector<std::string_view> fields;
    if (separator == ' ') {
        size_t i = 0;
        while (i < line.size()) {
            while (i < line.size() && isBlank(line[i])) ++i;
            size_t j = i;
            while (j < line.size() && !isBlank(line[j])) ++j;
            if (j > i) fields.push_back(line.substr(i, j - i));
            i = j;
        }
        return fields;
    }
    for (;;) {
        const size_t end = line.find(separator);
        fields.push_back(trim(line.substr(0, end)));
        if (end == std::string_view::npos) return fields;
        line.remove_prefix(end + 1);
    }
}

std::optional<std::string> parseFinite(std::string_view field, double& out) {
    // from_chars is locale-independent (a German locale must not turn "0.5" into an error) and
    // reports exactly how much it consumed.
    const char* first = field.data();
    const char* last = field.data() + field.size();
    if (first != last && *first == '+') ++first;  // written by some tools; from_chars rejects it
    const auto [ptr, ec] = std::from_chars(first, last, out);
    if (field.empty() || ec == std::errc::invalid_argument || ptr != last)
        return quotedReason(field, "is not a number");
    if (ec == std::errc::result_out_of_range || !std::isfinite(out))
        return quotedReason(field, "is not a finite number");
    return std::nullopt;
}

std::string formatNumber(double v, int precision) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    return buf;
}

std::string located(std::string_view fileName, int line, std::string_view reason) {
    return std::string(fileName) + ":" + std::to_string(line) + ": " + std::string(reason);
}

std::optional<std::string> appendKeyframe(CameraPath& path, Keyframe k, std::string_view fileName, int line) {
    if (auto e = keyframeError(k, path.keys.empty() ? std::nullopt : std::optional(path.keys.back().t),
                               path.keys.empty() ? std::nullopt : std::optional(path.keys.front().t)))
        return located(fileName, line, *e);
    if (!path.keys.empty())
        if (auto e = stepError(path.keys.back(), k)) return located(fileName, line, *e);
    k.pose.orientation = unitOrientation(k.pose.orientation);
    path.keys.push_back(k);
    return std::nullopt;
}

}  // namespace vfc::path_text
