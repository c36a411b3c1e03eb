#!/bin/sh
# A generated path through the built-in factory renders the same pixels with culling off and with
# the paper's culler and two baselines; the timings CSV has one row per frame and the summary the
# GL context. Usage: factory_cullers_agree.sh VFCVIEW WORKDIR
set -eu
vfcview=$1
dir=$2/factory
rm -rf "$dir" && mkdir -p "$dir"
"$vfcview" gen-path general --scene factory --frames 6 --seed 3 -o "$dir/path.csv"
"$vfcview" factory --headless --backend osmesa --camera-path "$dir/path.csv" --resolution 320x180 --warmup 1 \
    --culler none --output "$dir/none/{frame:03}.png" --timings "$dir/none.csv" --summary "$dir/none.json" --quiet
for c in vfc-aabb:all clip-aabb vfc-sphere:all vfc-obb:pc,mask; do
    "$vfcview" factory --headless --backend osmesa --camera-path "$dir/path.csv" --resolution 320x180 --warmup 0 \
        --culler "$c" --output "$dir/$c/{frame:03}.png" --reference "$dir/none" --reference-tolerance 0 --quiet
done
rows=$(wc -l < "$dir/none.csv")
[ "$rows" -eq 7 ] || { echo "timings: $rows lines, expected 7"; exit 1; }
grep -q '"gl_renderer"' "$dir/none.json" || { echo "summary lacks gl_renderer"; exit 1; }
echo "factory: none, vfc-aabb:all, clip-aabb, vfc-sphere:all, vfc-obb:pc,mask agree on 6 frames"
