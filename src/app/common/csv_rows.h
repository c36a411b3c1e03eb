#pragma once
// CSV pieces that several reports write the same way (headless and viewer --timings, the bench's
// per-frame counters): quoting, printf-style appends, the camera pose and the culling counters.
// One formatter means equal values are equal text in every file.

#include "occlusion/occlusion_stats.h"
#include "vfc/cull/cull_stats.h"
#include "vfc/math/camera_pose.h"

#include <cstdio>
#include <string>

namespace vfc {

// printf into the end of `out`, any length.
template <class... Args>
void appendf(std::string& out, const char* fmt, Args... args) {
    char buf[256];
    const int n = std::snprintf(buf, sizeof buf, fmt, args...);
    if (n < 0) return;
    if (static_cast<size_t>(n) < sizeof buf) {
        out.append(buf, static_cast<size_t>(n));
        return;
    }
    const size_t at = out.size();
    out.resize(at + static_cast<size_t>(n) + 1);
    std::snprintf(out.data() + at, static_cast<size_t>(n) + 1, fmt, args...);
    out.resize(at + static_cast<size_t>(n));
}

// RFC 4180 quoting: culler specs like "vfc-obb:pc,mask" hold commas.
[[nodiscard]] std::string csvField(const std::string& s);

// "px,py,pz,qx,qy,qz,qw" and a pose in full precision (%.17g: the text reads back bit for bit).
inline constexpr const char* kPoseCsvHeader = "px,py,pz,qx,qy,qz,qw";
void appendPoseCsv(std::string& out, const CameraPose& pose);

// The counter columns of kCullCounterColumns, each preceded by a comma.
void appendCounterCsvHeader(std::string& out);
void appendCounterCsv(std::string& out, const CullStats& s);
// The occlusion stage's columns (kOcclusionCounterColumns, then kOcclusionTimeColumns).
void appendOcclusionCsvHeader(std::string& out);
void appendOcclusionCsv(std::string& out, const OcclusionStats& s);

}  // namespace vfc
