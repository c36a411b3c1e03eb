#include "app/bench/animation_report.h"

#include "app/bench/bench_stats.h"
#include "app/common/csv_rows.h"

namespace vfc {
namespace {

std::vector<double> totals(const AnimatedVariant& v) {
    std::vector<double> out;
    for (size_t r = 0; r < v.cullMicros.size(); ++r)
        out.push_back(v.leafMicros[r] + v.ancestorMicros[r] + v.updateMicros[r] + v.cullMicros[r]);
    return out;
}

}  // namespace

AnimatedFigures animatedFigures(const AnimatedCell& cell, size_t variant) {
    const AnimatedVariant& v = cell.variants[variant];
    const double frames = std::max(1, cell.frames);
    AnimatedFigures f;
    f.leafMicros = median(v.leafMicros) / frames;
    f.ancestorMicros = median(v.ancestorMicros) / frames;
    f.updateMicros = median(v.updateMicros) / frames;
    f.cullMicros = median(v.cullMicros) / frames;
    const std::vector<double> mine = totals(v), first = totals(cell.variants.front());
    const Spread s = spreadOf(mine);
    f.totalMicros = s.median / frames;
    f.totalMin = s.min / frames;
    f.totalMax = s.max / frames;
    std::vector<double> ratios;
    for (size_t r = 0; r < std::min(mine.size(), first.size()); ++r)
        if (mine[r] > 0) ratios.push_back(first[r] / mine[r]);
    f.versusFirst = median(ratios);
    f.visibleLeaves = double(v.totals.visibleLeaves) / frames;
    f.visibleTriangles = double(v.totals.visibleTriangles) / frames;
    f.nodesVisited = double(v.totals.nodesVisited) / frames;
    return f;
}

std::optional<std::string> writeAnimationReport(const std::string& dir, const BenchContext& ctx,
                                                const std::vector<AnimatedCell>& cells) {
    std::string md = "# Moving objects: refit + cull per frame\n\n" + machineLines(ctx);
    appendf(md, "- %d frames per path at 30 Hz of animation time, %d interleaved rounds; %s\n\n", ctx.frames,
            ctx.repeats, ctx.projection.c_str());
    md += "Every frame the scene's joints are posed, the hierarchy's volumes that the culler reads are refit (the "
          "moved leaves from their parts, then their ancestors from their children), the culler is told which "
          "nodes moved (update), and the view is culled. Times are µs per frame, medians over the rounds; "
          "\"vs first\" is the first row's total over this row's, in the same rounds (> 1: faster).\n";
    std::string csv =
        "scene,path,frames,culler,refit,leaf_refit_us,ancestor_refit_us,update_us,cull_us,total_us,total_min_us,total_max_us,vs_first,"
        "visible_leaves,visible_triangles,nodes_visited,pose_us\n";
    std::string lastScene;
    for (const AnimatedCell& c : cells) {
        if (c.scene != lastScene) {
            lastScene = c.scene;
            appendf(md, "\n## %s\n\n%zu joints move %zu of %u leaves (%zu vertices); a refit changes %zu of %u nodes.\n",
                    c.scene.c_str(), c.joints, c.movingLeaves, c.leaves, c.movingPoints, c.changedNodes, c.nodes);
        }
        const double pose = median(c.poseMicros) / std::max(1, c.frames);
        appendf(md, "\n### %s (posing the joints: %.1f µs per frame, for every row alike)\n\n", c.path.c_str(), pose);
        md += "| culler | refit | leaves | ancestors | update | cull | total (spread) | vs first | visible leaves | visible triangles | nodes visited |\n"
              "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
        for (size_t i = 0; i < c.variants.size(); ++i) {
            const AnimatedVariant& v = c.variants[i];
            const AnimatedFigures f = animatedFigures(c, i);
            appendf(md, "| `%s` | %s | %.1f | %.1f | %.1f | %.1f | %.1f (%.1f–%.1f) | %.2f | %.0f | %.0f | %.0f |\n",
                    v.spec.c_str(), v.refit.c_str(), f.leafMicros, f.ancestorMicros, f.updateMicros, f.cullMicros, f.totalMicros, f.totalMin, f.totalMax,
                    f.versusFirst, f.visibleLeaves, f.visibleTriangles, f.nodesVisited);
            appendf(csv, "%s,%s,%d,%s,%s,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.4f,%.1f,%.1f,%.1f,%.3f\n", c.scene.c_str(),
                    c.path.c_str(), c.frames, csvField(v.spec).c_str(), v.refit.c_str(), f.leafMicros,
                    f.ancestorMicros, f.updateMicros,
                    f.cullMicros, f.totalMicros, f.totalMin, f.totalMax, f.versusFirst, f.visibleLeaves,
                    f.visibleTriangles, f.nodesVisited, pose);
        }
    }
    return writeReportFiles(dir, {{"report.md", md}, {"results.csv", csv}});
}

}  // namespace vfc
