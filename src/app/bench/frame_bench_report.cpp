#include "app/bench/frame_bench_report.h"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <numeric>

#include "app/bench/bench_options.h"
#include "app/bench/bench_runner.h"
#include "app/bench/bench_stats.h"
#include "app/bench/svg_plot.h"
#include "app/common/csv_rows.h"

namespace vfc {
namespace {

// What a combination cost and drew along a path, over all rounds.
struct ComboSummary {
    Spread frameMs;        // per-round mean frame time after the settling frames: median, min, max over rounds
    Spread speedupVsNone;  // per round: none's mean / this one's mean, behind the same culler
    double settlingMs = 0;  // mean time of the settling frames (median over rounds)
    bool hasNone = false;
    double fps = 0, leavesDrawn = 0, trulyVisible = 0, efficiency = 0, triangles = 0, drawCalls = 0,
           queries = 0, occlusionMs = 0;
    // The scene pass alone (the occluder's depth pass not included): calls, commands, submit time.
    double sceneDrawCalls = 0, sceneCommands = 0, submitMs = 0;
    std::vector<double> frameMsPerFrame;  // per frame: median over rounds
};

double mean(const std::vector<double>& v) {
    return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / v.size();
}

double frameMsOf(const FrameRecord& r) { return r.frameMs; }
double submitMsOf(const FrameRecord& r) { return r.draw.submitMs; }

// Per round, the mean of `value` (default: the frame time) over frames [begin, end) (clamped to the
// round).
std::vector<double> roundMeans(const FrameBenchCombo& c, size_t begin, size_t end,
                               double (*value)(const FrameRecord&) = frameMsOf) {
    std::vector<double> out;
    for (const auto& round : c.rounds) {
        double sum = 0;
        size_t n = 0;
        for (size_t f = begin; f < std::min(end, round.size()); ++f, ++n) sum += value(round[f]);
        out.push_back(n == 0 ? 0.0 : sum / static_cast<double>(n));
    }
    return out;
}

// The frames a round's statistics start after: an occluder starts each round without temporal
// state, so its first frame draws everything and its second draws all of that as occluders. A
// walkthrough pays that once; the steady frames are what it pays every frame. Paths too short to
// have steady frames are taken whole.
size_t settlingFrames(const FrameBenchCell& cell) {
    return cell.frames() > 2 * static_cast<int>(kFrameBenchSettlingFrames) ? kFrameBenchSettlingFrames : 0;
}

ComboSummary summarize(const FrameBenchCell& cell, const FrameBenchCombo& c) {
    ComboSummary s;
    const size_t settle = settlingFrames(cell), all = static_cast<size_t>(cell.frames());
    const std::vector<double> means = roundMeans(c, settle, all);
    s.frameMs = spreadOf(means);
    if (settle > 0) s.settlingMs = median(roundMeans(c, 0, settle));
    s.fps = s.frameMs.median > 0 ? 1000.0 / s.frameMs.median : 0.0;
    if (const FrameBenchCombo* none = cell.find(c.culler, "none", c.submit)) {
        const std::vector<double> noneMeans = roundMeans(*none, settle, all);
        std::vector<double> ratios;
        for (size_t r = 0; r < std::min(means.size(), noneMeans.size()); ++r)
            if (means[r] > 0) ratios.push_back(noneMeans[r] / means[r]);
        s.speedupVsNone = spreadOf(ratios);
        s.hasNone = true;
    }
    // The counts over the same frames as the time: what a walkthrough draws once it has a history
    // (the first frames' cost is in settlingMs).
    std::vector<double> drawn, triangles, calls, queries, occMs, sceneCalls, sceneCommands, submitMs;
    for (size_t r = 0; r < c.rounds.size(); ++r)
        for (size_t f = settle; f < c.rounds[r].size(); ++f) {
            const FrameRecord& rec = c.rounds[r][f];
            drawn.push_back(static_cast<double>(c.leavesDrawn[r][f]));
            triangles.push_back(static_cast<double>(rec.draw.triangles));
            // The scene pass and the occluder's own depth pass both go to the GL.
            calls.push_back(
                static_cast<double>(rec.draw.drawCalls + rec.occlusion.occluderDrawCalls));
            queries.push_back(static_cast<double>(rec.occlusion.queriesIssued));
            sceneCalls.push_back(static_cast<double>(rec.draw.drawCalls));
            sceneCommands.push_back(static_cast<double>(rec.draw.commands));
            submitMs.push_back(rec.draw.submitMs);
            occMs.push_back(rec.occlusion.cpuMs);
        }
    s.leavesDrawn = mean(drawn);
    s.trulyVisible = mean(std::vector<double>(
        cell.trulyVisible.begin() + static_cast<std::ptrdiff_t>(std::min(settle, cell.trulyVisible.size())),
        cell.trulyVisible.end()));
    s.efficiency = s.trulyVisible > 0 ? s.leavesDrawn / s.trulyVisible : 0.0;
    s.triangles = mean(triangles);
    s.drawCalls = mean(calls);
    s.queries = mean(queries);
    s.occlusionMs = mean(occMs);
    s.sceneDrawCalls = mean(sceneCalls);
    s.sceneCommands = mean(sceneCommands);
    s.submitMs = mean(submitMs);
    for (int f = 0; f < cell.frames(); ++f) {
        std::vector<double> perRound;
        for (const auto& round : c.rounds)
            perRound.push_back(round[static_cast<size_t>(f)].frameMs);
        s.frameMsPerFrame.push_back(median(perRound));
    }
    return s;
}

std::string label(const FrameBenchCell& cell, const FrameBenchCombo& c) {
    return cell.cullers[c.culler] + " + " + cell.occluders[c.occluder] + ", " + cell.submitNames[c.submit];
}

std::string cellTable(const FrameBenchCell& cell) {
    std::string s =
        "| culler + occluder, submission | ms/frame (min–max) | × vs none | fps | first frames ms | drawn leaves "
        "| truly visible | drawn / visible | triangles | draw calls | scene calls | scene commands | submit ms "
        "| queries | occlusion ms |\n"
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
    for (const FrameBenchCombo& c : cell.combos) {
        const ComboSummary m = summarize(cell, c);
        appendf(s, "| `%s` | **%.2f** (%.2f–%.2f) | ", label(cell, c).c_str(), m.frameMs.median,
                m.frameMs.min, m.frameMs.max);
        if (m.hasNone)
            appendf(s, "**%.2f** (%.2f–%.2f)", m.speedupVsNone.median, m.speedupVsNone.min,
                    m.speedupVsNone.max);
        else
            s += "–";
        appendf(s, " | %.1f | %.0f | %.0f | %.0f | %.2f | %.0f | %.0f | %.0f | %.0f | %.2f | %.0f | %.2f |\n", m.fps,
                m.settlingMs, m.leavesDrawn, m.trulyVisible, m.efficiency, m.triangles, m.drawCalls,
                m.sceneDrawCalls, m.sceneCommands, m.submitMs, m.queries, m.occlusionMs);
    }
    return s;
}

// The targets (11, part 3): city street walk >= 20x faster per frame than without
// occlusion, factory general walk >= 1.5x the frame rate, drawn leaves <= 1.5x the truly visible.
std::string targetsSection(const std::vector<FrameBenchCell>& cells) {
    std::string s =
        "## Targets\n\n| scene | path | culler + occluder | × vs none | target | drawn / visible | "
        "target "
        "|\n| --- | --- | --- | --- | --- | --- | --- |\n";
    for (const FrameBenchCell& cell : cells)
        for (const FrameBenchCombo& c : cell.combos) {
            if (cell.occluders[c.occluder] == "none") continue;
            const ComboSummary m = summarize(cell, c);
            const double target = cell.scene == "city" && cell.path == "street"       ? 20.0
                                  : cell.scene == "factory" && cell.path == "general" ? 1.5
                                                                                      : 0.0;
            appendf(s, "| %s | %s | `%s` | %.2f | ", cell.scene.c_str(), cell.path.c_str(),
                    label(cell, c).c_str(), m.speedupVsNone.median);
            if (target > 0)
                appendf(s, "%s %.1f",
                        m.speedupVsNone.median >= target ? "met: ≥" : "**not met**: ≥", target);
            else
                s += "–";
            appendf(s, " | %.2f | %s |\n", m.efficiency,
                    m.efficiency <= 1.5 ? "met: ≤ 1.5" : "**not met**: ≤ 1.5");
        }
    return s + "\n";
}

// Per round, a's mean / b's mean of `value` over the steady frames: the ratios of two combinations
// measured in the same rounds.
Spread roundRatios(const FrameBenchCell& cell, const FrameBenchCombo& a, const FrameBenchCombo& b,
                   double (*value)(const FrameRecord&)) {
    const size_t settle = settlingFrames(cell), all = static_cast<size_t>(cell.frames());
    const std::vector<double> am = roundMeans(a, settle, all, value), bm = roundMeans(b, settle, all, value);
    std::vector<double> ratios;
    for (size_t r = 0; r < std::min(am.size(), bm.size()); ++r)
        if (bm[r] > 0) ratios.push_back(am[r] / bm[r]);
    return spreadOf(ratios);
}

// The drawing issue's comparison (12, part 3): every culler + occluder drawn per-leaf and indirect in
// the same rounds, and its targets: scene draw calls per frame factory <= 32, city <= 256 indirect;
// city submit time at least 10x less.
std::string submissionSection(const std::vector<FrameBenchCell>& cells) {
    std::string rows;
    for (const FrameBenchCell& cell : cells)
        for (const FrameBenchCombo& c : cell.combos) {
            const FrameBenchCombo* perLeaf = cell.find(c.culler, c.occluder, "per-leaf");
            if (cell.submitNames[c.submit] != "indirect" || !perLeaf) continue;
            const ComboSummary in = summarize(cell, c), pl = summarize(cell, *perLeaf);
            const Spread submit = roundRatios(cell, *perLeaf, c, submitMsOf), frame = roundRatios(cell, *perLeaf, c, frameMsOf);
            const double callTarget = cell.scene == "factory" ? 32 : cell.scene == "city" ? 256 : 0;
            std::string target;
            if (callTarget > 0)
                appendf(target, "calls ≤ %.0f: %s", callTarget, in.sceneDrawCalls <= callTarget ? "met" : "**not met**");
            if (cell.scene == "city")
                appendf(target, "; submit ≥ 10× less: %s", submit.median >= 10 ? "met" : "**not met**");
            appendf(rows, "| %s | %s | `%s + %s` | %.2f | %.2f | **%.2f** (%.2f–%.2f) | **%.2f** (%.2f–%.2f) | %.0f → %.0f | %s |\n",
                    cell.scene.c_str(), cell.path.c_str(), cell.cullers[c.culler].c_str(),
                    cell.occluders[c.occluder].c_str(), pl.submitMs, in.submitMs, submit.median, submit.min, submit.max,
                    frame.median, frame.min, frame.max, pl.sceneDrawCalls, in.sceneDrawCalls,
                    target.empty() ? "–" : target.c_str());
        }
    if (rows.empty()) return "";
    return "## Submission: per-leaf vs indirect\n\nThe same culler + occluder drawn both ways in the same rounds; "
           "× less: per round, per-leaf's mean / indirect's mean (median, min–max over rounds). Submit ms is the "
           "CPU time of the scene pass's GL calls: on a software GL it includes the vertex processing the driver "
           "does inside the draw calls (docs/drawing.md).\n\n"
           "| scene | path | culler + occluder | per-leaf submit ms | indirect submit ms | submit × less | frame × "
           "faster | scene calls per-leaf → indirect | targets |\n| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n" +
           rows + "\n";
}

std::string markdown(const FrameBenchContext& ctx, const std::vector<FrameBenchCell>& cells) {
    const BenchContext& b = ctx.machine;
    std::string s =
        "# vfcview bench --frames-rendered: frame time per frustum culler × occluder × submission\n\n" +
        machineLines(b);
    appendf(s, "- GL: %s, %s (%s backend); %dx%d, hierarchy %s\n", ctx.glRenderer.c_str(),
            ctx.glVersion.c_str(), ctx.backend.c_str(), ctx.width, ctx.height,
            ctx.hierarchy.c_str());
    appendf(s,
            "- Paths: %d frames per path, %s; the capture's projection (the scene's default view's fov "
            "and near/far)\n",
            b.frames,
            ctx.spread ? "sampled evenly in time over the whole path as a capture samples it"
                     : "its first keyframes at their own time step (a walk as the viewer plays it)");
    s += "- Method: one warm-up frame per combination, then " + std::to_string(b.repeats) +
         " round(s) in which every combination renders the whole path (cull + occlusion + draw + "
         "glFinish timed per "
         "frame), each with its own culler and occluder, invalidated at the start of each round. "
         "The truly visible "
         "leaves are the item-id oracle's (untimed).";
    s += ctx.depthSeed ? " Each frame's depth starts from the depth its occluder drew (the seed)."
                       : " Each frame's depth starts at the far plane (--no-depth-seed).";
    appendf(s, " The run took %.0f s.\n\n", ctx.wallSeconds);
    appendf(s,
            "Per combination: **median** over rounds of the round's mean frame time from frame %d on "
            "(min–max over rounds; an occluder starts each round without history, so its first frame draws "
            "everything and its second all of that as occluders: a walkthrough pays that once, and the "
            "first-frames column shows it); × vs none: ",
            static_cast<int>(kFrameBenchSettlingFrames));
    s += ""
         "the same culler without occlusion, same round, its time / this time; means per frame, over the "
         "same frames, of drawn leaves, truly "
         "visible leaves, triangles, draw calls (scene + occluder depth pass), the scene pass's own calls, "
         "commands and submit time, queries and occlusion-stage time.\n\n";
    for (const FrameBenchCell& cell : cells)
        appendf(s, "## %s, %s (%d frames)\n\n%s\n", cell.scene.c_str(), cell.path.c_str(),
                cell.frames(), cellTable(cell).c_str());
    return s + targetsSection(cells) + submissionSection(cells);
}

// Every round, frame and combination: the capture's --timings row (timingsCsv), between the scene,
// path and round, and the leaves drawn and truly visible.
std::string framesCsv(const std::vector<FrameBenchCell>& cells) {
    std::string out;
    for (const FrameBenchCell& cell : cells) {
        CaptureContext ctx;
        ctx.cullers = cell.cullers;
        ctx.occluders = cell.occluders;
        const size_t rounds = cell.combos.empty() ? 0 : cell.combos.front().rounds.size();
        for (size_t r = 0; r < rounds; ++r) {
            std::vector<FrameRecord> records;
            std::vector<uint64_t> drawn, visible;
            std::vector<const std::string*> submits;  // per row
            for (const FrameBenchCombo& c : cell.combos) {
                records.insert(records.end(), c.rounds[r].begin(), c.rounds[r].end());
                submits.insert(submits.end(), c.rounds[r].size(), &cell.submitNames[c.submit]);
                drawn.insert(drawn.end(), c.leavesDrawn[r].begin(), c.leavesDrawn[r].end());
                visible.insert(visible.end(), cell.trulyVisible.begin(), cell.trulyVisible.end());
            }
            const std::string timings = timingsCsv(ctx, records);
            size_t at = timings.find('\n') + 1;
            if (out.empty())
                out = "scene,path,round,submit," + timings.substr(0, at - 1) +
                      ",leaves_drawn,truly_visible\n";
            for (size_t row = 0; at < timings.size(); ++row) {
                const size_t end = timings.find('\n', at);
                appendf(out, "%s,%s,%zu,%s,", csvField(cell.scene).c_str(), csvField(cell.path).c_str(), r,
                        submits[row]->c_str());
                out.append(timings, at, end - at);
                appendf(out, ",%llu,%llu\n", static_cast<unsigned long long>(drawn[row]),
                        static_cast<unsigned long long>(visible[row]));
                at = end + 1;
            }
        }
    }
    return out;
}

nlohmann::json toJson(const Spread& s) {
    return {{"median", s.median}, {"min", s.min}, {"max", s.max}};
}

nlohmann::json json(const FrameBenchContext& ctx, const std::vector<FrameBenchCell>& cells) {
    const BenchContext& b = ctx.machine;
    nlohmann::json j;
    j["context"] = {{"cpu", b.cpu},
                    {"cores", b.cores},
                    {"compiler", b.compiler},
                    {"build_type", b.buildType},
                    {"flags", b.flags},
                    {"git_revision", b.gitRevision},
                    {"date", b.date},
                    {"frames", b.frames},
                    {"repeats", b.repeats},
                    {"quick", b.quick},
                    {"gl_renderer", ctx.glRenderer},
                    {"gl_version", ctx.glVersion},
                    {"backend", ctx.backend},
                    {"hierarchy", ctx.hierarchy},
                    {"spread", ctx.spread},
                    {"depth_seed", ctx.depthSeed},
                    {"resolution", {{"width", ctx.width}, {"height", ctx.height}}},
                    {"wall_seconds", ctx.wallSeconds}};
    j["cells"] = nlohmann::json::array();
    for (const FrameBenchCell& cell : cells) {
        nlohmann::json jc = {{"scene", cell.scene},
                             {"path", cell.path},
                             {"frames", cell.frames()},
                             {"truly_visible", cell.trulyVisible},
                             {"combinations", nlohmann::json::array()}};
        for (const FrameBenchCombo& c : cell.combos) {
            const ComboSummary m = summarize(cell, c);
            nlohmann::json jm = {{"culler", cell.cullers[c.culler]},
                                 {"occluder", cell.occluders[c.occluder]},
                                 {"submit", cell.submitNames[c.submit]},
                                 {"scene_draw_calls_mean", m.sceneDrawCalls},
                                 {"scene_draw_commands_mean", m.sceneCommands},
                                 {"submit_ms_mean", m.submitMs},
                                 {"frame_ms_per_round", roundMeans(c, settlingFrames(cell), cell.frames())},
                                 {"first_frames_ms", m.settlingMs},
                                 {"frame_ms", toJson(m.frameMs)},
                                 {"fps", m.fps},
                                 {"leaves_drawn_mean", m.leavesDrawn},
                                 {"truly_visible_mean", m.trulyVisible},
                                 {"efficiency", m.efficiency},
                                 {"triangles_mean", m.triangles},
                                 {"draw_calls_mean", m.drawCalls},
                                 {"queries_mean", m.queries},
                                 {"occlusion_ms_mean", m.occlusionMs},
                                 {"frame_ms_per_frame", m.frameMsPerFrame}};
            if (m.hasNone) jm["speedup_vs_none"] = toJson(m.speedupVsNone);
            jc["combinations"].push_back(std::move(jm));
        }
        j["cells"].push_back(std::move(jc));
    }
    return j;
}

std::string frameTimePlot(const FrameBenchCell& cell) {
    std::vector<ChartSeries> series;
    for (const FrameBenchCombo& c : cell.combos)
        series.push_back({label(cell, c), summarize(cell, c).frameMsPerFrame});
    return svgLineChart(cell.scene + ", " + cell.path + ": frame time (median over rounds)", series,
                        "frame", "ms");
}

}  // namespace

std::optional<std::string> writeFrameBenchReport(const std::string& dir,
                                                 const FrameBenchContext& ctx,
                                                 const std::vector<FrameBenchCell>& cells) {
    std::vector<std::pair<std::string, std::string>> files = {
        {"report.md", markdown(ctx, cells)},
        {"frames.csv", framesCsv(cells)},
        {"results.json", json(ctx, cells).dump(1)}};
    for (const FrameBenchCell& cell : cells)
        files.push_back(
            {"frametime_" + cell.scene + "_" + cell.path + ".svg", frameTimePlot(cell)});
    return writeReportFiles(dir, files);
}

}  // namespace vfc
