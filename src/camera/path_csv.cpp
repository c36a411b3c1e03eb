// CSV camera paths: `t,px,py,pz,qx,qy,qz,qw[,fov_y]`, fov_y in degrees.
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>

#include "camera/path_io.h"
#include "camera/path_text.h"

namespace vfc {
namespace {

using path_text::formatNumber;

constexpr std::array<std::string_view, 9> kColumns = {"t",  "px", "py", "pz",   "qx",
                                                      "qy", "qz", "qw", "fov_y"};
constexpr size_t kPoseColumns = 8;

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr double kRadPerDeg = std::numbers::pi / 180.0;

// Recognizes the header; returns the column count it announces (8 or 9), or 0.
size_t headerColumns(std::string_view line) {
    const auto fields = path_text::splitFields(line, ',');
    if (fields.size() != kPoseColumns && fields.size() != kColumns.size()) return 0;
    for (size_t i = 0; i < fields.size(); ++i)
        if (fields[i] != kColumns[i]) return 0;
    return fields.size();
}

std::string headerText(size_t columns) {
    std::string s;
    for (size_t i = 0; i < columns; ++i) (s += i ? "," : "") += kColumns[i];
    return s;
}


// fov_y is stored in radians and written in degrees. The written text is the shortest spelling
// (60, not 59.999999999999993) that reads back to the same radians bit for bit when there is one
// within a few ulps of the plain conversion; otherwise the nearest, one ulp off.
std::string degreesText(double radians) {
    const auto readsBack = [&](const std::string& text) {
        double d = 0;
        return !path_text::parseFinite(text, d) && d * kRadPerDeg == radians;
    };
    const double plain = radians * kDegPerRad;
    for (int precision = 15; precision <= 17; ++precision)
        if (std::string text = formatNumber(plain, precision); readsBack(text)) return text;
    for (int offset : {1, -1, 2, -2, 3, -3}) {
        double candidate = plain;
        for (int i = 0; i < std::abs(offset); ++i)
            candidate = std::nextafter(candidate, offset > 0 ? INFINITY : -INFINITY);
        if (std::string text = formatNumber(candidate); readsBack(text)) return text;
    }
    return formatNumber(plain);
}

}  // namespace

std::optional<std::string> parseCsvPath(std::string_view text, std::string_view fileName,
                                        CameraPath& out) {
    using path_text::located;
    const auto lines = path_text::contentLines(text);
    if (lines.empty())
        return std::string(fileName) + ": empty camera path (no header, no keyframes)";
    const size_t columns = headerColumns(lines[0].text);
    if (columns == 0)
        return located(fileName, lines[0].number,
                       "expected the header '" + headerText(kPoseColumns) +
                           "' (optionally ',fov_y'), got '" + std::string(lines[0].text) + "'");
    if (lines.size() == 1)
        return located(fileName, lines[0].number, "camera path has a header but no keyframes");

    CameraPath path;
    path.keys.reserve(lines.size() - 1);
    for (size_t li = 1; li < lines.size(); ++li) {
        const path_text::Line& line = lines[li];
        const auto fields = path_text::splitFields(line.text, ',');
        if (fields.size() != columns)
            return located(fileName, line.number,
                           "expected " + std::to_string(columns) + " columns, got " +
                               std::to_string(fields.size()));
        std::array<double, 9> v{};
        for (size_t c = 0; c < columns; ++c) {
            if (c == kPoseColumns && fields[c].empty()) continue;  // this keyframe sets no fov
            if (auto e = path_text::parseFinite(fields[c], v[c]))
                return located(fileName, line.number, std::string(kColumns[c]) + ": " + *e);
        }
        Keyframe k;
        k.t = v[0];
        k.pose.position = {v[1], v[2], v[3]};
        k.pose.orientation = glm::dquat(v[7], v[4], v[5], v[6]);
        if (columns > kPoseColumns && !fields[kPoseColumns].empty())
            k.fovY = v[kPoseColumns] * kRadPerDeg;
        if (auto e = path_text::appendKeyframe(path, k, fileName, line.number)) return e;
    }
    out = std::move(path);
    return std::nullopt;
}

std::string formatCsvPath(const CameraPath& path) {
    bool anyFov = false;
    for (const Keyframe& k : path.keys) anyFov = anyFov || k.fovY.has_value();
    std::string s = headerText(anyFov ? kColumns.size() : kPoseColumns) + "\n";
    s.reserve(path.keys.size() * 200);
    for (const Keyframe& k : path.keys) {
        const glm::dvec3& p = k.pose.position;
        const glm::dquat& q = k.pose.orientation;
        const double v[8] = {k.t, p.x, p.y, p.z, q.x, q.y, q.z, q.w};
        for (int i = 0; i < 8; ++i) {
            if (i) s += ',';
            s += formatNumber(v[i]);
        }
        if (anyFov) {
            s += ',';
            if (k.fovY) s += degreesText(*k.fovY);
        }
        s += '\n';
    }
    return s;
}

}  // namespace vfc
