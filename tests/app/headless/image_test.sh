#!/bin/sh
# One image test (declared with vfc_image_test, tests/CMakeLists.txt). For a generated path through
# a built-in scene, frames rendered with culling `none` and with each culler of CULLERS are
# pixel-identical (culling never changes a pixel); the capture's timings have one row per frame and
# its summary names the GL context; frame 0 matches the committed REFERENCE image on all but
# THRESHOLD of its pixels. CULLERS "all" means each registry name and, for those with options,
# every combination of them; REFERENCE "-" means none. OCCLUSION (optional, "-" for none) lists
# occluders: every culler is then also run with each of them behind it, and those frames too must be
# those of `none` (an exact occluder never changes a pixel). `none` is drawn with one draw call per
# draw item (--submit per-leaf), everything else batched (--submit indirect): the two submissions
# must give the same pixels too (docs/drawing.md). One more capture culls on the GPU instead
# (--culler none --submit gpu, docs/drawing.md, "GPU-driven culling"): its frames too are none's.
# ANIMATE "animate" runs every capture with --animate (the scene's objects moving, refit each frame);
# the frames must then also differ from those of the scene at rest.
# Usage: image_test.sh VFCVIEW WORKDIR SCENE CULLERS FRAMES SEED WxH FRAME_TIMEOUT REFERENCE THRESHOLD
#        [OCCLUSION [ANIMATE]]
# Everything is written under WORKDIR, in the build tree: a missing REFERENCE fails the test and
# says where the candidate frame is, it is never written into the source tree.
set -eu
vfcview=$1 dir=$2 scene=$3 cullers=$4 frames=$5 seed=$6 size=$7 timeout=$8 reference=$9 threshold=${10}
occluders=${11:--}
motion=""
[ "${12:-}" = animate ] && motion=--animate
fail() { echo "$scene: $*"; exit 1; }
rm -rf "$dir" && mkdir -p "$dir"
"$vfcview" gen-path general --scene "$scene" --frames "$frames" --seed "$seed" -o "$dir/path.csv"
capture() {
    "$vfcview" "$scene" --headless --backend osmesa --camera-path "$dir/path.csv" --resolution "$size" \
        --frame-timeout "$timeout" --quiet $motion "$@"
}
if [ "$cullers" = all ]; then
    # Every culler configuration: each registry name, and for those with options every combination.
    cullers=$("$vfcview" --list-culler-configs)
    [ "$(echo "$cullers" | wc -l)" -gt 1 ] || fail "--list-culler-configs listed too few configurations"
fi
specs="" n=0
for c in $cullers; do specs="$specs --culler $c" n=$((n + 1)); done

# `none` on its own, with the timings and the summary.
capture --warmup 1 --culler none --submit per-leaf --output "$dir/none/{frame:03}.png" --timings "$dir/none.csv" \
    --summary "$dir/none.json"
rows=$(wc -l < "$dir/none.csv")
[ "$rows" -eq $((frames + 1)) ] || fail "timings: $rows lines, expected $((frames + 1))"
grep -q '"gl_renderer"' "$dir/none.json" || fail "summary lacks gl_renderer"
# Every culler in one capture; each writes frames of its own, identical to those of `none`.
# shellcheck disable=SC2086
capture --warmup 0 --submit indirect $specs --output "$dir/cullers/{culler}/{frame:03}.png"
written=$(find "$dir/cullers" -mindepth 1 -maxdepth 1 -type d | wc -l)
[ "$written" -eq "$n" ] || fail "$written culler folders for $n cullers"
# Every frame in folder $1 is byte-identical to none's; $2 names the folder's stages in the message.
same_as_none() {
    for f in "$dir/none"/*.png; do
        cmp -s "$f" "$1/$(basename "$f")" || fail "$2 changes pixels of $(basename "$f")"
    done
}
for d in "$dir"/cullers/*/; do same_as_none "$d" "culler $(basename "$d")"; done
# GPU-driven culling: no CPU culler, the compute passes cull and compact; its summary says so.
capture --warmup 0 --culler none --submit gpu --output "$dir/gpu/{frame:03}.png" --summary "$dir/gpu.json"
grep -q '"submit": "gpu"' "$dir/gpu.json" || fail "the --submit gpu summary does not say \"submit\": \"gpu\""
same_as_none "$dir/gpu" "--submit gpu"

# Every culler with every occluder behind it, in one capture; again identical to `none`.
occluded=""
if [ "$occluders" != - ]; then
    ospecs="" m=0
    for o in $occluders; do ospecs="$ospecs --occlusion $o" m=$((m + 1)); done
    # shellcheck disable=SC2086
    capture --warmup 0 --submit indirect $specs $ospecs --output "$dir/occluded/{culler}/{occlusion}/{frame:03}.png"
    written=$(find "$dir/occluded" -mindepth 2 -maxdepth 2 -type d | wc -l)
    [ "$written" -eq $((n * m)) ] || fail "$written culler/occluder folders for $n cullers x $m occluders"
    for d in "$dir"/occluded/*/*/; do
        same_as_none "$d" "culler/occluder $(basename "$(dirname "$d")")/$(basename "$d")"
    done
    occluded=", behind each of which $occluders agree too"
fi

if [ "$reference" != - ]; then
    candidate=$dir/none/000.png
    if [ ! -f "$reference" ]; then
        echo "$scene: no reference image $reference"
        echo "  the candidate (frame 0 with culling none) is $candidate"
        echo "  look at it; if it is right, commit it: cp '$candidate' '$reference' && git add '$reference'"
        exit 1
    fi
    mkdir -p "$dir/ref" && cp "$reference" "$dir/ref/000.png"
    capture --frames 1 --culler none --output "$dir/check/{frame:03}.png" --reference "$dir/ref" \
        --reference-threshold "$threshold" ||
        fail "frame 0 differs from $reference on more than $threshold of its pixels (frames in $dir/check)"
fi
moving=""
if [ -n "$motion" ]; then
    motion=""
    capture --warmup 1 --culler none --submit per-leaf --output "$dir/rest/{frame:03}.png"
    [ "$(find "$dir/rest" -name '*.png' | wc -l)" -eq "$frames" ] || fail "the capture at rest wrote too few frames"
    changed=0
    for f in "$dir/none"/*.png; do cmp -s "$f" "$dir/rest/$(basename "$f")" || changed=$((changed + 1)); done
    [ "$changed" -gt 0 ] || fail "--animate changed no frame: nothing moved in view"
    moving=", with the objects moving ($changed of $frames frames differ from the scene at rest)"
fi
matched=""
[ "$reference" = - ] || matched="; frame 0 matches $(basename "$reference")"
echo "$scene: none (per-leaf), GPU-driven culling and $n culler configurations (indirect) agree pixel for pixel on $frames frames$occluded$moving$matched"
