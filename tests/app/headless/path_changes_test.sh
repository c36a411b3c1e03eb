#!/bin/sh
# A camera path that changes while it is read (a recorder still appending to it): exit 2 and one
# line naming the file, instead of a path parsed half old, half new. The change is made by a
# preloaded read(2) (tests/tools/append_on_read.c) so that it happens on every run; the same
# file read without it is a good path, and a pipe is read only once. Usage: path_changes_test.sh
# VFCVIEW SHIM WORKDIR
set -u
vfcview=$1 shim=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "$*" >&2; exit 1; }
"$vfcview" gen-path general --scene factory --frames 20 -o path.csv > /dev/null 2>&1 || fail "gen-path failed"
LD_PRELOAD=$shim VFC_APPEND_ON_READ=path.csv "$vfcview" factory --headless --backend osmesa --camera-path path.csv \
    --resolution 64x36 --quiet 2> changed.err
rc=$?
cat changed.err
[ $rc -eq 2 ] || fail "exit $rc, expected 2"
[ "$(wc -l < changed.err)" -eq 1 ] || fail "not one line on stderr"
grep -q "^vfcview: path.csv: the camera path changed while it was read" changed.err || fail "the line does not say so"
[ "$(tail -1 path.csv)" = "999,0,0,0,0,0,0,1" ] || fail "the preloaded read did not append to the file"
# Read again, unchanged (without the appended line, which is not a valid next time): it loads.
head -n 21 path.csv > again.csv
"$vfcview" factory --headless --backend osmesa --camera-path again.csv --resolution 64x36 --quiet ||
    fail "the unchanged path did not load"
# A pipe is read once: the capture plays it and fingerprints the text it played (it hung reading
# the path a second time for the fingerprint), the same as the file's.
"$vfcview" factory --headless --backend osmesa --camera-path again.csv --resolution 64x36 --quiet --summary file.json ||
    fail "the file capture failed"
mkfifo pipe.csv
cat again.csv > pipe.csv &
timeout 120 "$vfcview" factory --headless --backend osmesa --camera-path pipe.csv --resolution 64x36 --quiet \
    --summary pipe.json || fail "the capture from a pipe failed or hung"
/usr/bin/python3 - file.json pipe.json <<'EOF2'
import json, sys
hashes = [json.load(open(f))["context"]["camera_path"]["hash_fnv1a64"] for f in sys.argv[1:]]
assert hashes[0] == hashes[1], f"the pipe's fingerprint {hashes[1]} is not the file's {hashes[0]}"
EOF2
[ $? -eq 0 ] || fail "fingerprints differ"
echo "ok: a path changed while read is refused, the same path unchanged loads, a pipe plays once"
