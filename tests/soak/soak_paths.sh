#!/bin/sh
# Writes the long street walk the memory soaks play: FRAMES frames of general navigation through
# the city at 30 Hz. Usage: soak_paths.sh VFCVIEW FILE FRAMES
set -eu
"$1" gen-path general --scene city --frames "$3" --seed 7 -o "$2" > /dev/null
