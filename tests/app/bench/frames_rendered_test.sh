#!/usr/bin/env bash
# `vfcview bench --frames-rendered --quick` end to end on a tiny viewport: the files complete, one
# row per frame and combination, the counts an exact occluder must keep on every frame, and both
# submissions drawing the same leaves (indirect and gpu in at most 32 scene calls on the factory; gpu's
# compute pass culling only what the frustum culler let through outside the frustum).
set -euo pipefail
vfcview=$1
paths=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$vfcview" bench --frames-rendered --quick --scenes factory --nav general --resolution 160x90 --paths "$paths" \
    --submit per-leaf,indirect,gpu --output "$out/frames"
/usr/bin/python3 - "$out/frames" <<'PY'
import csv, json, sys, pathlib
d = pathlib.Path(sys.argv[1])
report = (d / "report.md").read_text()
assert "## factory, general" in report and "## Targets" in report, report
submits = ("per-leaf", "indirect", "gpu")  # as asked
assert all(f"`simd-aabb + {o}, {s}`" in report for o in ("none", "hiz", "chc++", "chc++:owners") for s in submits), report
assert "## Submission: per-leaf vs indirect" in report and "calls ≤ 32: met" in report, report
rows = list(csv.DictReader(open(d / "frames.csv")))
frames = 4  # --quick
combos = ("none", "hiz", "chc++", "chc++:owners")  # the default occluders
assert len(rows) == frames * len(combos) * len(submits), f"expected {frames} frames x {len(combos)} x {len(submits)}, got {len(rows)}"
for r in rows:
    assert r["scene"] == "factory" and r["path"] == "general" and r["round"] == "0" and r["culler"] == "simd-aabb", r
    assert float(r["frame_ms"]) > 0 and int(r["draw_calls"]) > 0, r
by = {(r["occlusion"], int(r["frame"]), r["submit"]): r for r in rows}
assert sorted(by) == sorted((o, f, s) for o in combos for f in range(frames) for s in submits), sorted(by)
for (o, f, s), r in by.items():
    if s == "indirect":
        # The same leaves and triangles (chc++ excepted: which query results are ready when it polls
        # depends on timing), in at most 32 calls and fewer commands than items.
        p = by[(o, f, "per-leaf")]
        if not o.startswith("chc++"):
            assert r["leaves_drawn"] == p["leaves_drawn"] and r["triangles_submitted"] == p["triangles_submitted"], (o, f)
            assert int(r["draw_commands"]) <= int(p["draw_calls"]), (o, f)
        assert 1 <= int(r["draw_calls"]) <= 32, (o, f, r["draw_calls"])
    elif s == "gpu":
        # The compute pass culls within what it is given: never more leaves or triangles than
        # per-leaf draws, and (checked below) never fewer than own pixels.
        p = by[(o, f, "per-leaf")]
        assert int(r["draw_commands"]) > 0 and 1 <= int(r["draw_calls"]) <= 32, (o, f, r["draw_calls"])
        if not o.startswith("chc++"):
            assert int(r["leaves_drawn"]) <= int(p["leaves_drawn"]), (o, f)
            assert int(r["triangles_submitted"]) <= int(p["triangles_submitted"]), (o, f)
        assert int(r["leaves_drawn"]) == int(r["visible_leaves"]) - int(r["occ_leaves_removed"]) - int(r["gpu_culled_leaves"])
    else:
        assert r["draw_calls"] == r["draw_commands"], (o, f)
for f, s in ((f, s) for f in range(frames) for s in submits):
    by2 = {o: by[(o, f, s)] for o in combos}
    none = by2["none"]
    truly = int(none["truly_visible"])
    assert truly > 0, f
    # Without occlusion the frame draws exactly what the frustum culler keeps (less, with gpu, what
    # the compute pass culls).
    assert int(none["leaves_drawn"]) == int(none["visible_leaves"]) - int(none["gpu_culled_leaves"]), (f, s)
    assert truly <= int(none["leaves_drawn"]), (f, s, truly, none["leaves_drawn"])
    assert int(none["occ_leaves_removed"]) == 0, f
    for o in combos[1:]:
        occ = by2[o]
        assert truly == int(occ["truly_visible"]), (o, f, truly, occ["truly_visible"])
        # An exact occluder removes only hidden leaves: never more than none draws, never fewer than own pixels.
        assert truly <= int(occ["leaves_drawn"]) <= int(none["leaves_drawn"]), \
            (o, f, truly, occ["leaves_drawn"], none["leaves_drawn"])
        assert int(occ["leaves_drawn"]) == int(occ["visible_leaves"]) - int(occ["occ_leaves_removed"]) - \
            int(occ["gpu_culled_leaves"]), (o, f)
j = json.load(open(d / "results.json"))
assert j["context"]["quick"] is True and j["context"]["frames"] == frames and j["context"]["repeats"] == 1
assert j["context"]["resolution"] == {"width": 160, "height": 90}, j["context"]
[cell] = j["cells"]
assert len(cell["truly_visible"]) == frames
assert [(c["occluder"], c["submit"]) for c in cell["combinations"]] == [(o, s) for o in combos for s in submits]
for c in cell["combinations"]:
    assert len(c["frame_ms_per_round"]) == 1 and len(c["frame_ms_per_frame"]) == frames, c["occluder"]
    assert c["frame_ms"]["min"] <= c["frame_ms"]["median"] <= c["frame_ms"]["max"], c
    assert c["submit_ms_mean"] > 0 and c["scene_draw_calls_mean"] >= 1, c
    assert c["efficiency"] >= 1.0, c  # drawn >= truly visible on every frame, so on average too
none = cell["combinations"][0]
assert abs(none["speedup_vs_none"]["median"] - 1.0) < 1e-12, none
svg = d / "frametime_factory_general.svg"
assert svg.read_text().startswith("<svg") and "simd-aabb + hiz, indirect" in svg.read_text(), svg
print("bench --frames-rendered --quick complete:", len(rows), "rows")
PY
