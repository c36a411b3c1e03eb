#!/usr/bin/env bash
# The viewer's, the headless capture's and the bench's per-frame culling counters are the same
# numbers for the same poses and cullers: what the Stats panel shows is what the files report.
# The viewer steps through the path one frame per keyframe (--step-path), sampled evenly in time
# as the capture and the bench sample it, so all three see the same frusta (the path's keyframes
# are unevenly spaced on purpose); temporal cullers (pc, tr) must also agree from their second
# frame on, which a counter that adds up across frames would break.
# With an occlusion stage (hiz:cpu) the viewer's and the capture's occ_* counters agree as well
# (the bench has no occlusion stage yet): the occluder's temporal state sees the same frames.
# usage: counters_agree_test.sh VFCVIEW WORK_DIR
set -euo pipefail
vfcview=$1 work=$2/counters_agree
rm -rf "$work" && mkdir -p "$work" && cd "$work"
cullers=("vfc-aabb:pc,mask,tr" "simd-aabb" "vfc-sphere:pc,oct,mask,tr")
compare="clip-aabb"
frames=24
. "$(dirname "$0")/x_server.sh"
start_x_server

"$vfcview" gen-path general --scene factory --frames $frames --seed 7 -o evenly.csv
# Keyframes unevenly spaced in time, as a path recorded in the viewer has them: every tool must
# sample it the same way (evenly in time, one frame per keyframe).
/usr/bin/python3 - <<'PY'
import csv
rows = list(csv.reader(open("evenly.csv")))
out = [rows[0]] + [[f"{(float(r[0]) * 30) ** 1.5 / 30:.9g}"] + r[1:] for r in rows[1:]]
csv.writer(open("path.csv", "w", newline="")).writerows(out)
PY
culler_args=()
for c in "${cullers[@]}" "$compare"; do culler_args+=(--culler "$c"); done
"$vfcview" factory --headless --camera-path path.csv --resolution 640x360 --quiet "${culler_args[@]}" \
    --timings headless.csv
# Panels off: the scene then has the whole window, the aspect the headless capture renders at.
printf 'panels off\ncompare %s\n' "$compare" > compare.vfcs
for i in "${!cullers[@]}"; do
    xrun "$vfcview" factory --resolution 640x360 --no-vsync --camera-path path.csv --step-path --frames $frames \
        --culler "${cullers[$i]}" --script compare.vfcs --timings "viewer_$i.csv"
done
occlusion="hiz:cpu"
"$vfcview" factory --headless --camera-path path.csv --resolution 640x360 --quiet "${culler_args[@]}" \
    --occlusion "$occlusion" --depth-seed --timings occ_headless.csv
printf 'panels off\n' > panels.vfcs
for i in "${!cullers[@]}"; do
    xrun "$vfcview" factory --resolution 640x360 --no-vsync --camera-path path.csv --step-path --frames $frames \
        --culler "${cullers[$i]}" --occlusion "$occlusion" --depth-seed --script panels.vfcs --timings "occ_viewer_$i.csv"
done
"$vfcview" bench --quick --scenes factory --camera-path path.csv --hierarchy authored --resolution 640x360 \
    --frame-counters --output bench >/dev/null

/usr/bin/python3 - "$frames" "$compare" "$occlusion" "${cullers[@]}" <<'PY'
import csv, glob, sys
frames, compare, occlusion, cullers = int(sys.argv[1]), sys.argv[2], sys.argv[3], sys.argv[4:]
counters = ["nodes_visited", "plane_tests", "outside", "inside", "intersecting", "visible_leaves",
            "visible_triangles", "coherency_hits", "octant_uses", "masked_planes", "tr_early_outs", "exact_tests",
            "paired_planes", "cone_rejects"]
pose = ["px", "py", "pz", "qx", "qy", "qz", "qw"]

def table(rows):
    out = {}
    for r in rows:
        key = (r["culler"], int(r["frame"]))
        assert key not in out, f"two rows for {key}"
        out[key] = r
    return out

headless = table(csv.DictReader(open("headless.csv")))
bench = table(csv.DictReader(open("bench/frame_counters.csv")))
viewer = {}
for f in sorted(glob.glob("viewer_*.csv")):
    for k, r in table(csv.DictReader(open(f))).items():
        if k[0] == compare and k in viewer:  # every viewer run compares with the same culler
            assert [r[c] for c in counters] == [viewer[k][c] for c in counters], f"{f}: compare rows differ at {k}"
        viewer[k] = r
failures = []
for culler in cullers + [compare]:
    for frame in range(frames):
        k = (culler, frame)
        for name, t in (("headless", headless), ("viewer", viewer), ("bench", bench)):
            if k not in t: failures.append(f"{name} has no row for {k}")
        if any(k not in t for t in (headless, viewer, bench)): continue
        h, v, b = headless[k], viewer[k], bench[k]
        if [h[c] for c in pose] != [v[c] for c in pose]:
            failures.append(f"{k}: viewer pose {[v[c] for c in pose]} != headless {[h[c] for c in pose]}")
        for c in counters:
            if not (h[c] == v[c] == b[c]):
                failures.append(f"{k} {c}: headless {h[c]}, viewer {v[c]}, bench {b[c]}")
# The path must exercise the temporal counters, or agreeing on them proves little.
assert any(int(headless[("vfc-aabb:pc,mask,tr", f)]["coherency_hits"]) > 0 for f in range(frames)), "pc never hit"

# The occlusion stage's counters (not its times), viewer against capture, row for row.
occ_counters = ["occ_nodes_tested", "occ_nodes_occluded", "occ_texels_tested", "occ_leaves_removed", "occ_triangles_removed",
                "occ_occluder_leaves", "occ_occluder_triangles", "occ_occluder_draw_calls", "occ_pixel_owners", "occ_queries_issued",
                "occ_queries_waited"]
occ_headless = table(csv.DictReader(open("occ_headless.csv")))
occ_viewer = {}
for f in sorted(glob.glob("occ_viewer_*.csv")):
    occ_viewer.update(table(csv.DictReader(open(f))))
for culler in cullers:
    for frame in range(frames):
        k = (culler, frame)
        if k not in occ_headless or k not in occ_viewer:
            failures.append(f"occlusion: {'headless' if k not in occ_headless else 'viewer'} has no row for {k}")
            continue
        h, v = occ_headless[k], occ_viewer[k]
        if not (h["occlusion"] == v["occlusion"] == occlusion):
            failures.append(f"{k}: occlusion column headless {h['occlusion']}, viewer {v['occlusion']}")
        # depth_seeded too: the viewer's scene view seeds its depth from the occluder's as the capture does.
        for c in pose + counters + occ_counters + ["depth_seeded"]:
            if h[c] != v[c]:
                failures.append(f"{k} {occlusion} {c}: headless {h[c]}, viewer {v[c]}")
# The stage must remove leaves along the path, or agreeing on its counters proves little.
assert any(int(r["occ_leaves_removed"]) > 0 for r in occ_headless.values()), "occlusion never removed a leaf"
assert all(r["depth_seeded"] == "1" for r in occ_headless.values()), "hiz:cpu's frames are not all seeded (--depth-seed)"
if failures:
    print("\n".join(failures[:40]))
    sys.exit(f"{len(failures)} disagreements")
print(f"counters agree: {len(cullers) + 1} cullers x {frames} frames x {len(counters)} counters, viewer = headless = bench;"
      f" with {occlusion}: {len(cullers)} cullers x {len(occ_counters)} occ_* counters, viewer = headless")
PY
