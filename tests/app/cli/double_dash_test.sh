#!/bin/sh
# `vfcview --headless -- -x.glb` renders the scene file -x.glb: `--` ends the options.
set -eu
vfcview=$1 work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work"
"$vfcview" export-gltf cell --output=-x.glb
"$vfcview" --headless --backend osmesa --resolution 64x36 --warmup 0 --quiet --output frame.png --summary s.json -- -x.glb
[ -s frame.png ] || { echo "FAIL: frame.png not written" >&2; exit 1; }
grep -q '"-x.glb"\|-x\.glb' s.json || { echo "FAIL: the summary does not name -x.glb" >&2; exit 1; }
echo "PASS: -x.glb opened after --"
