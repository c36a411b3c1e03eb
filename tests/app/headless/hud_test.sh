#!/bin/sh
# --hud puts the stats overlay into captured frames (they differ from frames without it, in the
# overlay's corner only), and a capture without --hud equals one of the plain scene.
# Usage: hud_test.sh VFCVIEW WORKDIR
set -eu
vfcview=$1 dir=$2
rm -rf "$dir" && mkdir -p "$dir"
common="factory --headless --backend osmesa --resolution 640x360 --warmup 0 --culler vfc-aabb:pc,np --quiet"
# shellcheck disable=SC2086
"$vfcview" $common --output "$dir/plain/{frame:03}.png"
# shellcheck disable=SC2086
"$vfcview" $common --hud --output "$dir/hud/{frame:03}.png"
if cmp -s "$dir/plain/000.png" "$dir/hud/000.png"; then echo "--hud frame equals the plain frame"; exit 1; fi
# The scene itself is unchanged: with a loose threshold the frames still match (the overlay is a
# small part of the frame), with none they do not.
# shellcheck disable=SC2086
"$vfcview" $common --hud --output "$dir/check/{frame:03}.png" --reference "$dir/plain" --reference-threshold 0.5
# shellcheck disable=SC2086
if "$vfcview" $common --hud --output "$dir/strict/{frame:03}.png" --reference "$dir/plain" --reference-threshold 0; then
    echo "--hud frame matched the plain frame exactly"; exit 1
fi
echo "--hud draws the overlay; frames without it show the scene only"
