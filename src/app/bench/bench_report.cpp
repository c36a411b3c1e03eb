#include "app/bench/bench_report.h"

#include "app/common/atomic_file.h"
#include "app/bench/bench_plan.h"
#include "app/bench/bench_stats.h"
#include "app/bench/svg_plot.h"
#include "app/common/csv_rows.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <map>
#include <set>

namespace vfc {
namespace {

std::string num(double v, const char* f = "%.2f") { return formatNumber(v, f); }

std::string columnTitle(const std::string& path) {
    if (path == "general") return "general navigation";
    if (path == "random") return "random user nav.";
    if (path == "rotation") return "pure rotation";
    if (path == "translation") return "pure translation";
    return path;
}

int paperColumn(const std::string& path) {
    return path == "general" ? 0 : path == "random" ? 1 : path == "rotation" ? 2 : path == "translation" ? 3 : -1;
}

double perFrame(const BenchCell& c, uint64_t total) { return c.frames ? double(total) / c.frames : 0.0; }

// Cells grouped by scene, keeping the order they were measured in.
std::vector<std::pair<std::string, std::vector<const BenchCell*>>> byScene(const std::vector<BenchCell>& cells) {
    std::vector<std::pair<std::string, std::vector<const BenchCell*>>> out;
    for (const BenchCell& c : cells) {
        if (out.empty() || out.back().first != c.scene) out.push_back({c.scene, {}});
        out.back().second.push_back(&c);
    }
    return out;
}

std::string speedupTable(const std::string& scene, const std::vector<const BenchCell*>& cells, BenchGroup g) {
    const auto table = paperTable(g, scene);
    std::string s = "| Algorithm | spec |";
    std::string rule = "| --- | --- |";
    for (const BenchCell* c : cells) s += " " + columnTitle(c->path) + " |", rule += " --- |";
    s += "\n" + rule + "\n";
    for (const BenchRow& row : benchRows()) {
        if (row.group != g) continue;
        s += "| " + std::string(row.label) + (row.inPaper ? "" : " *(ours)*") + " | `" + std::string(row.spec) + "` |";
        for (const BenchCell* c : cells) {
            const Spread sp = speedup(*c, baselineSpec(g), row.spec);
            s += " **" + num(sp.median) + "** " + num(sp.min) + "–" + num(sp.max);
            const int col = paperColumn(c->path);
            if (table && col >= 0 && row.inPaper)
                if (auto p = paperSpeedup(*table, row.label, col)) s += " (" + num(*p, "%.2g") + ")";
            s += " |";
        }
        s += "\n";
    }
    s += "| *baseline `" + std::string(baselineSpec(g)) + "`, µs per frame* | |";
    for (const BenchCell* c : cells) {
        const Spread t = microsPerFrame(*c, baselineSpec(g));
        s += " " + num(t.median) + " µs |";
    }
    return s + "\n";
}

std::string counterTable(const BenchCell& c) {
    std::string s =
        "| spec | µs/frame | nodes visited | plane tests | outside | inside | pc hits | octant uses | masked planes | "
        "TR early-outs | paired planes | cone rejects | visible leaves |\n"
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
    for (const VariantMeasurement& v : c.variants) {
        const CullStats& t = v.totals;
        s += "| `" + v.spec + "` | " + num(microsPerFrame(c, v.spec).median) + " | " +
             num(perFrame(c, t.nodesVisited), "%.0f") + " | " + num(perFrame(c, t.planeTests), "%.0f") + " | " +
             num(perFrame(c, t.outside), "%.0f") + " | " + num(perFrame(c, t.inside), "%.0f") + " | " +
             num(perFrame(c, t.coherencyHits), "%.0f") + " | " + num(perFrame(c, t.octantUses), "%.0f") + " | " +
             num(perFrame(c, t.maskedPlanes), "%.0f") + " | " + num(perFrame(c, t.trEarlyOuts), "%.0f") + " | " +
             num(perFrame(c, t.pairedPlanes), "%.0f") + " | " + num(perFrame(c, t.coneRejects), "%.0f") + " | " +
             num(perFrame(c, t.visibleLeaves), "%.0f") + " |\n";
    }
    return s;
}

// The best AABB row (paper rows and ours) per cell, against the targets of the benchmark issue.
std::string targetsSection(const std::vector<BenchCell>& cells) {
    std::string s = "## Targets\n\n| scene | navigation | best AABB/OBB row | speedup | target | best sphere row | "
                    "speedup | target |\n| --- | --- | --- | --- | --- | --- | --- | --- |\n";
    for (const BenchCell& c : cells) {
        std::string bestBox, bestSphere;
        double box = 0, sphere = 0;
        for (const BenchRow& r : benchRows()) {
            const double sp = speedup(c, baselineSpec(r.group), r.spec).median;
            if (r.group == BenchGroup::Aabb && sp > box) box = sp, bestBox = std::string(r.spec);
            if (r.group != BenchGroup::Aabb && sp > sphere) sphere = sp, bestSphere = std::string(r.spec);
        }
        const double boxTarget = c.path == "translation" ? 8.0 : 3.0;
        const bool targeted = c.scene == "factory" && (c.path == "general" || c.path == "translation");
        s += "| " + c.scene + " | " + c.path + " | `" + bestBox + "` | " + num(box) + " | " +
             (targeted ? (box >= boxTarget ? "≥ " : "**below** ") + num(boxTarget, "%.0f") : std::string("–")) +
             " | `" + bestSphere + "` | " + num(sphere) + " | " +
             (c.scene == "factory" ? (sphere >= 1.2 ? "≥ 1.2" : "**below** 1.2") : std::string("–")) + " |\n";
    }
    return s + "\n";
}

std::string markdown(const BenchContext& ctx, const std::vector<BenchCell>& cells) {
    std::string s = "# vfcview bench: Assarsson & Möller, Tables 1–9, on this machine\n\n" + machineLines(ctx);
    s += "- Paths: " + std::to_string(ctx.frames) + " fixed-step frames, seed " + std::to_string(ctx.seed) +
         "; projection " + ctx.projection + "\n";
    s += "- Method: warm-up and a counting pass, then " + std::to_string(ctx.repeats) +
         " rounds in which every variant culls the whole path once, in an order rotated each round; temporal caches "
         "cleared at the start of each pass. Culling only, no rendering.\n\n";
    s += "Each cell: **median** speedup over the rounds (baseline time / variant time, both from the same round), "
         "then min–max over the rounds, then the paper's figure in parentheses where it has one.\n\n";
    for (const auto& [scene, sceneCells] : byScene(cells)) {
        for (BenchGroup g : {BenchGroup::Aabb, BenchGroup::Sphere, BenchGroup::Simple}) {
            const auto table = paperTable(g, scene);
            s += "## " + (table ? "Table " + std::to_string(*table) + ": " : std::string()) + scene + " — " +
                 std::string(groupTitle(g)) + "\n\n";
            s += speedupTable(scene, sceneCells, g) + "\n";
        }
        for (const BenchCell* c : sceneCells) {
            s += "### Counters per frame: " + scene + ", " + columnTitle(c->path) + " (" + std::to_string(c->nodes) +
                 " nodes, " + std::to_string(c->leaves) + " leaves)\n\n" + counterTable(*c) + "\n";
        }
        s += "![speedups](speedup_" + scene + ".svg)\n\n";
        s += "![cull time per frame](frametime_" + scene + "_" + sceneCells.front()->path + ".svg)\n\n";
    }
    return s + targetsSection(cells);
}

std::string csv(const std::vector<BenchCell>& cells) {
    std::string s = "scene,path,group,spec,label,frames,rounds,us_per_frame_median,us_per_frame_min,us_per_frame_max,"
                    "speedup_median,speedup_min,speedup_max,paper_speedup,nodes_visited,plane_tests,outside,inside,"
                    "coherency_hits,octant_uses,masked_planes,tr_early_outs,paired_planes,cone_rejects,visible_leaves\n";
    const char* groups[] = {"aabb", "sphere", "simple"};
    for (const BenchCell& c : cells) {
        for (const BenchRow& r : benchRows()) {
            const VariantMeasurement* v = c.find(r.spec);
            if (!v) continue;
            const Spread t = microsPerFrame(c, r.spec), sp = speedup(c, baselineSpec(r.group), r.spec);
            const auto table = paperTable(r.group, c.scene);
            const int col = paperColumn(c.path);
            std::string paper;
            if (table && col >= 0 && r.inPaper)
                if (auto p = paperSpeedup(*table, r.label, col)) paper = num(*p, "%.3g");
            const CullStats& k = v->totals;
            s += c.scene + "," + c.path + "," + groups[int(r.group)] + ",\"" + std::string(r.spec) + "\",\"" +
                 std::string(r.label) + "\"," + std::to_string(c.frames) + "," + std::to_string(v->pathMicros.size()) +
                 "," + num(t.median, "%.4f") + "," + num(t.min, "%.4f") + "," + num(t.max, "%.4f") + "," +
                 num(sp.median, "%.4f") + "," + num(sp.min, "%.4f") + "," + num(sp.max, "%.4f") + "," + paper;
            for (uint64_t n : {k.nodesVisited, k.planeTests, k.outside, k.inside, k.coherencyHits, k.octantUses,
                               k.maskedPlanes, k.trEarlyOuts, k.pairedPlanes, k.coneRejects, k.visibleLeaves})
                s += "," + num(perFrame(c, n), "%.2f");
            s += "\n";
        }
    }
    return s;
}

nlohmann::json json(const BenchContext& ctx, const std::vector<BenchCell>& cells) {
    nlohmann::json j;
    j["context"] = {{"cpu", ctx.cpu},         {"cores", ctx.cores},         {"compiler", ctx.compiler},
                    {"build_type", ctx.buildType}, {"flags", ctx.flags},    {"git_revision", ctx.gitRevision},
                    {"date", ctx.date},       {"pinning", ctx.pinning},     {"projection", ctx.projection},
                    {"frames", ctx.frames},   {"rounds", ctx.repeats},      {"seed", ctx.seed},
                    {"quick", ctx.quick}};
    for (const BenchCell& c : cells) {
        nlohmann::json cell = {{"scene", c.scene}, {"path", c.path},     {"frames", c.frames},
                               {"nodes", c.nodes}, {"leaves", c.leaves}, {"triangles", c.triangles}};
        for (const VariantMeasurement& v : c.variants) {
            const CullStats& k = v.totals;
            cell["variants"].push_back({{"spec", v.spec},
                                        {"path_us_per_round", v.pathMicros},
                                        {"frame_us", v.frameMicros},
                                        {"totals",
                                         {{"nodes_visited", k.nodesVisited}, {"plane_tests", k.planeTests},
                                          {"outside", k.outside}, {"inside", k.inside},
                                          {"intersecting", k.intersecting}, {"coherency_hits", k.coherencyHits},
                                          {"octant_uses", k.octantUses}, {"masked_planes", k.maskedPlanes},
                                          {"tr_early_outs", k.trEarlyOuts}, {"paired_planes", k.pairedPlanes},
                                          {"cone_rejects", k.coneRejects}, {"visible_leaves", k.visibleLeaves},
                                          {"visible_triangles", k.visibleTriangles}}}});
        }
        j["cells"].push_back(cell);
    }
    return j;
}

std::string speedupPlot(const std::string& scene, const std::vector<const BenchCell*>& cells) {
    std::vector<std::string> categories;
    std::vector<const BenchRow*> rows;
    for (const BenchRow& r : benchRows()) {
        categories.emplace_back(r.spec);
        rows.push_back(&r);
    }
    std::vector<ChartSeries> series;
    for (const BenchCell* c : cells) {
        ChartSeries s{columnTitle(c->path), {}};
        for (const BenchRow* r : rows) s.values.push_back(speedup(*c, baselineSpec(r->group), r->spec).median);
        series.push_back(std::move(s));
    }
    return svgBarChart(scene + ": speedup over the baseline (clip-aabb for boxes, exact-sphere for spheres)",
                       categories, series, "speedup (median)");
}

std::string frameTimePlot(const BenchCell& c) {
    std::vector<ChartSeries> series;
    for (const char* spec : {"clip-aabb", "vfc-aabb", "vfc-aabb:pc,tr", "simd-aabb", "exact-sphere", "simple-sphere"})
        if (const VariantMeasurement* v = c.find(spec)) series.push_back({spec, v->frameMicros});
    return svgLineChart(c.scene + ", " + columnTitle(c.path) + ": cull time per frame", series, "frame",
                        "microseconds");
}

// Every variant's counting pass, frame by frame, in the --timings files' column names.
std::string frameCountersCsv(const std::vector<BenchCell>& cells) {
    std::string out = "scene,path,culler,frame";
    appendCounterCsvHeader(out);
    out += '\n';
    for (const BenchCell& c : cells)
        for (const VariantMeasurement& v : c.variants)
            for (size_t f = 0; f < v.frameCounters.size(); ++f) {
                appendf(out, "%s,%s,%s,%zu", csvField(c.scene).c_str(), csvField(c.path).c_str(),
                        csvField(v.spec).c_str(), f);
                appendCounterCsv(out, v.frameCounters[f]);
                out += '\n';
            }
    return out;
}

}  // namespace

std::optional<std::string> writeBenchReport(const std::string& dir, const BenchContext& ctx,
                                            const std::vector<BenchCell>& cells) {
    std::vector<std::pair<std::string, std::string>> files = {
        {"report.md", markdown(ctx, cells)}, {"results.csv", csv(cells)}, {"results.json", json(ctx, cells).dump(1)}};
    if (ctx.frameCounters) files.push_back({"frame_counters.csv", frameCountersCsv(cells)});
    for (const auto& [scene, sceneCells] : byScene(cells)) {
        files.push_back({"speedup_" + scene + ".svg", speedupPlot(scene, sceneCells)});
        files.push_back({"frametime_" + scene + "_" + sceneCells.front()->path + ".svg", frameTimePlot(*sceneCells.front())});
    }
    return writeReportFiles(dir, files);
}

std::string formatNumber(double v, const char* printfFormat) {
    char buf[64];
    std::snprintf(buf, sizeof buf, printfFormat, v);
    return buf;
}

std::string machineLines(const BenchContext& ctx) {
    return "- CPU: " + ctx.cpu + " (" + std::to_string(ctx.cores) + " cores), thread " + ctx.pinning + "\n" +
           "- Build: " + ctx.buildType + ", " + ctx.compiler + ", flags `" + ctx.flags +
           "` (the same for every culler)\n" +
           "- Revision: " + ctx.gitRevision + ", run " + ctx.date +
           (ctx.quick ? ", **--quick** (not a speed run)" : "") + "\n";
}

std::optional<std::string> writeReportFiles(const std::string& dir,
                                            const std::vector<std::pair<std::string, std::string>>& files) {
    if (auto e = prepareOutputFolder(dir + "/report.md")) return e;
    for (const auto& [name, bytes] : files)
        if (auto e = writeFileAtomically(dir + "/" + name, bytes)) return e;
    return std::nullopt;
}

}  // namespace vfc
