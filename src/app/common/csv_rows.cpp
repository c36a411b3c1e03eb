#include "app/common/csv_rows.h"

#include <cinttypes>

namespace vfc {

std::string csvField(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string out = "\"";
    for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

void appendPoseCsv(std::string& out, const CameraPose& pose) {
    const auto& p = pose.position;
    const auto& q = pose.orientation;
    appendf(out, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g", p.x, p.y, p.z, q.x, q.y, q.z, q.w);
}

void appendCounterCsvHeader(std::string& out) {
    for (const CullCounterColumn& c : kCullCounterColumns) (out += ',') += c.name;
}

void appendCounterCsv(std::string& out, const CullStats& s) {
    for (const CullCounterColumn& c : kCullCounterColumns) appendf(out, ",%" PRIu64, s.*c.field);
}

void appendOcclusionCsvHeader(std::string& out) {
    for (const OcclusionCounterColumn& c : kOcclusionCounterColumns) (out += ',') += c.name;
    for (const OcclusionTimeColumn& c : kOcclusionTimeColumns) (out += ',') += c.name;
}

void appendOcclusionCsv(std::string& out, const OcclusionStats& s) {
    for (const OcclusionCounterColumn& c : kOcclusionCounterColumns) appendf(out, ",%" PRIu64, s.*c.field);
    for (const OcclusionTimeColumn& c : kOcclusionTimeColumns) appendf(out, ",%.4f", s.*c.field);
}

}  // namespace vfc
