#!/usr/bin/env bash
# Runs every libFuzzer target of the protocol decoders for SECONDS each (default 20), starting
# from its committed seed corpus (tests/fuzz/corpus/<target>, never modified: new inputs go to
# build/fuzz/corpus/<target>). Builds the `fuzz` preset first unless --no-build.
# A crash, sanitizer report or property violation fails the run; its input is written to
# build/fuzz/artifacts/. Usage: tests/fuzz/run.sh [--no-build] [SECONDS] [TARGET...]
# An auditor's long run: tests/fuzz/run.sh 3600    (docs/fuzzing.md)
set -euo pipefail
cd "$(dirname "$0")/../.."
build=1
if [ "${1:-}" = "--no-build" ]; then build=0; shift; fi
seconds="${1:-20}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(robot_state speed_command human_frame diagnostics reset_request cobs
                                     can_reassembly receiver)
if [ "$build" = 1 ]; then
  cmake --preset fuzz >/dev/null
  cmake --build --preset fuzz -j"${JOBS:-2}"
fi
mkdir -p build/fuzz/artifacts
# Each target runs single-threaded; FUZZ_PARALLEL of them at a time (default: the core count), so
# the wall time is about ceil(8 / cores) x SECONDS. The verdict of each is printed in target order.
parallel_n="${FUZZ_PARALLEL:-$(nproc)}"
run_one() {
  local t="$1" work="build/fuzz/corpus/$1" log="build/fuzz/$1.log"
  mkdir -p "$work"
  if build/fuzz/tests/fuzz/fuzz_"$t" -max_total_time="$seconds" -timeout=5 -rss_limit_mb=1024 \
       -print_final_stats=1 -artifact_prefix="build/fuzz/artifacts/$t-" \
       "$work" "tests/fuzz/corpus/$t" >"$log" 2>&1; then
    echo ok >"build/fuzz/$t.verdict"
  else
    echo failed >"build/fuzz/$t.verdict"
  fi
}
running=0
for t in "${targets[@]}"; do  # bound: the 8 targets (or those named)
  rm -f "build/fuzz/$t.verdict"
  run_one "$t" &
  running=$((running + 1))
  if [ "$running" -ge "$parallel_n" ]; then
    wait -n || true
    running=$((running - 1))
  fi
done
wait
status=0
for t in "${targets[@]}"; do
  log="build/fuzz/$t.log"
  if [ "$(cat "build/fuzz/$t.verdict" 2>/dev/null)" = ok ]; then
    runs=$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -oE '[0-9]+$' || echo '?')
    cov=$(grep -oE 'cov: [0-9]+' "$log" | tail -1 || true)
    echo "fuzz $t: OK, $runs inputs in $seconds s ($cov)"
  else
    echo "fuzz $t: FAILED (log: $log, input: build/fuzz/artifacts/$t-*)" >&2
    tail -30 "$log" >&2
    status=1
  fi
done
exit "$status"
