#!/bin/sh
# A read-only output folder: every command that writes (a capture's frames and timings,
# export-gltf, export-bounds, gen-path, bench) stops with one line naming the folder and exit 2,
# before its work (bench: before its first measurement). Permissions do not bind root, so as
# root the commands run as `nobody` in a user namespace (unshare); where that is refused too the
# test says so and is skipped (exit 77). Usage: read_only_output_test.sh VFCVIEW WORKDIR
set -u
vfcview=$1 work=$2
rm -rf "$work" && mkdir -p "$work/ro" && cd "$work" || exit 1
chmod 555 ro
fail() { echo "$*" >&2; exit 1; }
if [ "$(id -u)" -eq 0 ]; then
    unshare --user --map-user=65534 true 2> /dev/null ||
        { echo "skipped: running as root and 'unshare --user' is refused, so no folder is read-only to this test"; exit 77; }
    as_user() { unshare --user --map-user=65534 "$@"; }
else
    as_user() { "$@"; }
fi
# A check that the folder really is read-only to the commands.
as_user sh -c ': > ro/probe' 2> /dev/null && fail "ro/ is writable: the test cannot run"

# expect NAME MESSAGE-REGEX COMMAND...: exit 2, exactly one line on stderr, matching.
expect() {
    name=$1 pattern=$2
    shift 2
    as_user "$@" > "$name.out" 2> "$name.err"
    rc=$?
    [ $rc -eq 2 ] || { cat "$name.err"; fail "$name: exit $rc, expected 2"; }
    [ "$(wc -l < "$name.err")" -eq 1 ] || { cat "$name.err"; fail "$name: not one line on stderr"; }
    grep -Eq "$pattern" "$name.err" || { cat "$name.err"; fail "$name: the line does not say '$pattern'"; }
    echo "ok $name: $(cat "$name.err")"
}
denied="Permission denied"
expect frames "^vfcview: cannot write to the output folder ro: $denied$" \
    "$vfcview" factory --headless --backend osmesa --frames 2 --resolution 160x90 --output "ro/f{frame}.png"
expect timings "^vfcview: cannot write to the output folder ro: $denied$" \
    "$vfcview" factory --headless --backend osmesa --frames 2 --resolution 160x90 --timings ro/t.csv
expect export_gltf "^vfcview export-gltf: cannot write to the output folder ro: $denied$" \
    "$vfcview" export-gltf factory -o ro/factory.glb
expect export_bounds "^vfcview export-bounds: cannot write to the output folder ro: $denied$" \
    "$vfcview" export-bounds factory -o ro/bounds.json
expect export_subfolder "^vfcview export-gltf: cannot create the output folder ro/sub: $denied$" \
    "$vfcview" export-gltf factory -o ro/sub/factory.glb
expect gen_path "^vfcview gen-path: cannot write ro/p.csv: $denied$" \
    "$vfcview" gen-path general --scene factory --frames 10 -o ro/p.csv
# One line: it stopped before its first progress line.
expect bench "^vfcview bench: cannot create the output folder ro/bench: $denied$" \
    "$vfcview" bench --quick --output ro/bench
[ -z "$(ls ro)" ] || fail "something was written into ro/: $(ls ro)"
echo "ok: every command refused the read-only folder with one line"
