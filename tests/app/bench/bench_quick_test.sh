#!/usr/bin/env bash
# `vfcview bench --quick` end to end: the report must be complete and consistent (not fast).
set -euo pipefail
vfcview=$1
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$vfcview" bench --quick --output "$out/bench"
/usr/bin/python3 - "$out/bench" <<'PY'
import csv, json, math, sys, pathlib
d = pathlib.Path(sys.argv[1])
report = (d / "report.md").read_text()
tables = [l for l in report.splitlines() if l.startswith("## Table ")]
assert len(tables) == 9, f"expected the paper's 9 tables, found {len(tables)}"
assert "## Targets" in report
rows = list(csv.DictReader(open(d / "results.csv")))
cells = {(r["scene"], r["path"]) for r in rows}
assert len(cells) == 12, f"expected 3 scenes x 4 paths, got {sorted(cells)}"
per_cell = {c: [r for r in rows if (r["scene"], r["path"]) == c] for c in cells}
counts = {len(v) for v in per_cell.values()}
assert len(counts) == 1, f"cells differ in row count: {counts}"
for r in rows:
    for k in ("us_per_frame_median", "speedup_median", "speedup_min", "speedup_max"):
        v = float(r[k]); assert math.isfinite(v) and v > 0, (k, r)
    assert float(r["speedup_min"]) <= float(r["speedup_median"]) <= float(r["speedup_max"]), r
    if r["spec"].startswith("vfc-") and ":" in r["spec"]:
        opts = r["spec"].split(":")[1].split(",")
        if "tr" in opts and r["path"] in ("translation", "rotation"):
            assert float(r["tr_early_outs"]) > 0, f"TR never engaged: {r['spec']} {r['scene']} {r['path']}"
        if "pc" in opts:  # (with TR, TR takes the repeat rejections first)
            assert float(r["coherency_hits"]) + float(r["tr_early_outs"]) > 0, f"plane-coherency never hit: {r}"
# Paper figures sit beside every paper row of the three factory cases.
paper_rows = [r for r in rows if r["paper_speedup"]]
assert len(paper_rows) == 12 * (12 + 11 + 3), f"paper figures missing: {len(paper_rows)}"
j = json.load(open(d / "results.json"))
assert j["context"]["quick"] is True and j["context"]["frames"] == 60
assert len(j["cells"]) == 12
for c in j["cells"]:
    for v in c["variants"]:
        assert len(v["path_us_per_round"]) == 3 and len(v["frame_us"]) == 60, v["spec"]
for svg in list(d.glob("*.svg")):
    assert svg.read_text().startswith("<svg"), svg
assert len(list(d.glob("speedup_*.svg"))) == 3 and len(list(d.glob("frametime_*.svg"))) == 3
print("bench --quick report complete:", len(rows), "rows")
PY
# --camera-path benchmarks a given path (e.g. one a user recorded) instead of the generated ones.
"$vfcview" gen-path random --scene shopfloor --frames 40 --seed 9 -o "$out/walk.csv"
# One frame per keyframe, as a capture of the path renders it; --frames resamples (before or after
# --quick, which sets only the default).
"$vfcview" bench --quick --scenes shopfloor --camera-path "$out/walk.csv" --output "$out/given"
"$vfcview" bench --frames 50 --quick --scenes shopfloor --camera-path "$out/walk.csv" --output "$out/resampled"
/usr/bin/python3 - "$out" <<'PY'
import csv, sys
for sub, frames in (("given", "40"), ("resampled", "50")):
    rows = list(csv.DictReader(open(f"{sys.argv[1]}/{sub}/results.csv")))
    assert rows and all(r["path"] == "walk.csv" and r["scene"] == "shopfloor" for r in rows), rows[:2]
    assert all(r["frames"] == frames for r in rows), f"{sub}: expected {frames} frames, got {rows[0]['frames']}"
    print(f"bench --camera-path ({sub}):", len(rows), "rows of", frames, "frames")
PY
