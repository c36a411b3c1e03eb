#!/bin/sh
# Faults during a capture (docs/headless.md "Outputs"):
# 1. killed with SIGKILL at a random frame: every file under a final name (frames, timings,
#    summary) is complete; only temporary names may hold a partial file;
# 2. its output folder removed part-way: exit 2, one line naming the file, and the timings of
#    the frames rendered kept (complete rows, the first frames of the path).
# Usage: faults_test.sh VFCVIEW WORKDIR
set -eu
vfcview=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
cd "$work"
"$vfcview" gen-path general --scene factory --frames 600 --seed 3 -o path.csv > /dev/null

# Waits (up to 60 s) until FOLDER holds at least N frames.
wait_frames() {
    i=0
    while [ "$(ls "$1" 2>/dev/null | grep -c '^f.*\.png$')" -lt "$2" ]; do
        i=$((i + 1))
        [ $i -le 600 ] || { echo "no frames appeared in $1" >&2; exit 1; }
        sleep 0.1
    done
}
capture() {  # folder, then more options
    folder=$1
    shift
    # exec: the background job's pid is vfcview's own, so that kill -9 reaches it.
    exec "$vfcview" factory --headless --backend osmesa --camera-path path.csv --resolution 160x90 --quiet \
        --output "$folder/f{frame}.png" "$@"
}

# 1. SIGKILL after a random number of frames (3 to 12).
mkdir killed
kill_after=$(( $(od -An -N1 -tu1 /dev/urandom) % 10 + 3 ))
capture killed --timings killed/t.csv --summary killed/s.json 2> killed.err &
pid=$!
wait_frames killed "$kill_after"
kill -9 $pid
if wait $pid 2> /dev/null; then echo "the capture was not killed" >&2; exit 1; fi
/usr/bin/python3 - killed <<'EOF'
import json, os, struct, sys, zlib
folder = sys.argv[1]
def complete_png(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        return False
    pos = 8
    while pos + 12 <= len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        crc = data[pos + 8 + length:pos + 12 + length]
        if len(body) != length or len(crc) != 4 or zlib.crc32(kind + body) != struct.unpack(">I", crc)[0]:
            return False
        pos += 12 + length
        if kind == b"IEND":
            return pos == len(data)
    return False
frames = bad = 0
for name in sorted(os.listdir(folder)):
    path = os.path.join(folder, name)
    if ".tmp-" in name:
        continue  # a temporary name: allowed to be partial
    if name.endswith(".png"):
        frames += 1
        if not complete_png(path):
            print("incomplete frame under its final name:", name)
            bad += 1
    elif name in ("t.csv", "s.json"):
        # Written at the end of a whole run: a run killed after a few of its 600 frames has none.
        print("a killed run wrote", name)
        bad += 1
    else:
        print("unexpected file", name)
        bad += 1
print(f"killed: {frames} complete frames, {bad} bad files")
sys.exit(1 if bad or frames < 3 or frames >= 600 else 0)
EOF

# 2. The output folder vanishes after a few frames.
mkdir vanishing
set +e
capture vanishing --timings timings.csv 2> vanishing.err &
pid=$!
wait_frames vanishing 4
# A rename is atomic: every later write into vanishing/ fails (rm -rf alone can race a new file).
mv vanishing vanished
rm -rf vanished
wait $pid
rc=$?
set -e
cat vanishing.err
[ $rc -eq 2 ] || { echo "exit $rc, expected 2" >&2; exit 1; }
[ "$(wc -l < vanishing.err)" -eq 1 ] || { echo "not one line on stderr" >&2; exit 1; }
grep -q "vanishing/f" vanishing.err || { echo "the message does not name the frame file" >&2; exit 1; }
grep -q "timings.csv" vanishing.err || { echo "the message does not say where the timings are" >&2; exit 1; }
/usr/bin/python3 - timings.csv <<'EOF'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
frames = [int(r["frame"]) for r in rows]
assert len(rows) >= 4, f"only {len(rows)} rows kept"
assert frames == list(range(len(rows))), f"rows are not the first frames in order: {frames[:10]}"
assert all(r["qw"] not in (None, "") for r in rows), "an incomplete row"
print(f"vanishing: {len(rows)} frames' timings kept")
EOF
