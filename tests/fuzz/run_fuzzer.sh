#!/bin/sh
# One bounded libFuzzer run: FUZZER for SECONDS over a fresh corpus grown from the SEED folders
# (read, never written), with a dictionary when DICT is not "-". A crash, leak, timeout or
# sanitizer report fails the test; its input is kept in WORKDIR (artifact prefix) and named in
# the output, to be added to tests/fuzz/regressions/<target>/ once fixed.
# Usage: run_fuzzer.sh FUZZER SECONDS WORKDIR DICT SEED...
set -u
fuzzer=$1 seconds=$2 work=$3 dict=$4
shift 4
rm -rf "$work"
mkdir -p "$work/corpus"
seeds=""
for s in "$@"; do [ -d "$s" ] && seeds="$seeds $s"; done
# A fixed seed: the suite explores the same inputs each time (as far as the time allows), so a run
# that passed keeps passing until the code changes; long runs on purpose vary it.
set -- -seed="${VFC_FUZZ_SEED:-20261221}" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2560 \
    -max_len=65536 -print_final_stats=1 -artifact_prefix="$work/"
[ "$dict" = - ] || set -- "$@" -dict="$dict"
# shellcheck disable=SC2086
"$fuzzer" "$@" "$work/corpus" $seeds 2> "$work/log.txt"
rc=$?
tail -n 30 "$work/log.txt"
if [ $rc -ne 0 ]; then
    echo "fuzzer failed (exit $rc); inputs kept:" $(ls "$work" | grep -E '^(crash|leak|timeout|oom|slow-unit)-') >&2
    exit 1
fi
echo "corpus: $(ls "$work/corpus" | wc -l) inputs"
