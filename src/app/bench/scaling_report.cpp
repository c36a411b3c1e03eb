#include "app/bench/scaling_report.h"

#include "app/bench/bench_stats.h"
#include "app/bench/svg_plot.h"
#include "app/common/csv_rows.h"

#include <nlohmann/json.hpp>

#include <cstdio>

namespace vfc {
namespace {

std::string num(double v, const char* f = "%.2f") { return formatNumber(v, f); }

// 3 significant digits, no exponent: 0.0123, 1.23, 123, 12300.
std::string sig3(double v) {
    if (v == 0) return "0";
    const double a = std::fabs(v);
    return num(v, a >= 100 ? "%.0f" : a >= 10 ? "%.1f" : a >= 1 ? "%.2f" : "%.3f");
}

std::string withThousands(uint64_t n) {
    std::string s = std::to_string(n);
    for (int i = static_cast<int>(s.size()) - 3; i > 0; i -= 3) s.insert(static_cast<size_t>(i), ",");
    return s;
}

// The points of one family, in the order measured (increasing size).
std::vector<std::pair<ScalingFamily, std::vector<const ScalingPoint*>>> byFamily(const std::vector<ScalingPoint>& points) {
    std::vector<std::pair<ScalingFamily, std::vector<const ScalingPoint*>>> out;
    for (const ScalingPoint& p : points) {
        if (out.empty() || out.back().first != p.family) out.push_back({p.family, {}});
        out.back().second.push_back(&p);
    }
    return out;
}

// Whose visible set the scene table quotes: simd-aabb's (the exact box test), else the first culler
// that culls at all.
const VariantMeasurement* visibilityReference(const ScalingPoint& p) {
    if (const VariantMeasurement* v = p.cell.find("simd-aabb")) return v;
    for (const VariantMeasurement& v : p.cell.variants)
        if (v.spec != "none") return &v;
    return nullptr;
}

std::vector<std::string> specsOf(const std::vector<const ScalingPoint*>& pts) {
    std::vector<std::string> specs;
    if (!pts.empty())
        for (const VariantMeasurement& v : pts.front()->cell.variants) specs.push_back(v.spec);
    return specs;
}

// One table: a row per culler, a column per size, `value` of each; with `boldLeast` the least
// of each column (none aside: it culls nothing) in bold.
template <class Value>
std::string sizeTable(const std::vector<const ScalingPoint*>& pts, const std::vector<std::string>& specs, Value value,
                      bool boldLeast) {
    std::string s = "| culler |", rule = "| --- |";
    for (const ScalingPoint* p : pts) s += " " + withThousands(p->cell.leaves) + " leaves |", rule += " ---: |";
    s += "\n" + rule + "\n";
    std::vector<double> least(pts.size(), HUGE_VAL);
    for (size_t i = 0; i < pts.size(); ++i)
        for (const std::string& spec : specs)
            if (spec != "none") least[i] = std::min(least[i], value(*pts[i], *pts[i]->cell.find(spec)));
    for (const std::string& spec : specs) {
        s += "| `" + spec + "` |";
        for (size_t i = 0; i < pts.size(); ++i) {
            const double v = value(*pts[i], *pts[i]->cell.find(spec));
            s += boldLeast && spec != "none" && v == least[i] ? " **" + sig3(v) + "** |" : " " + sig3(v) + " |";
        }
        s += "\n";
    }
    return s;
}

// Who is fastest at each size, the runner-up and what the counters say.
std::string winnersTable(const std::vector<const ScalingPoint*>& pts) {
    std::string s = "| leaves | fastest | µs/frame | runner-up | its µs/frame | ratio | nodes visited/frame (fastest, runner-up) | visible leaves/frame |\n"
                    "| ---: | --- | ---: | --- | ---: | ---: | ---: | ---: |\n";
    for (const ScalingPoint* p : pts) {
        const VariantMeasurement *best = nullptr, *second = nullptr;
        for (const VariantMeasurement& v : p->cell.variants) {
            if (v.spec == "none") continue;  // culls nothing: not a contender
            const double t = scalingFigures(*p, v).microsPerFrame;
            if (!best || t < scalingFigures(*p, *best).microsPerFrame) {
                second = best;
                best = &v;
            } else if (!second || t < scalingFigures(*p, *second).microsPerFrame) {
                second = &v;
            }
        }
        if (!best || !second) continue;
        const ScalingFigures a = scalingFigures(*p, *best), b = scalingFigures(*p, *second);
        s += "| " + withThousands(p->cell.leaves) + " | `" + best->spec + "` | " + sig3(a.microsPerFrame) + " | `" +
             second->spec + "` | " + sig3(b.microsPerFrame) + " | " + num(b.microsPerFrame / a.microsPerFrame) + " | " +
             sig3(a.nodesVisitedPerFrame) + ", " + sig3(b.nodesVisitedPerFrame) + " | " +
             sig3(a.visibleLeavesPerFrame) + " |\n";
    }
    return s;
}

std::string markdown(const BenchContext& ctx, const std::vector<ScalingPoint>& points) {
    std::string s = "# Scaling study (`vfcview bench --scaling`)\n\n" + machineLines(ctx);
    s += "- Walk: general navigation along x through the scene's centre, " + num(2 * kScalingWalkHalfLength, "%.0f") +
         " m, " + std::to_string(ctx.frames) + " frames, seed " + std::to_string(ctx.seed) + "; " + ctx.projection +
         "\n";
    s += "- " + std::to_string(ctx.repeats) +
         " interleaved rounds; times are medians over rounds (min–max in results.csv); memory is the heap a "
         "culler holds after bind, per hierarchy node\n\n";
    for (const auto& [family, pts] : byFamily(points)) {
        const std::string name(scalingFamilyName(family));
        const std::vector<std::string> specs = specsOf(pts);
        s += "## " + name + "\n\n";
        const VariantMeasurement* ref = visibilityReference(*pts.front());
        s += "| leaves | nodes | scene build (ms) | scene bytes per node | visible leaves per frame" +
             (ref ? " (`" + ref->spec + "`)" : std::string()) + " |\n| ---: | ---: | ---: | ---: | ---: |\n";
        for (const ScalingPoint* p : pts) {
            const VariantMeasurement* r = ref ? p->cell.find(ref->spec) : nullptr;
            s += "| " + withThousands(p->cell.leaves) + " | " + withThousands(p->cell.nodes) + " | " +
                 num(p->sceneMillis, "%.1f") + " | " +
                 num(p->cell.nodes ? double(p->sceneBytes) / p->cell.nodes : 0, "%.0f") + " | " +
                 (r ? sig3(scalingFigures(*p, *r).visibleLeavesPerFrame) : "") + " |\n";
        }
        for (const ScalingPoint* p : pts)
            if (p->groups > 1)
                s += "\nAt " + withThousands(p->cell.leaves) + " leaves the cullers were bound in " + std::to_string(p->groups) +
                     " groups, one after the other (memory), each group interleaved with `" + kScalingReference + "`.\n";
        s += "\n### Cull time, µs per frame\n\n" +
             sizeTable(pts, specs, [](const ScalingPoint& p, const VariantMeasurement& v) { return scalingFigures(p, v).microsPerFrame; }, true);
        s += "\n### Who wins\n\n" + winnersTable(pts);
        s += "\n### ns per visited node\n\n" +
             sizeTable(pts, specs, [](const ScalingPoint& p, const VariantMeasurement& v) { return scalingFigures(p, v).nanosPerVisitedNode; }, false);
        s += "\n### Nodes visited per frame\n\n" +
             sizeTable(pts, specs, [](const ScalingPoint& p, const VariantMeasurement& v) { return scalingFigures(p, v).nodesVisitedPerFrame; }, false);
        s += "\n### Memory: the culler's own bytes per hierarchy node\n\n" +
             sizeTable(pts, specs, [](const ScalingPoint& p, const VariantMeasurement& v) { return scalingFigures(p, v).bytesPerNode; }, false);
        s += "\n### Build: Culler::bind, ms\n\n" +
             sizeTable(pts, specs, [](const ScalingPoint& p, const VariantMeasurement& v) { return scalingFigures(p, v).bindMillis; }, false);
        s += "\n![µs per frame](scaling_" + name + "_us_per_frame.svg)\n\n";
    }
    return s;
}

std::string csv(const std::vector<ScalingPoint>& points) {
    std::string out = "family,requested_leaves,leaves,nodes,scene_ms,scene_bytes,culler,us_per_frame,us_per_frame_min,"
                      "us_per_frame_max,ns_per_visited_node,nodes_visited_per_frame,visible_leaves_per_frame,bind_ms,"
                      "bind_bytes,bytes_per_node\n";
    for (const ScalingPoint& p : points)
        for (const VariantMeasurement& v : p.cell.variants) {
            const ScalingFigures f = scalingFigures(p, v);
            appendf(out, "%s,%llu,%u,%u,%.3f,%lld,%s,%.4f,%.4f,%.4f,%.4f,%.2f,%.2f,%.3f,%lld,%.3f\n",
                    std::string(scalingFamilyName(p.family)).c_str(), static_cast<unsigned long long>(p.requestedLeaves),
                    p.cell.leaves, p.cell.nodes, p.sceneMillis, static_cast<long long>(p.sceneBytes),
                    csvField(v.spec).c_str(), f.microsPerFrame, f.microsMin, f.microsMax, f.nanosPerVisitedNode,
                    f.nodesVisitedPerFrame, f.visibleLeavesPerFrame, f.bindMillis, static_cast<long long>(v.bindBytes),
                    f.bytesPerNode);
        }
    return out;
}

nlohmann::json json(const BenchContext& ctx, const std::vector<ScalingPoint>& points) {
    nlohmann::json j;
    j["machine"] = {{"cpu", ctx.cpu}, {"cores", ctx.cores}, {"build", ctx.buildType}, {"flags", ctx.flags},
                    {"revision", ctx.gitRevision}, {"date", ctx.date}, {"pinning", ctx.pinning}};
    j["walk"] = {{"frames", ctx.frames}, {"repeats", ctx.repeats}, {"seed", ctx.seed}, {"projection", ctx.projection},
                 {"length_m", 2 * kScalingWalkHalfLength}, {"quick", ctx.quick}};
    for (const ScalingPoint& p : points) {
        nlohmann::json point = {{"family", scalingFamilyName(p.family)}, {"requested_leaves", p.requestedLeaves},
                                {"leaves", p.cell.leaves},  {"nodes", p.cell.nodes},
                                {"scene_ms", p.sceneMillis}, {"scene_bytes", p.sceneBytes},
                                {"culler_groups", p.groups}};
        for (const VariantMeasurement& v : p.cell.variants) {
            const ScalingFigures f = scalingFigures(p, v);
            point["cullers"].push_back({{"spec", v.spec},
                                        {"us_per_frame", f.microsPerFrame},
                                        {"path_us_per_round", v.pathMicros},
                                        {"ns_per_visited_node", f.nanosPerVisitedNode},
                                        {"nodes_visited_per_frame", f.nodesVisitedPerFrame},
                                        {"visible_leaves_per_frame", f.visibleLeavesPerFrame},
                                        {"bind_ms", f.bindMillis},
                                        {"bind_bytes", v.bindBytes}});
        }
        j["points"].push_back(point);
    }
    return j;
}

template <class Value>
std::string plot(const std::string& title, const std::vector<const ScalingPoint*>& pts, Value value,
                 const std::string& yLabel) {
    std::vector<double> xs;
    for (const ScalingPoint* p : pts) xs.push_back(p->cell.leaves);
    std::vector<ChartSeries> series;
    for (const std::string& spec : specsOf(pts)) {
        ChartSeries s{spec, {}};
        for (const ScalingPoint* p : pts) s.values.push_back(value(*p, *p->cell.find(spec)));
        series.push_back(std::move(s));
    }
    return svgLogLogChart(title, xs, series, "leaves", yLabel);
}

}  // namespace

ScalingFigures scalingFigures(const ScalingPoint& p, const VariantMeasurement& v) {
    ScalingFigures f;
    const double frames = std::max(1, p.cell.frames);
    const Spread t = spreadOf(v.pathMicros);
    f.microsPerFrame = t.median / frames;
    f.microsMin = t.min / frames;
    f.microsMax = t.max / frames;
    f.nodesVisitedPerFrame = double(v.totals.nodesVisited) / frames;
    f.visibleLeavesPerFrame = double(v.totals.visibleLeaves) / frames;
    f.nanosPerVisitedNode = v.totals.nodesVisited ? 1000.0 * f.microsPerFrame / f.nodesVisitedPerFrame : 0.0;
    f.bytesPerNode = p.cell.nodes ? double(v.bindBytes) / p.cell.nodes : 0.0;
    f.bindMillis = v.bindMillis;
    return f;
}

std::optional<std::string> writeScalingReport(const std::string& dir, const BenchContext& ctx,
                                              const std::vector<ScalingPoint>& points) {
    std::vector<std::pair<std::string, std::string>> files = {
        {"report.md", markdown(ctx, points)}, {"results.csv", csv(points)}, {"results.json", json(ctx, points).dump(1)}};
    for (const auto& [family, pts] : byFamily(points)) {
        const std::string name(scalingFamilyName(family));
        files.push_back({"scaling_" + name + "_us_per_frame.svg",
                         plot(name + ": cull time per frame along the fixed walk", pts,
                              [](const ScalingPoint& p, const VariantMeasurement& v) { return scalingFigures(p, v).microsPerFrame; },
                              "µs per frame (median)")});
        files.push_back({"scaling_" + name + "_ns_per_node.svg",
                         plot(name + ": time per visited node", pts,
                              [](const ScalingPoint& p, const VariantMeasurement& v) { return scalingFigures(p, v).nanosPerVisitedNode; },
                              "ns per visited node")});
        files.push_back({"scaling_" + name + "_bytes_per_node.svg",
                         plot(name + ": the culler's own memory", pts,
                              [](const ScalingPoint& p, const VariantMeasurement& v) { return scalingFigures(p, v).bytesPerNode; },
                              "bytes per hierarchy node")});
    }
    return writeReportFiles(dir, files);
}

}  // namespace vfc
