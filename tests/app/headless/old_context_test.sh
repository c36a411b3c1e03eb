#!/bin/sh
# On a GL 3.3 core context (Mesa's version override), the floor vfcview supports: every occluder
# runs (chc++ with GL_ANY_SAMPLES_PASSED, hiz:gpu's fragment-pass reduction) and its frames equal
# none's byte for byte; the paths that need GL 4.3 are refused by name elsewhere (CMakeLists.txt).
# Usage: old_context_test.sh VFCVIEW WORKDIR
set -eu
vfcview=$1
work=$2
rm -rf "$work"
mkdir -p "$work"
unset DISPLAY
export MESA_GL_VERSION_OVERRIDE=3.3 MESA_GLSL_VERSION_OVERRIDE=330
"$vfcview" gen-path general --scene factory --frames 6 --seed 3 -o "$work/path.csv"
"$vfcview" factory --headless --backend osmesa --camera-path "$work/path.csv" --frames 6 --resolution 320x180 \
    --occlusion none --occlusion hiz:cpu --occlusion hiz:gpu --occlusion chc++ \
    --output "$work/{occlusion}/{frame:02}.png" --summary "$work/summary.json"
grep -q '"gl_version": "3.3 ' "$work/summary.json" || {
    echo "FAIL: the capture did not run on a GL 3.3 context:" >&2
    grep gl_version "$work/summary.json" >&2
    exit 1
}
frames=$(ls "$work/none" | wc -l)
[ "$frames" -eq 6 ] || { echo "FAIL: $frames frames of none, not 6" >&2; exit 1; }
for occ in "$work"/*/; do
    for f in "$work/none"/*.png; do
        cmp -s "$f" "$occ$(basename "$f")" || { echo "FAIL: $occ$(basename "$f") differs from none's" >&2; exit 1; }
    done
done
echo "4 occluders x $frames frames identical on GL 3.3"
