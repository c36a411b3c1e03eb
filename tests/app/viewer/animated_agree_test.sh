#!/usr/bin/env bash
# With the factory's objects moving (--animate), the viewer and the headless capture agree: the
# viewer steps through the path one frame per keyframe and poses the objects at each keyframe's
# time, as the capture does, so both refit the same hierarchy and report the same per-frame
# culling and occlusion counters, with the refit's time in a column of its own. The motion must
# change what is culled (against the same capture at rest), and the viewer refuses to animate a
# scene with nothing that moves, with one line naming the script line.
# usage: animated_agree_test.sh VFCVIEW WORK_DIR SMALL_SCENE
set -euo pipefail
vfcview=$1 work=$2/animated_agree small=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work"
cullers=("vfc-aabb:pc,mask,tr" "frontier-aabb")
occlusion="hiz:cpu"
frames=20
. "$(dirname "$0")/x_server.sh"
start_x_server

"$vfcview" gen-path translation --scene factory --frames $frames --seed 3 -o path.csv
culler_args=()
for c in "${cullers[@]}"; do culler_args+=(--culler "$c"); done
"$vfcview" factory --headless --animate --camera-path path.csv --resolution 640x360 --quiet "${culler_args[@]}" \
    --occlusion "$occlusion" --timings headless.csv
"$vfcview" factory --headless --camera-path path.csv --resolution 640x360 --quiet "${culler_args[@]}" \
    --occlusion "$occlusion" --timings rest.csv
printf 'panels off\n' > panels.vfcs
for i in "${!cullers[@]}"; do
    xrun "$vfcview" factory --animate --resolution 640x360 --no-vsync --camera-path path.csv --step-path \
        --frames $frames --culler "${cullers[$i]}" --occlusion "$occlusion" --script panels.vfcs --timings "viewer_$i.csv"
done

/usr/bin/python3 - "$frames" "${cullers[@]}" <<'PY'
import csv, glob, sys
frames, cullers = int(sys.argv[1]), sys.argv[2:]
counters = ["nodes_visited", "plane_tests", "outside", "inside", "intersecting", "visible_leaves", "visible_triangles",
            "coherency_hits", "tr_early_outs", "occ_nodes_tested", "occ_leaves_removed", "occ_triangles_removed",
            "occ_occluder_leaves"]
pose = ["px", "py", "pz", "qx", "qy", "qz", "qw"]
def table(path):
    return {(r["culler"], int(r["frame"])): r for r in csv.DictReader(open(path))}
headless, rest = table("headless.csv"), table("rest.csv")
viewer = {}
for f in sorted(glob.glob("viewer_*.csv")): viewer.update(table(f))
failures, moved = [], 0
for c in cullers:
    for frame in range(frames):
        k = (c, frame)
        if k not in headless or k not in viewer:
            failures.append(f"no row for {k}"); continue
        h, v = headless[k], viewer[k]
        for col in pose + counters:
            if h[col] != v[col]: failures.append(f"{k} {col}: headless {h[col]}, viewer {v[col]}")
        if not (float(h["refit_us"]) > 0 and float(v["refit_us"]) > 0): failures.append(f"{k}: no refit time")
        moved += h["visible_triangles"] != rest[k]["visible_triangles"]
        if float(rest[k]["refit_us"]) != 0: failures.append(f"{k}: a capture at rest refits")
if moved < frames // 2: failures.append(f"the motion changed the visible triangles in only {moved} rows")
if failures:
    print("\n".join(failures[:40])); sys.exit(f"{len(failures)} disagreements")
print(f"animated: {len(cullers)} cullers x {frames} frames, viewer = headless; the motion changed {moved} rows")
PY

printf 'animate on\n' > animate.vfcs
set +e
xrun "$vfcview" "$small" --resolution 320x180 --script animate.vfcs 2> err.txt
rc=$?
set -e
[ $rc -eq 2 ] || { echo "animating a still scene: exit code $rc, expected 2"; exit 1; }
[ "$(wc -l < err.txt)" -eq 1 ] && grep -q "animate.vfcs:1: nothing in .* moves" err.txt ||
    { echo "animating a still scene: $(cat err.txt)"; exit 1; }
echo "a still scene refuses to animate: $(cat err.txt)"
