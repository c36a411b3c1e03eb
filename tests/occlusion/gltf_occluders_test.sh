#!/bin/sh
# Occlusion on imported glTF models (../shared/models, not ours): along a generated walk, each
# occluder's frames against those of `--occlusion none`, with the differing-pixel count of every
# frame printed (an exact occluder differs in none; the count is reported, not hidden). CMake
# registers it only where the models are there; a missing one fails.
# Usage: gltf_occluders_test.sh VFCVIEW IMAGE_COMPARE MODELS_DIR WORKDIR
set -eu
vfcview=$1 compare=$2 models=$3 dir=$4
[ -d "$models" ] || { echo "$models not found" >&2; exit 1; }
rm -rf "$dir" && mkdir -p "$dir"
failed=0
for model in 2CylinderEngine/2CylinderEngine.gltf VC/VC.gltf dream-apartment/dream-apartment.gltf Duck/Duck.gltf; do
    file=$models/$model
    [ -f "$file" ] || { echo "$model: missing from $models"; failed=1; continue; }
    name=$(basename "$model" .gltf)
    "$vfcview" gen-path general --scene "$file" --frames 6 --seed 2 -o "$dir/$name.csv" > /dev/null
    "$vfcview" "$file" --headless --backend osmesa --camera-path "$dir/$name.csv" --resolution 320x180 --quiet \
        --culler simd-aabb --occlusion none --occlusion hiz:cpu --occlusion hiz:gpu --occlusion chc++ --occlusion chc++:owners \
        --output "$dir/$name/{occlusion}/{frame:02}.png" --timings "$dir/$name.timings.csv"
    # How much each occluder removed, from the timings (columns found by name).
    awk -F, -v model="$name" 'NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
        { removed[$col["occlusion"]] += $col["occ_leaves_removed"]; kept[$col["occlusion"]] += $col["visible_leaves"] }
        END { for (o in removed) if (o != "none") printf "%s %s: removed %d of %d frustum-visible leaves\n", model, o, removed[o], kept[o] }' \
        "$dir/$name.timings.csv"
    for occluder in hiz_cpu hiz_gpu chc++ chc++_owners; do
        for f in "$dir/$name/none"/*.png; do
            frame=$(basename "$f")
            line=$("$compare" "$dir/$name/$occluder/$frame" "$f" --tolerance 0 --threshold 0) || failed=1
            echo "$name $occluder frame ${frame%.png}: ${line##*: }"
        done
    done
done
exit $failed
