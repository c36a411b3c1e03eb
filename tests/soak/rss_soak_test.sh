#!/bin/sh
# Memory over a long run: starts COMMAND, samples its anonymous resident memory (RssAnon: heap and
# private mappings), its resident set (VmRSS) and peak (VmHWM) from /proc twice a second until it
# exits, and fails when the anonymous memory near the end exceeds the one after the first fifth of
# the run by more than TOLERANCE_MIB: a leak per frame shows up as growth over thousands of frames,
# a cache that fills once does not. File-backed pages are left out of the judgement: VmRSS also
# grows as code of the shared libraries (LLVM's, tens of MiB) is first executed, which is no leak. Prints the peak, which the
# docs report. The process measured is the vfcview one: COMMAND itself, or its descendant of that
# name when COMMAND is a wrapper (xvfb-run). TOLERANCE is MiB ("16") or a share of the early
# value ("2%"). Usage: rss_soak_test.sh NAME TOLERANCE COMMAND...
set -eu
name=$1 tolerance=$2
shift 2
samples=$(mktemp)
trap 'rm -f "$samples"' EXIT
# The vfcview process at or below $1, breadth first; empty while there is none yet.
vfcview_below() {
    level=$1
    while [ -n "$level" ]; do
        next=""
        for p in $level; do
            [ "$(cat "/proc/$p/comm" 2>/dev/null)" = vfcview ] && { echo "$p"; return; }
            next="$next $(ps -o pid= --ppid "$p" 2>/dev/null | tr '\n' ' ')"
        done
        # shellcheck disable=SC2086
        level=$(echo $next)
    done
}
"$@" &
pid=$!
while kill -0 "$pid" 2>/dev/null; do
    target=$(vfcview_below "$pid")
    # RssAnon, VmHWM and VmRSS in kB; a process that is exiting may have none of them.
    [ -z "$target" ] || awk '/^RssAnon:/ {a = $2} /^VmHWM:/ {h = $2} /^VmRSS:/ {r = $2}
        END {if (a != "") print a, h, r}' "/proc/$target/status" >> "$samples" 2>/dev/null || true
    sleep 0.5
done
wait "$pid" || { echo "$name: the command failed"; exit 1; }
n=$(wc -l < "$samples")
[ "$n" -ge 20 ] || { echo "$name: only $n samples: the run is too short to judge growth"; exit 1; }
# Early: the median of the samples in the second fifth; late: the largest of the last fifth.
early=$(awk -v n="$n" 'NR > n / 5 && NR <= 2 * n / 5 {print $1}' "$samples" | sort -n | awk '{v[NR] = $1} END {print v[int((NR + 1) / 2)]}')
late=$(awk -v n="$n" 'NR > 4 * n / 5 {print $1}' "$samples" | sort -n | tail -1)
peak=$(awk '{if ($2 > m) m = $2} END {print m}' "$samples")
rss=$(awk -v n="$n" 'NR > 4 * n / 5 {if ($3 > m) m = $3} END {print m}' "$samples")
echo "$name: anonymous memory $((early / 1024)) MiB after the first fifth, $((late / 1024)) MiB at most in the last fifth; resident set at most $((rss / 1024)) MiB in the last fifth, peak $((peak / 1024)) MiB ($n samples)"
case $tolerance in
    *%) limit=$((early * ${tolerance%\%} / 100)) ;;
    *) limit=$((tolerance * 1024)) ;;
esac
[ $((late - early)) -le "$limit" ] ||
    { echo "$name: anonymous memory grew by $(((late - early) / 1024)) MiB (more than $((limit / 1024)) MiB, $tolerance)"; exit 1; }
