#include "app/viewer/frame_log.h"

#include "app/common/atomic_file.h"
#include "app/common/csv_rows.h"

#include <cinttypes>

namespace vfc {

FrameLog::FrameLog() {
    csv_ = std::string("frame,culler,occlusion,") + kPoseCsvHeader +
           ",cull_us,refit_us,frame_ms,submit_ms,draw_calls,draw_commands,gpu_culled_leaves,triangles_submitted,depth_seeded";
    appendCounterCsvHeader(csv_);
    appendOcclusionCsvHeader(csv_);
    csv_ += '\n';
}

void FrameLog::add(const FrameLogRow& r) {
    appendf(csv_, "%d,%s,%s,", r.frame, csvField(r.culler).c_str(), csvField(r.occlusion).c_str());
    appendPoseCsv(csv_, r.pose);
    appendf(csv_, ",%.3f,%.3f,%.4f,%.4f,%" PRIu64 ",%" PRIu64 ",%" PRIu64 ",%" PRIu64 ",%d", r.stats.cullMicros,
            r.refitMicros, r.frameMs, r.draw.submitMs, r.draw.drawCalls, r.draw.commands, r.draw.gpuCulledLeaves,
            r.draw.triangles, r.draw.depthSeeded ? 1 : 0);
    appendCounterCsv(csv_, r.stats);
    appendOcclusionCsv(csv_, r.occlusionStats);
    csv_ += '\n';
}

std::optional<std::string> FrameLog::write(const std::string& path) const {
    if (auto e = prepareOutputFolder(path)) return e;
    return writeFileAtomically(path, csv_);
}

}  // namespace vfc
