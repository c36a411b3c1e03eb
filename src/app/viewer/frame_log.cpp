#include "app/viewer/frame_log.h"

#include "app/atomic_file.h"

#include <cinttypes>
#include <cstdio>

namespace vfc {

void FrameLog::add(int frame, const std::string& culler, const CullStats& s, double frameMs, uint64_t drawCalls) {
    char row[256];
    std::snprintf(row, sizeof row, "%d,\"%s\",%.3f,%.3f,%" PRIu64 ",%" PRIu64 ",%" PRIu64 ",%" PRIu64 "\n", frame,
                  culler.c_str(), s.cullMicros, frameMs, s.visibleLeaves, s.visibleTriangles, drawCalls,
                  s.nodesVisited);
    csv_ += row;
}

std::optional<std::string> FrameLog::write(const std::string& path) const {
    if (auto e = prepareOutputFolder(path)) return e;
    return writeFileAtomically(path, csv_);
}

}  // namespace vfc
