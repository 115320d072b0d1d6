#!/usr/bin/env bash
# Command 2: set up a fresh Debian machine, then build and run every test under both host presets:
# host-release (g++, Release, warnings as errors) and host-asan (clang++, ASan + UBSan). Stops at
# the first failure. Prints the wall time of every phase ("test.sh: <preset> <phase>: N s").
set -euo pipefail
cd "$(dirname "$0")/.."
bash toolchain/setup.sh
jobs="$(nproc)"
phase() {
  local what="$1"
  shift
  local t0=$SECONDS
  "$@"
  echo "test.sh: $what: $((SECONDS - t0)) s"
}
# ctest exits 0 on skipped tests. Only host-asan may skip (the no-heap proofs, whose allocation
# hook is inert under ASan); a skip in host-release fails the run, with one documented exception:
# hal_socketcan_live, which skips when the kernel has no PF_CAN / no vcan0 (docs/hal.md).
allowed_release_skip='hal_socketcan_live'
run_ctest() {
  local preset="$1" log="build/$1/ctest.log"
  ctest --preset "$preset" -j"$jobs" 2>&1 | tee "$log"
  if [ "$preset" = host-release ] &&
     sed -n '/tests did not run/,$p' "$log" | grep -E '^[[:space:]]*[0-9]+ - ' |
       grep -vqE "^[[:space:]]*[0-9]+ - (${allowed_release_skip}) \(Skipped\)\$"; then
    echo "test.sh: host-release skipped a test (see the list above): every test must run here" >&2
    return 1
  fi
}
for preset in host-release host-asan; do
  phase "$preset configure" cmake --preset "$preset"
  phase "$preset build" cmake --build --preset "$preset" -j"$jobs"
  phase "$preset test" run_ctest "$preset"
done
echo "test.sh: total: $SECONDS s"
