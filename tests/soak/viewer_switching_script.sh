#!/bin/sh
# Writes the viewer soak's script: FRAMES frames in blocks of 100, each switching the culler (the
# registry's, with and without options), an option, the compare culler and, given `rebuilt` for a
# scene that has a rebuilt hierarchy (a glTF file), the hierarchy, and every 1,000 frames
# reloading the scene. Usage: viewer_switching_script.sh FILE FRAMES SCENE [rebuilt]
set -eu
file=$1 frames=$2 scene=$3 hierarchies=${4:-authored}
cullers="vfc-aabb:pc,mask,np simd-aabb vfc-obb:pc,oct vfc-sphere flat-aabb wide8-aabb clip-aabb vfc-dop14:pc none vfc-aabb:all"
: > "$file"
block=0
while [ $((block * 100)) -lt "$frames" ]; do
    set -- $cullers
    shift $((block % 10))
    echo "culler $1" >> "$file"
    case $1 in vfc-*) echo "option mask $([ $((block % 2)) -eq 0 ] && echo on || echo off)" >> "$file" ;; esac
    if [ "$hierarchies" = rebuilt ]; then
        [ $((block % 2)) -eq 0 ] && echo "hierarchy rebuilt" >> "$file" || echo "hierarchy authored" >> "$file"
    fi
    [ $((block % 3)) -eq 0 ] && echo "compare simd-aabb" >> "$file" || echo "compare off" >> "$file"
    [ $((block % 4)) -eq 1 ] && echo "occlusion hiz" >> "$file"
    [ $((block % 4)) -eq 3 ] && echo "occlusion none" >> "$file"
    if [ $((block % 10)) -eq 9 ]; then
        echo "open $scene" >> "$file"
        echo "wait-load" >> "$file"
    fi
    echo "frames 100" >> "$file"
    block=$((block + 1))
done
