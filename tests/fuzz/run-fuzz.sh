#!/bin/sh
# run-fuzz.sh - build the libFuzzer harness with clang and sanitizers and
# fuzz for a bounded time.
#
#   tests/fuzz/run-fuzz.sh [OUTDIR]        (default: build-fuzz-libfuzzer)
#
# Environment:
#   FUZZ_SECONDS   total fuzzing time (default 60)
#   FUZZ_JOBS      parallel fuzzing processes (default 1); each runs the
#                  whole FUZZ_SECONDS, on the same corpus directory, with its
#                  own seed; a failed job's log tail is printed
#   FUZZ_BUILD_JOBS  compiler processes for the harness (default: CPUs)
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

# Each source is compiled by its own process, FUZZ_BUILD_JOBS at a time
# (default: the number of CPUs), then linked: one clang command for all of
# them compiles serially (27 s of wall time on 2 cores instead of 14).
build_jobs=${FUZZ_BUILD_JOBS:-$(getconf _NPROCESSORS_ONLN 2>/dev/null || echo 1)}
echo "run-fuzz: building $out/fuzz_api with $CC ($build_jobs jobs)"
rm -rf "$out/obj"
mkdir -p "$out/obj"
export CC src out
# the object of lib/x.c is obj/x.o, of tests/fuzz/fuzz_api.c obj/fuzz_api.o
# shellcheck disable=SC2016
if ! printf '%s\n' "$src"/lib/*.c "$here/fuzz_api.c" |
    xargs -P "$build_jobs" -I '{}' sh -c '
        f=$1; o=$out/obj/$(basename "$f" .c).o
        "$CC" -c -g -O1 -std=c99 -fsanitize=fuzzer,address,undefined \
            -fno-sanitize-recover=undefined -fno-omit-frame-pointer \
            -I "$src/include" -I "$src/lib" "$f" -o "$o"' sh '{}'
then
    echo "run-fuzz: FAILED: compiling the harness"
    exit 1
fi
"$CC" -g -fsanitize=fuzzer,address,undefined "$out"/obj/*.o -lm -o "$out/fuzz_api"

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
        if [ "$rc" -ne 0 ]; then
            # the report of a failed job: its sanitizer or libFuzzer message
            tail -n 80 "$out/fuzz-$j.log"
        else
            grep -E '^(#[0-9]+.*DONE|stat::|Done [0-9]+ runs)' "$out/fuzz-$j.log" || true
        fi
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
