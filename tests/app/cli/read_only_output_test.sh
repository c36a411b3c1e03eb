#!/bin/sh
# A read-only output folder: every command that writes (a capture's frames and timings,
# export-gltf, export-bounds, gen-path, bench) stops with one line naming the folder and exit 2,
# before its work (bench: before its first measurement), and leaves nothing behind. Permissions
# do not bind root's CAP_DAC_OVERRIDE, so as root the commands run without it (setpriv: a
# container's root may drop its own capabilities), or else in a user namespace where they own
# the folder and have no capabilities over it (unshare); where neither is allowed the test says
# so and is skipped (exit 77). Usage: read_only_output_test.sh VFCVIEW WORKDIR
set -u
vfcview=$1 work=$2
rm -rf "$work" && mkdir -p "$work/ro" && cd "$work" || exit 1
chmod 555 ro
fail() { echo "$*" >&2; exit 1; }
drop="--inh-caps=-all --bounding-set=-dac_override,-dac_read_search,-fowner"
if [ "$(id -u)" -ne 0 ]; then
    as_user() { "$@"; }
elif setpriv $drop true 2> /dev/null; then
    as_user() { setpriv $drop "$@"; }
elif unshare --user --map-user=65534 true 2> /dev/null; then
    as_user() { unshare --user --map-user=65534 "$@"; }
else
    echo "skipped: running as root, and neither setpriv nor 'unshare --user' may drop the right to write anywhere"
    exit 77
fi
# The folder must really be read-only to the commands (a file system may ignore modes).
if as_user sh -c ': > ro/probe' 2> /dev/null; then
    rm -f ro/probe
    echo "skipped: ro/ is writable even with mode 555 here"
    exit 77
fi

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
expect gen_path "^vfcview gen-path: cannot write to the output folder ro: $denied$" \
    "$vfcview" gen-path general --scene factory --frames 10 -o ro/p.csv
# One line: it stopped before its first progress line.
expect bench "^vfcview bench: cannot create the output folder ro/bench: $denied$" \
    "$vfcview" bench --quick --output ro/bench
[ -z "$(ls -A ro)" ] || fail "something was written into ro/: $(ls -A ro)"
# A command that fails after its check (the scene or the path is missing) makes no folder.
"$vfcview" export-gltf no-such-scene.glb -o made/sub/x.glb 2> /dev/null
[ ! -e made ] || fail "a failed export left made/ behind"
"$vfcview" bench --quick --camera-path no-such-path.csv --output made/bench 2> /dev/null
[ ! -e made ] || fail "a failed bench left made/ behind"
echo "ok: every command refused the read-only folder with one line"
