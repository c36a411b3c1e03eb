#!/usr/bin/env bash
# `vfcview bench --animate --quick` end to end: every culler x refit reported per scene and path,
# the numbers consistent with each other and with what the refits promise (not fast).
set -euo pipefail
vfcview=$1
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$vfcview" bench --animate --quick --scenes factory,cell --nav translation,rotation --output "$out/animation"
/usr/bin/python3 - "$out/animation" <<'PY'
import csv, math, sys, pathlib
d = pathlib.Path(sys.argv[1])
rows = list(csv.DictReader(open(d / "results.csv")))
cells = sorted({(r["scene"], r["path"]) for r in rows})
assert cells == [("cell", "rotation"), ("cell", "translation"), ("factory", "rotation"), ("factory", "translation")], cells
variants = [("vfc-aabb:pc,oct,mask,tr", "AABB from vertices"), ("vfc-aabb:pc,oct,mask,tr", "AABB from local box"),
            ("vfc-obb:pc,oct,mask,tr", "OBB transformed"), ("simd-aabb", "AABB from vertices"),
            ("simd-aabb", "AABB from local box"), ("frontier-aabb", "AABB from vertices"),
            ("frontier-aabb", "AABB from local box")]
for cell in cells:
    crow = [r for r in rows if (r["scene"], r["path"]) == cell]
    assert [(r["culler"], r["refit"]) for r in crow] == variants, (cell, [(r["culler"], r["refit"]) for r in crow])
    by = {(r["culler"], r["refit"]): r for r in crow}
    for r in crow:
        assert int(r["frames"]) == 60, r
        for k in ("leaf_refit_us", "ancestor_refit_us", "update_us", "cull_us", "total_us", "total_min_us",
                  "total_max_us", "pose_us"):
            v = float(r[k]); assert math.isfinite(v) and v >= 0, (k, r)
        assert float(r["leaf_refit_us"]) > 0 and float(r["ancestor_refit_us"]) > 0 and float(r["cull_us"]) > 0, r
        assert float(r["total_min_us"]) <= float(r["total_us"]) <= float(r["total_max_us"]), r
        assert float(r["nodes_visited"]) > 0 and float(r["visible_leaves"]) > 0, r
    # Boxing the vertices is tighter than boxing the transformed local box: never more visible.
    for c in ("vfc-aabb:pc,oct,mask,tr", "simd-aabb", "frontier-aabb"):
        tight, loose = by[(c, "AABB from vertices")], by[(c, "AABB from local box")]
        assert float(tight["visible_leaves"]) <= float(loose["visible_leaves"]), (cell, c)
    # The same refit and the same box test through other traversals: the same leaves.
    assert by[("simd-aabb", "AABB from vertices")]["visible_leaves"] == by[("frontier-aabb", "AABB from vertices")]["visible_leaves"], cell
report = (d / "report.md").read_text()
for heading in ("# Moving objects: refit + cull per frame", "## factory", "## cell", "### translation", "### rotation"):
    assert heading in report, heading
print("bench --animate --quick complete:", len(rows), "rows")
PY
