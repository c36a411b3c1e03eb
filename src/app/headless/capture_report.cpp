#include "app/headless/capture_report.h"

#include "app/common/build_info.h"
#include "app/common/csv_rows.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>

namespace vfc {
namespace {

double perLeaf(uint64_t bytes, uint64_t leaves) {
    return leaves ? static_cast<double>(bytes) / static_cast<double>(leaves) : 0.0;
}

nlohmann::json toJson(const Distribution& d) {
    return {{"mean", d.mean}, {"median", d.median}, {"p95", d.p95}, {"min", d.min}, {"max", d.max}};
}

}  // namespace

Distribution distributionOf(std::vector<double> v) {
    Distribution d;
    if (v.empty()) return d;
    std::sort(v.begin(), v.end());
    double sum = 0;
    for (double x : v) sum += x;
    const size_t n = v.size();
    d.mean = sum / static_cast<double>(n);
    d.median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    d.p95 = v[std::min(n - 1, static_cast<size_t>(std::ceil(0.95 * static_cast<double>(n))) - 1)];
    d.min = v.front();
    d.max = v.back();
    return d;
}

std::string timingsCsv(const CaptureContext& ctx, const std::vector<FrameRecord>& records) {
    std::string out = std::string("frame,culler,occlusion,t,") + kPoseCsvHeader +
                      ",fov_y_deg,cull_us,refit_us,draw_ms,frame_ms,submit_ms,gpu_ms,readback_ms,write_ms,rss_mib,draw_calls,"
                      "draw_commands,gpu_culled_leaves,triangles_submitted,depth_seeded";
    appendCounterCsvHeader(out);
    appendOcclusionCsvHeader(out);
    out += '\n';
    for (const FrameRecord& r : records) {
        appendf(out, "%d,%s,%s,%.9g,", r.frame, csvField(ctx.cullers[r.culler]).c_str(),
                csvField(ctx.occluders[r.occluder]).c_str(), r.t);
        appendPoseCsv(out, r.pose);
        appendf(out, ",%.9g,%.3f,%.3f,%.4f,%.4f,%.4f,", r.fovY * 180.0 / M_PI, r.cull.cullMicros, r.refitMicros, r.drawMs,
                r.frameMs, r.draw.submitMs);
        if (r.gpuMs) appendf(out, "%.4f", *r.gpuMs);
        appendf(out, ",%.4f,%.4f,%.1f,%" PRIu64 ",%" PRIu64 ",%" PRIu64 ",%" PRIu64 ",%d", r.readbackMs, r.writeMs,
                r.rssMib, r.draw.drawCalls, r.draw.commands, r.draw.gpuCulledLeaves, r.draw.triangles,
                r.draw.depthSeeded ? 1 : 0);
        appendCounterCsv(out, r.cull);
        appendOcclusionCsv(out, r.occlusion);
        out += '\n';
    }
    return out;
}

std::string summaryJson(const CaptureContext& ctx, const std::vector<FrameRecord>& records) {
    using nlohmann::json;
    json context = {
        {"vfcview_version", buildInfo().version},
        {"build_type", buildInfo().buildType},
        {"git_revision", buildInfo().gitRevision},
        {"gl_vendor", ctx.glVendor},
        {"gl_renderer", ctx.glRenderer},
        {"gl_version", ctx.glVersion},
        {"backend", ctx.backend},
        {"gpu_timer", ctx.gpuTimer},
        {"submit", ctx.submit},
        {"resolution", {{"width", ctx.width}, {"height", ctx.height}}},
        {"projection",
         {{"fov_y_deg", ctx.projection.fovY() * 180.0 / M_PI},
          {"aspect", ctx.projection.aspect()},
          {"near", ctx.projection.nearDist},
          {"far", ctx.projection.farDist}}},
        {"scene",
         {{"name", ctx.sceneName},
          {"source", ctx.sceneSource},
          {"hash_fnv1a64", ctx.sceneHash},
          {"triangles", ctx.sceneTriangles},
          {"draw_items", ctx.sceneDrawItems},
          {"hierarchy", ctx.hierarchy},
          {"hierarchy_nodes", ctx.hierarchyNodes},
          {"hierarchy_leaves", ctx.hierarchyLeaves},
          {"animated", ctx.animate}}},
        {"camera_path", ctx.cameraPath.empty() ? json(nullptr)
                                               : json{{"file", ctx.cameraPath}, {"hash_fnv1a64", ctx.cameraPathHash}}},
        {"frames", ctx.frames},
        {"warmup", ctx.warmup},
        {"wall_s", ctx.wallSeconds},
        {"peak_rss_mib", ctx.peakRssMib},
        {"memory",
         {{"scene_cpu_bytes", ctx.sceneCpuBytes},
          {"scene_cpu_bytes_per_leaf", perLeaf(ctx.sceneCpuBytes, ctx.hierarchyLeaves)},
          {"gpu_scene_bytes", ctx.gpuSceneBytes},
          {"gpu_scene_bytes_per_leaf", perLeaf(ctx.gpuSceneBytes, ctx.hierarchyLeaves)},
          {"gpu_stream_bytes", ctx.gpuStreamBytes}}},
    };
    if (ctx.referenceMismatches >= 0) context["reference_mismatches"] = ctx.referenceMismatches;
    // One entry per culler and occluder, named by the culler alone when no occlusion stage ran
    // (the shape of earlier summaries), else "culler+occluder".
    json cullers = json::object();
    const bool frustumOnly = ctx.occluders.size() == 1 && ctx.occluders[0] == "none";
    for (size_t c = 0; c < ctx.cullers.size(); ++c)
        for (size_t k = 0; k < ctx.occluders.size(); ++k) {
            std::vector<double> cullUs, occlusionMs, frameMs, drawMs, submitMs, gpuMs;
            double leaves = 0, drawn = 0, triangles = 0, calls = 0, commands = 0;
            for (const FrameRecord& r : records) {
                if (r.culler != c || r.occluder != k) continue;
                cullUs.push_back(r.cull.cullMicros);
                occlusionMs.push_back(r.occlusion.cpuMs);
                frameMs.push_back(r.frameMs);
                drawMs.push_back(r.drawMs);
                submitMs.push_back(r.draw.submitMs);
                calls += static_cast<double>(r.draw.drawCalls);
                commands += static_cast<double>(r.draw.commands);
                if (r.gpuMs) gpuMs.push_back(*r.gpuMs);
                leaves += static_cast<double>(r.cull.visibleLeaves);
                drawn += static_cast<double>(leavesDrawn(r));
                triangles += static_cast<double>(r.draw.triangles);
            }
            if (cullUs.empty()) continue;
            const double n = static_cast<double>(cullUs.size());
            json entry = {{"culler", ctx.cullers[c]},
                          {"occlusion", ctx.occluders[k]},
                          {"frames", cullUs.size()},
                          {"cull_us", toJson(distributionOf(cullUs))},
                          {"occlusion_ms", toJson(distributionOf(occlusionMs))},
                          {"draw_ms", toJson(distributionOf(drawMs))},
                          {"submit_ms", toJson(distributionOf(submitMs))},
                          {"frame_ms", toJson(distributionOf(frameMs))},
                          {"mean_visible_leaves", leaves / n},
                          {"mean_drawn_leaves", drawn / n},
                          {"mean_triangles_submitted", triangles / n},
                          {"mean_draw_calls", calls / n},
                          {"mean_draw_commands", commands / n}};
            entry["gpu_ms"] = gpuMs.empty() ? json("unavailable") : toJson(distributionOf(gpuMs));
            cullers[frustumOnly ? ctx.cullers[c] : ctx.cullers[c] + "+" + ctx.occluders[k]] = std::move(entry);
        }
    return json{{"context", std::move(context)}, {"cullers", std::move(cullers)}}.dump(2) + "\n";
}

void VisibleDump::add(int frame, const std::string& culler, const CullHierarchy& h, const VisibleSet& visible) {
    appendf(text_, "%d,%s,%" PRIu64 ",", frame, csvField(culler).c_str(), visible.leafCount());
    bool first = true;
    for (const LeafRange& r : visible.ranges())
        for (uint32_t leaf = r.begin; leaf < r.end; ++leaf) {
            appendf(text_, first ? "%u" : " %u", h.leafNode[leaf]);
            first = false;
        }
    text_ += '\n';
}

}  // namespace vfc
