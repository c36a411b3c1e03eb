#!/bin/sh
# Files that are not what a command expects, end to end: every one a single line on stderr and
# exit 2 (or, where it is fine, a run that works), never a hang or a replaced file.
#   - inputs: a FIFO that nothing writes to (refused after a wait), a device, a folder; a FIFO
#     whose writer opens it before or after the read starts is read (as a pipe is);
#   - outputs: a FIFO is written into once its reader opens it and stays a FIFO, a symbolic link
#     stays a link;
#     a result that is one of the inputs, or another result, is refused before anything is written;
#   - gen-path writes OSG text for a .path name (read back by the capture) and makes its folder;
#   - a bench with a bad scene name or a malformed file last fails before it measures the first;
#   - a listing with other arguments, and a flag given a value, are usage errors; `-o=FILE` is
#     `-o FILE`.
# Usage: odd_files_test.sh VFCVIEW WORKDIR
set -u
vfcview=$1 work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*" >&2; exit 1; }

# expect RC PATTERN CMD...: exit RC, stderr exactly one line matching PATTERN, within 60 s.
expect() {
    want=$1 pattern=$2
    shift 2
    timeout 60 "$@" > out.txt 2> err.txt
    rc=$?
    [ $rc -ne 124 ] || fail "hung: $*"
    [ $rc -eq "$want" ] || { cat err.txt >&2; fail "exit $rc, expected $want: $*"; }
    [ "$(wc -l < err.txt)" -eq 1 ] || { cat err.txt >&2; fail "not one line on stderr: $*"; }
    grep -q -- "$pattern" err.txt || { cat err.txt >&2; fail "stderr does not say '$pattern': $*"; }
}

"$vfcview" gen-path general --scene cell --frames 3 -o walk.csv 2> /dev/null || fail "gen-path"
mkfifo lonely.fifo fed.fifo out.fifo || fail "mkfifo"

# A FIFO that no process writes to is waited on for 10 s, then refused (one case: each takes 10 s).
expect 2 "lonely.fifo: no process wrote to the FIFO within 10 s" \
    "$vfcview" cell --headless --frames 1 --camera-path lonely.fifo
expect 2 "/dev/zero: is a device, not a camera path" "$vfcview" bench --quick --scenes cell --camera-path /dev/zero
expect 2 "\\.: is a folder, not a camera path" "$vfcview" bench --quick --scenes cell --camera-path .

# A FIFO whose writer comes before or after the reader is read to its end.
cat walk.csv > fed.fifo &
expect 0 "cell/fed.fifo .* done" "$vfcview" bench --quick --scenes cell --frames 3 --camera-path fed.fifo --output fed
wait
(sleep 1; cat walk.csv > fed.fifo) &
expect 0 "cell/fed.fifo .* done" "$vfcview" bench --quick --scenes cell --frames 3 --camera-path fed.fifo --output fed
wait

# Results into a FIFO (read by cat, which opens it before or after the writer) and through a
# symbolic link.
for delay in 0 1; do
    (sleep $delay; cat out.fifo > from-fifo.csv) &
    expect 0 "wrote 3 frames" "$vfcview" gen-path general --scene cell --frames 3 -o out.fifo
    wait
    cmp -s from-fifo.csv walk.csv || fail "the FIFO did not carry the path (reader after $delay s)"
done
[ -p out.fifo ] || fail "the FIFO was replaced"
ln -s target.csv link.csv
expect 0 "wrote 3 frames" "$vfcview" gen-path general --scene cell --frames 3 -o link.csv
[ -L link.csv ] && cmp -s target.csv walk.csv || fail "the link was replaced or the target not written"

# A result that is an input, or another result: refused, the input untouched.
cp walk.csv keep.csv
expect 2 "--timings keep.csv is also the --camera-path it reads" \
    "$vfcview" cell --headless --camera-path keep.csv --timings keep.csv
expect 2 "--summary ./t.csv is also where --timings writes" \
    "$vfcview" cell --headless --frames 1 --timings t.csv --summary ./t.csv
# Names a template makes count too, and frames may not go into the folder of their references.
# (A camera path is CSV whatever its name, so one may be named like a frame; an --output that
# does not end in .png is refused on its own.)
cp walk.csv walk0.png
expect 2 "--output walk0.png is also the --camera-path it reads" \
    "$vfcview" cell --headless --camera-path walk0.png --output 'walk{frame}.png'
cmp -s walk0.png walk.csv || fail "the camera path was overwritten by a frame"
expect 2 "--output walk{frame}.csv: frames are written as PNG; the name must end in .png" \
    "$vfcview" cell --headless --camera-path walk.csv --output 'walk{frame}.csv'
# A device or this process's stdout has no extension to check: a frame can go there.
"$vfcview" cell --headless --quiet --resolution 32x18 --output /dev/null || fail "a frame to /dev/null"
"$vfcview" cell --headless --quiet --resolution 32x18 --output /dev/stdout > piped.png || fail "a frame to stdout"
head -c 8 piped.png | od -An -c | grep -q "P   N   G" || fail "the frame on stdout is no PNG"
expect 2 "--output 0.png is also where --timings writes" \
    "$vfcview" cell --headless --frames 2 --output '{frame}.png' --timings 0.png
mkdir -p refs
expect 2 "--output refs/00000.png is in the --reference folder refs, whose files it would replace" \
    "$vfcview" cell --headless --frames 1 --output 'refs/{frame:05}.png' --reference refs
# A reference that is a FIFO is no image (it used to hang the comparison): a mismatch, exit 1.
mkfifo refs/00000.png
timeout 60 "$vfcview" cell --headless --frames 1 --resolution 64x64 --quiet --output 'frames/{frame:05}.png' \
    --reference refs 2> err.txt
rc=$?
[ $rc -eq 1 ] || { cat err.txt >&2; fail "a FIFO as reference: exit $rc, expected 1"; }
grep -q "refs/00000.png: is not a file" err.txt || { cat err.txt >&2; fail "a FIFO as reference: not said"; }
# The bench's report does not replace a given path kept in its output folder.
mkdir -p kept && cp walk.csv kept/results.csv
expect 2 "--output kept/results.csv is also the --camera-path it reads" \
    "$vfcview" bench --quick --scenes cell --camera-path kept/results.csv --output kept
cmp -s kept/results.csv walk.csv || fail "the bench replaced its camera path"
cmp -s keep.csv walk.csv || fail "the camera path was overwritten"
"$vfcview" export-gltf cell -o cell.glb 2> /dev/null || fail "export-gltf"
cp cell.glb cell-copy.glb
expect 2 "-o cell.glb is also the SCENE it reads" "$vfcview" export-gltf cell.glb -o cell.glb
cmp -s cell.glb cell-copy.glb || fail "the scene was overwritten"
expect 2 "-o cell.glb is also the --scene it reads" "$vfcview" gen-path general --scene cell.glb -o cell.glb
cmp -s cell.glb cell-copy.glb || fail "gen-path overwrote its scene"
# A .gltf's external buffer is an input as much as the .gltf.
/usr/bin/python3 - <<'PY' || fail "writing tri.gltf"
import json, struct
open("tri.bin", "wb").write(struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0))
json.dump({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
           "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
           "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                          "min": [0, 0, 0], "max": [1, 1, 0]}],
           "bufferViews": [{"buffer": 0, "byteLength": 36}], "buffers": [{"uri": "tri.bin", "byteLength": 36}]},
          open("tri.gltf", "w"))
PY
cp tri.bin tri-copy.bin
expect 2 "-o tri.bin is also the SCENE's buffer or image it reads" "$vfcview" export-bounds tri.gltf -o tri.bin
expect 2 "-o tri.bin: this writes a .glb file; the name must end in .glb" "$vfcview" export-gltf tri.gltf -o tri.bin
expect 2 "--timings ./tri.bin is also the SCENE's buffer or image it reads" \
    "$vfcview" tri.gltf --headless --frames 1 --timings ./tri.bin
cmp -s tri.bin tri-copy.bin || fail "the scene's buffer was overwritten"

# gen-path: OSG text for .path, read back as it was written; a missing folder is made.
expect 0 "wrote 3 frames" "$vfcview" gen-path general --scene cell --frames 3 -o new/dir/walk.path
grep -q "," new/dir/walk.path && fail "walk.path is not OSG text"
"$vfcview" bench --quick --scenes cell --camera-path new/dir/walk.path --output osg 2> err.txt ||
    { cat err.txt >&2; fail "the written .path does not read back"; }

# The bench checks every scene before measuring the first (expect's one line: no progress line).
expect 2 "bogus: not a built-in scene name" "$vfcview" bench --quick --scenes cell,bogus --output never
# A malformed file last, or one the mode cannot measure, is refused before the first scene is measured.
printf 'glTF\002\000\000\000' > short.glb
expect 2 "short.glb: unexpected end of GLB header" "$vfcview" bench --quick --scenes cell,short.glb --output never
expect 2 "short.glb: unexpected end of GLB header" "$vfcview" bench --quick --animate --scenes factory,short.glb --output never
expect 2 "cell.glb: nothing in it moves" "$vfcview" bench --quick --animate --scenes factory,cell.glb --output never
[ ! -e never ] || fail "a refused bench wrote its output folder"

expect 2 "--version takes no other arguments" "$vfcview" --version extra
expect 2 "--list-cullers takes no other arguments" "$vfcview" --list-cullers --culler bogus
expect 2 "--quiet takes no value" "$vfcview" cell --headless --quiet=no
expect 2 "--output needs a value, not an empty one" "$vfcview" bench --output= --quick
[ ! -e ./--quick ] || fail "--output= took --quick as its value"
# A short option's `-o=FILE` is `-o FILE` (it once wrote a file named "=FILE").
expect 2 "--output needs a value, not an empty one" "$vfcview" export-gltf cell -o=
[ ! -e ./= ] || fail "-o= wrote a file named ="
"$vfcview" export-gltf cell -o=cell-eq.glb 2> /dev/null && [ -s cell-eq.glb ] && [ ! -e ./=cell-eq.glb ] ||
    fail "-o=cell-eq.glb did not write cell-eq.glb"
echo "ok: odd inputs and outputs refused or handled, nothing replaced or hung"
