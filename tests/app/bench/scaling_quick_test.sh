#!/usr/bin/env bash
# `vfcview bench --scaling --quick` end to end: every family x size x culler reported, the numbers
# consistent with each other and with the scenes' structure (not fast).
set -euo pipefail
vfcview=$1
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$vfcview" bench --scaling --quick --sizes 1e3,3000 --output "$out/scaling"
cullers=$("$vfcview" --list-cullers | wc -l)
/usr/bin/python3 - "$out/scaling" "$cullers" <<'PY'
import csv, json, math, sys, pathlib
d, cullers = pathlib.Path(sys.argv[1]), int(sys.argv[2])
rows = list(csv.DictReader(open(d / "results.csv")))
points = sorted({(r["family"], int(r["requested_leaves"])) for r in rows})
assert points == [("boxes", 1000), ("boxes", 3000), ("city", 1000), ("city", 3000)], points
for p in points:
    prow = [r for r in rows if (r["family"], int(r["requested_leaves"])) == p]
    assert len(prow) == cullers, f"{p}: {len(prow)} cullers, the registry has {cullers}"
    first = prow[0]
    leaves, nodes = int(first["leaves"]), int(first["nodes"])
    if p[0] == "boxes":
        assert leaves == p[1] and nodes == 2 * leaves - 1, (p, leaves, nodes)
    else:  # whole blocks of 50 leaves: 1e3 -> 4 x 4 blocks, 3000 -> 8 x 8; a block is 67 nodes
        blocks = round((p[1] / 50) ** 0.5)
        assert leaves == 50 * blocks * blocks and nodes == 2 + 67 * blocks * blocks, (p, leaves, nodes)
    by = {r["culler"]: r for r in prow}
    for r in prow:
        for k in ("us_per_frame", "us_per_frame_min", "us_per_frame_max", "scene_ms", "bind_ms"):
            v = float(r[k]); assert math.isfinite(v) and v >= 0, (k, r)
        assert float(r["us_per_frame_min"]) <= float(r["us_per_frame"]) <= float(r["us_per_frame_max"]), r
        if r["culler"] != "none":
            assert float(r["us_per_frame"]) > 0 and float(r["nodes_visited_per_frame"]) > 0, r
            assert float(r["ns_per_visited_node"]) > 0, r
    # The flat batch tests every leaf and nothing else; the hierarchy's cullers fewer nodes.
    assert float(by["flat-aabb"]["nodes_visited_per_frame"]) == leaves, by["flat-aabb"]
    assert float(by["simd-aabb"]["nodes_visited_per_frame"]) < nodes
    # The same box test through other traversals sees the same leaves, frame for frame summed.
    same = {float(by[c]["visible_leaves_per_frame"]) for c in ("simd-aabb", "wide4-aabb", "wide8-aabb", "flat-aabb", "simd-aabb-mt")}
    assert len(same) == 1 and 0 < same.pop() < leaves, (p, same)
    # none culls nothing; the walk sees part of the scene only.
    assert float(by["none"]["visible_leaves_per_frame"]) == leaves
    # Bound structures hold memory of their own: the wide trees and the flat batch copy boxes.
    for c in ("wide8-aabb", "flat-aabb", "simd-aabb"):
        assert int(by[c]["bind_bytes"]) > 0, (p, c, by[c]["bind_bytes"])
report = (d / "report.md").read_text()
for heading in ("## city", "## boxes", "### Cull time, µs per frame", "### Who wins", "### ns per visited node",
                "### Memory: the culler's own bytes per hierarchy node", "### Build: Culler::bind, ms"):
    assert heading in report, heading
j = json.load(open(d / "results.json"))
assert j["walk"]["quick"] is True and j["walk"]["frames"] == 20 and len(j["points"]) == 4
for p in j["points"]:
    assert len(p["cullers"]) == cullers and all(len(c["path_us_per_round"]) == 1 for c in p["cullers"])
svgs = sorted(x.name for x in d.glob("*.svg"))
assert svgs == sorted(f"scaling_{f}_{k}.svg" for f in ("boxes", "city") for k in ("us_per_frame", "ns_per_node", "bytes_per_node")), svgs
for s in d.glob("*.svg"):
    text = s.read_text()
    assert text.startswith("<svg") and text.rstrip().endswith("</svg>") and text.count("<polyline") == cullers, s
print("bench --scaling --quick complete:", len(rows), "rows")
PY
