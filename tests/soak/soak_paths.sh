#!/bin/sh
# Writes the long walks the memory soaks play: FRAMES frames of general navigation through SCENE
# (default: the city) at 30 Hz. Usage: soak_paths.sh VFCVIEW FILE FRAMES [SCENE]
set -eu
"$1" gen-path general --scene "${4:-city}" --frames "$3" --seed 7 -o "$2" > /dev/null
