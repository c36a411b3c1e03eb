#!/usr/bin/env bash
# The committed scenes/ folder against the current vfcview:
#   paths  every camera path listed in scenes/paths/paths.txt, regenerated now, must be
#          byte-identical to the committed file (a generator change that would make benchmark
#          runs incomparable across versions fails here, and must be a deliberate re-commit);
#          every committed .csv must be listed, and scenes/README.md must show each command.
#   small  scenes/small/small.gltf loads, with the node, leaf and triangle counts of its README.
set -euo pipefail
vfcview=$1
repo=$2
what=$3
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cd "$repo"

case "$what" in
paths)
    manifest=scenes/paths/paths.txt
    listed=()
    failures=0
    while IFS= read -r line; do
        [[ -z "$line" || "$line" == \#* ]] && continue
        read -r -a args <<<"$line"
        n=${#args[@]}
        if (( n < 3 )) || [[ "${args[n - 2]}" != "-o" ]]; then
            echo "$manifest: line does not end in '-o FILE': $line" >&2
            exit 1
        fi
        committed=${args[n - 1]}
        listed+=("$committed")
        grep -qF -- "vfcview $line" scenes/README.md ||
            { echo "scenes/README.md does not show: vfcview $line" >&2; failures=$((failures + 1)); }
        fresh="$out/$(basename "$committed")"
        "$vfcview" "${args[@]:0:n-1}" "$fresh" 2>/dev/null
        if ! cmp -s "$fresh" "$committed"; then
            echo "$committed differs from what 'vfcview $line' writes now:" >&2
            cmp "$fresh" "$committed" >&2 || true
            failures=$((failures + 1))
        fi
    done <"$manifest"
    for f in scenes/paths/*.csv; do
        printf '%s\n' "${listed[@]}" | grep -qxF "$f" ||
            { echo "$f is in scenes/paths but not listed in $manifest" >&2; failures=$((failures + 1)); }
    done
    if (( failures > 0 )); then
        echo "$failures problem(s). If the generator changed on purpose, regenerate the paths with the" >&2
        echo "commands in $manifest, commit them, and say so: benchmark results before and after differ." >&2
        exit 1
    fi
    echo "${#listed[@]} committed camera paths match the generator"
    ;;
small)
    "$vfcview" export-bounds scenes/small/small.gltf -o "$out/small.json"
    "$vfcview" export-bounds scenes/small/small.gltf --hierarchy rebuilt -o "$out/small-rebuilt.json"
    /usr/bin/python3 - "$out" <<'PY'
import json, sys
d = sys.argv[1]
authored = json.load(open(f"{d}/small.json"))
t = authored["totals"]
want = {"nodes": 9, "leaves": 7, "triangles": 66, "sceneTriangles": 66, "depth": 2}
assert {k: t[k] for k in want} == want, f"authored totals {t}, expected {want}"
nodes = authored["nodes"]
# Depth-first: the root, floor, the shelf group with its two crates, tower, roof, tilted crate, camera.
assert [n["parent"] for n in nodes] == [-1, 0, 0, 2, 2, 0, 0, 0, 0], [n["parent"] for n in nodes]
assert [n["triangles"] for n in nodes] == [66, 12, 24, 12, 12, 12, 6, 12, 0], [n["triangles"] for n in nodes]
root = nodes[0]["aabb"]
# The scene's extent, grown by the import's allowance for a GPU's own rounding of its transforms
# (10 units of 2^-24 of the coordinates here: docs/culling.md).
for got, exact, outward in [(root["min"], [-5, -0.1, -3], -1), (root["max"], [5, 4, 3], 1)]:
    for g, e in zip(got, exact):
        assert 0 <= (g - e) * outward <= 1e-5, root
rebuilt = json.load(open(f"{d}/small-rebuilt.json"))["totals"]
assert rebuilt["triangles"] == 66, rebuilt
print("scenes/small/small.gltf:", t)
PY
    ;;
*)
    echo "usage: scenes_test.sh VFCVIEW REPO paths|small" >&2
    exit 2
    ;;
esac
