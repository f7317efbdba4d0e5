#!/usr/bin/env bash
# Builds the libFuzzer targets of the scene readers (fuzz/) in their own build directory with
# clang, ASan and UBSan, and runs each for a bounded time. Fails on any crash, sanitizer
# report, leak, timeout or out-of-memory.
#
#   scripts/run-fuzzers.sh                 # 60 s per target
#   FUZZ_SECONDS=600 scripts/run-fuzzers.sh
#   FUZZ_TARGETS="nff" scripts/run-fuzzers.sh
#
# Environment: FUZZ_SECONDS (per target, default 60), FUZZ_TARGETS (default "nff obj json"),
# FUZZ_BUILD_DIR (default build-fuzz in the repository), FUZZ_JOBS (build parallelism).
# New inputs the fuzzer finds go to $FUZZ_BUILD_DIR/fuzz-work/<target>/corpus, never into
# fuzz/corpus/ (the checked-in seeds); a failing input is saved next to it as crash-*,
# leak-*, timeout-* or oom-*, and the script prints its path.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${FUZZ_BUILD_DIR:-$root/build-fuzz}
seconds=${FUZZ_SECONDS:-60}
targets=${FUZZ_TARGETS:-nff obj json}
jobs=${FUZZ_JOBS:-$(nproc)}

if ! command -v clang++ >/dev/null; then
  echo "run-fuzzers: clang++ not found (scripts/install-deps.sh installs clang)" >&2
  exit 1
fi

mkdir -p "$build"
cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DLUZ_FUZZ=ON -DLUZ_BUILD_TESTS=OFF -DLUZ_BUILD_BENCH=OFF >"$build/configure.log" 2>&1 || {
  cat "$build/configure.log" >&2
  exit 1
}
build_targets=()
for t in $targets; do build_targets+=("fuzz_$t"); done
cmake --build "$build" --target "${build_targets[@]}" -j "$jobs"

# The targets run side by side (each for the full time), so three 60 s runs cost about 60 s
# of wall time rather than 180 on two cores.
fuzz_one() {
  local t=$1 work="$build/fuzz-work/$1"
  mkdir -p "$work/corpus"
  rm -f "$work"/crash-* "$work"/leak-* "$work"/timeout-* "$work"/oom-*
  # -timeout: one input may take at most 10 s (a hang is a bug);
  # -rss_limit_mb / -malloc_limit_mb: a huge allocation is a bug too;
  # detect_leaks: a leak fails the run.
  if ! ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      "$build/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 \
      -print_final_stats=1 -artifact_prefix="$work/" "$work/corpus" "$root/fuzz/corpus/$t" \
      >"$work/log.txt" 2>&1; then
    echo "run-fuzzers: fuzz_$t FAILED; log: $work/log.txt" >&2
    grep -E "ERROR|SUMMARY|Test unit written" "$work/log.txt" | head -n 20 >&2 || true
    return 1
  fi
  echo "run-fuzzers: fuzz_$t passed: $(grep -E "^stat::(number_of_executed_units|peak_rss_mb)|DONE" "$work/log.txt" | tr '\n' ' ')"
}

echo "run-fuzzers: ${targets} for ${seconds}s each, side by side"
pids=()
for t in $targets; do
  fuzz_one "$t" &
  pids+=($!)
done
status=0
for pid in "${pids[@]}"; do
  wait "$pid" || status=1
done
exit $status
