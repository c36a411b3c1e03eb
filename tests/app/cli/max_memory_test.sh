#!/bin/sh
# --max-memory: a 200,000-node glTF that needs about 300 MB stops under a 128M limit with one line
# naming the file and exit 2, loads under 2G, and a bad size is a usage error. A GL context under
# a limit its driver cannot start in is refused in one line (Mesa would crash inside the driver).
# Usage: max_memory_test.sh VFCVIEW WORKDIR
set -u
vfcview=$1 work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
/usr/bin/python3 "$(dirname "$0")/../../tools/flat_gltf.py" 200000 flat.gltf || exit 1
fail() { echo "$*" >&2; exit 1; }

"$vfcview" export-bounds flat.gltf -o small.json --max-memory 128M 2> small.err
rc=$?
cat small.err
[ $rc -eq 2 ] || fail "under 128M: exit $rc, expected 2"
[ "$(wc -l < small.err)" -eq 1 ] || fail "under 128M: not one line on stderr"
grep -q "flat.gltf: out of memory" small.err || fail "under 128M: the line does not name the file and the reason"
[ ! -e small.json ] || fail "under 128M: an output was written"

"$vfcview" --max-memory=2G export-bounds flat.gltf -o big.json 2> big.err || { cat big.err; fail "under 2G: failed"; }
[ -s big.json ] || fail "under 2G: no output"

"$vfcview" export-bounds flat.gltf -o x.json --max-memory 12Q 2> bad.err
rc=$?
[ $rc -eq 2 ] || fail "a bad size: exit $rc, expected 2"
grep -q "^vfcview: --max-memory must be a size such as 512M or 4G (at least 16M), not '12Q'" bad.err || { cat bad.err; fail "a bad size: wrong message"; }
timeout 120 "$vfcview" cell --headless --frames 1 --max-memory 64M 2> gl.err
rc=$?
[ $rc -eq 2 ] || { cat gl.err; fail "a GL context under 64M: exit $rc, expected 2"; }
[ "$(wc -l < gl.err)" -eq 1 ] || { cat gl.err; fail "a GL context under 64M: not one line on stderr"; }
grep -q "the process may use 64 MiB of data (--max-memory or ulimit -d), less than the 256 MiB a GL driver needs" gl.err ||
    { cat gl.err; fail "a GL context under 64M: the line does not say why"; }
echo "ok: refused under 128M, loaded under 2G, bad size refused, GL refused under 64M"
