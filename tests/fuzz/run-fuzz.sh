#!/bin/sh
# run-fuzz.sh - build the libFuzzer harness with clang and sanitizers and
# fuzz for a bounded time.
#
#   tests/fuzz/run-fuzz.sh [OUTDIR]        (default: build-fuzz-libfuzzer)
#
# Environment:
#   FUZZ_SECONDS   total fuzzing time (default 60)
#   FUZZ_JOBS      parallel fuzzing processes (default 1); each runs the
#                  whole FUZZ_SECONDS
#   CC             clang to use (default: clang, else clang-14)
#   FUZZ_ARGS      extra libFuzzer arguments
#   FUZZ_ROOT      source tree whose include/ and lib/ are fuzzed (default:
#                  this tree; a patched copy lets a run get past a known bug)
#
# OUTDIR gets: fuzz_api (the binary), corpus/ (a copy of tests/fuzz/corpus,
# grown by the run), artifacts/ (crash-*, leak-*, timeout-*, oom-* inputs)
# and fuzz-*.log.  Exits non-zero on any crash, sanitizer report, leak,
# timeout or out-of-memory, and on build failure.  Reproduce an artifact
# with  OUTDIR/fuzz_api ARTIFACT  or, without clang,  fuzz_replay ARTIFACT.
set -eu

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
out=${1:-build-fuzz-libfuzzer}
seconds=${FUZZ_SECONDS:-60}
jobs=${FUZZ_JOBS:-1}
src=${FUZZ_ROOT:-$root}
if [ -z "${CC:-}" ]; then
    if command -v clang >/dev/null 2>&1; then CC=clang; else CC=clang-14; fi
fi

mkdir -p "$out"
out=$(cd "$out" && pwd)

echo "run-fuzz: building $out/fuzz_api with $CC"
# shellcheck disable=SC2086
"$CC" -g -O1 -std=c99 -fsanitize=fuzzer,address,undefined \
    -fno-sanitize-recover=undefined -fno-omit-frame-pointer \
    -I "$src/include" -I "$src/lib" \
    "$src"/lib/*.c "$here/fuzz_api.c" -lm -o "$out/fuzz_api"

rm -rf "$out/corpus"
mkdir -p "$out/corpus" "$out/artifacts"
cp "$here"/corpus/* "$out/corpus/"

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:symbolize=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"

echo "run-fuzz: fuzzing for ${seconds}s with $jobs job(s)"
status=0
run_job() {   # run_job INDEX: one fuzzing process; writes fuzz-INDEX.{log,rc}
    # shellcheck disable=SC2086
    { "$out/fuzz_api" -max_total_time="$seconds" -timeout=5 -rss_limit_mb=2048 \
          -print_final_stats=1 -artifact_prefix="$out/artifacts/" \
          -seed=$(($1 + 1)) ${FUZZ_ARGS:-} "$out/corpus" 2>&1
      echo $? >"$out/fuzz-$1.rc"; } | tee "$out/fuzz-$1.log"
}
rm -f "$out"/fuzz-*.rc "$out"/fuzz-*.log
if [ "$jobs" -le 1 ]; then
    run_job 0
else
    j=0
    while [ "$j" -lt "$jobs" ]; do
        run_job "$j" >/dev/null &
        j=$((j + 1))
    done
    wait
fi
j=0
while [ "$j" -lt "$jobs" ]; do
    rc=$(cat "$out/fuzz-$j.rc" 2>/dev/null || echo 1)
    if [ "$rc" -ne 0 ]; then
        echo "run-fuzz: job $j exited with status $rc"
        status=1
    fi
    if [ "$jobs" -gt 1 ]; then
        echo "---- job $j (status $rc):"
        grep -E '^(#[0-9]+.*DONE|stat::|Done [0-9]+ runs|==[0-9]+==ERROR|SUMMARY)' "$out/fuzz-$j.log" || true
    fi
    j=$((j + 1))
done

set -- "$out"/artifacts/*
if [ -e "$1" ]; then
    echo "run-fuzz: artifacts:"
    ls -l "$out/artifacts/"
    status=1
fi
if [ "$status" -ne 0 ]; then
    echo "run-fuzz: FAILED (see $out/fuzz-*.log and $out/artifacts/)"
else
    echo "run-fuzz: ok"
fi
exit "$status"
