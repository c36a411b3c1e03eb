#!/bin/sh
# Writes the long walks the memory soaks play: FRAMES frames of general navigation through SCENE
# (default: the city) at 30 Hz. With LOOP, a LOOP-frame walk played again and again until FRAMES
# (time keeps rising; each lap starts back at the first pose): memory that a frame needs is then
# reached on the first lap, and only memory that accumulates with frames can grow on the later
# ones (docs/testing.md, "soak"). Usage: soak_paths.sh VFCVIEW FILE FRAMES [SCENE [LOOP]]
set -eu
vfcview=$1 file=$2 frames=$3 scene=${4:-city} loop=${5:-$3}
lap=$(mktemp)
trap 'rm -f "$lap"' EXIT
"$vfcview" gen-path general --scene "$scene" --frames "$loop" --seed 7 -o "$lap" > /dev/null
# Header, then the lap's rows with their time shifted by a lap's duration (LOOP / 30 s) per lap.
awk -F, -v OFS=, -v frames="$frames" -v loop="$loop" '
    NR == 1 { print; next }
    { row[++n] = $0; t[n] = $1 }
    END {
        if (n != loop) { print "soak_paths.sh: gen-path wrote " n " rows, not " loop > "/dev/stderr"; exit 1 }
        for (k = 0; k < frames; ++k) {
            i = k % n + 1
            $0 = row[i]; $1 = sprintf("%.17g", t[i] + int(k / n) * n / 30)
            print
        }
    }' "$lap" > "$file"
