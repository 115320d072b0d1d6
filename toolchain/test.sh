#!/usr/bin/env bash
# Command 2: set up a fresh Debian machine, build the cortex-m7 target images, then build and run
# every test under both host presets:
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
# hook is inert under ASan); a skip in host-release fails the run.
run_ctest() {
  local preset="$1" log="build/$1/ctest.log"
  ctest --preset "$preset" -j"$jobs" 2>&1 | tee "$log"
  if [ "$preset" = host-release ] && grep -q "tests did not run" "$log"; then
    echo "test.sh: host-release skipped a test (see the list above): every test must run here" >&2
    return 1
  fi
}
# The target images (Cortex-M7, QEMU mps2-an500; docs/target-build.md) first: the ctest label
# `target` of both host presets runs them (bsp self-test, small vector set, evidence).
phase "cortex-m7 configure" cmake --preset cortex-m7
phase "cortex-m7 build" cmake --build --preset cortex-m7 -j"$jobs"
for preset in host-release host-asan; do
  phase "$preset configure" cmake --preset "$preset"
  phase "$preset build" cmake --build --preset "$preset" -j"$jobs"
  phase "$preset test" run_ctest "$preset"
done
echo "test.sh: total: $SECONDS s"
