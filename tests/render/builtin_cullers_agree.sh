#!/bin/sh
# For a generated path through a built-in scene, frames rendered with culling `none` and with every
# culler and every combination of its options are pixel-identical (culling never changes a pixel),
# and frame 0 matches the committed baseline image of that scene.
# Usage: builtin_cullers_agree.sh VFCVIEW SCENE WORKDIR BASELINE_DIR
# VFC_AGREE_FRAMES (default 4) and VFC_AGREE_TIMEOUT (seconds per frame over all cullers,
# default 60) size it for heavy scenes such as the million-node city.
set -eu
vfcview=$1 scene=$2 dir=$3/$2 baselines=$4
frames=${VFC_AGREE_FRAMES:-4} timeout=${VFC_AGREE_TIMEOUT:-60}
rm -rf "$dir" && mkdir -p "$dir"
"$vfcview" gen-path general --scene "$scene" --frames "$frames" --seed 5 -o "$dir/path.csv"
# Every culler configuration: each registry name, and for those with options every combination.
configs=$("$vfcview" --list-culler-configs)
specs="" n=0
for spec in $configs; do specs="$specs --culler $spec" n=$((n + 1)); done
[ "$n" -gt 1 ] || { echo "$scene: --list-culler-configs listed $n configurations"; exit 1; }
# shellcheck disable=SC2086
"$vfcview" "$scene" --headless --backend osmesa --camera-path "$dir/path.csv" --resolution 256x144 --warmup 0 \
    --frame-timeout "$timeout" $specs --output "$dir/{culler}/{frame:03}.png" --quiet
for d in "$dir"/*/; do
    c=$(basename "$d")
    for f in "$dir/none"/*.png; do
        cmp -s "$f" "$d/$(basename "$f")" || { echo "$scene: culler $c changes pixels of $(basename "$f")"; exit 1; }
    done
done
# Frame 0 against the baseline (a missing baseline is written for review and the test fails).
if [ ! -f "$baselines/$scene.png" ]; then
    cp "$dir/none/000.png" "$baselines/$scene.png"
    echo "$scene: no baseline yet; wrote $baselines/$scene.png, review and commit it"
    exit 1
fi
mkdir -p "$dir/ref" && cp "$baselines/$scene.png" "$dir/ref/000.png"
"$vfcview" "$scene" --headless --backend osmesa --camera-path "$dir/path.csv" --frames 1 --resolution 256x144 \
    --culler none --output "$dir/check/{frame:03}.png" --reference "$dir/ref" --reference-threshold 0.001 --quiet
echo "$scene: $n culler configurations agree pixel for pixel on $frames frames; frame 0 matches the baseline"
