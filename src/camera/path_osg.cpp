// OSG animation paths (osgGA::AnimationPath::read/write): `time px py pz qx qy qz qw` per line.
#include <array>

#include "camera/path_io.h"
#include "camera/path_text.h"

namespace vfc {

std::optional<std::string> parseOsgPath(std::string_view text, std::string_view fileName,
                                        CameraPath& out) {
    using path_text::located;
    constexpr std::array<const char*, 8> kNames = {"time", "px", "py", "pz",
                                                   "qx",   "qy", "qz", "qw"};
    const auto lines = path_text::contentLines(text);
    if (lines.empty()) return std::string(fileName) + ": empty camera path (no control points)";

    CameraPath path;
    path.keys.reserve(lines.size());
    for (const path_text::Line& line : lines) {
        const auto fields = path_text::splitFields(line.text, ' ');
        if (fields.size() != kNames.size())
            return located(fileName, line.number,
                           "expected 8 numbers (time px py pz qx qy qz qw), got " +
                               std::to_string(fields.size()));
        std::array<double, 8> v{};
        for (size_t c = 0; c < fields.size(); ++c)
            if (auto e = path_text::parseFinite(fields[c], v[c]))
                return located(fileName, line.number, std::string(kNames[c]) + ": " + *e);
        Keyframe k;
        k.t = v[0];
        k.pose.position = {v[1], v[2], v[3]};
        k.pose.orientation = glm::dquat(v[7], v[4], v[5], v[6]);
        // OSG keeps control points in a map, so a repeated time silently replaces the earlier
        // point there; here it is an error, like in CSV, so that no pose is dropped unnoticed.
        if (auto e = path_text::appendKeyframe(path, k, fileName, line.number)) return e;
    }
    out = std::move(path);
    return std::nullopt;
}

std::string formatOsgPath(const CameraPath& path) {
    std::string out;
    out.reserve(path.keys.size() * 200);
    for (const Keyframe& k : path.keys) {
        const glm::dvec3& p = k.pose.position;
        const glm::dquat& q = k.pose.orientation;
        const double v[8] = {k.t, p.x, p.y, p.z, q.x, q.y, q.z, q.w};
        for (int i = 0; i < 8; ++i) (out += i ? " " : "") += path_text::formatNumber(v[i]);
        out += '\n';
    }
    return out;
}

}  // namespace vfc
