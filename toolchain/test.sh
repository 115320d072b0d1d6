#!/usr/bin/env bash
# Command 2: set up a fresh Debian machine, build the cortex-m7 and cortex-m4f target images, then build and run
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
# hook is inert under ASan); a skip in host-release fails the run, with one documented exception:
# hal_socketcan_live, which skips when the kernel has no PF_CAN / no vcan0 (docs/hal.md).
allowed_release_skip='hal_socketcan_live'
run_ctest() {
  local preset="$1" log="build/$1/ctest.log"
  ctest --preset "$preset" -j"$jobs" 2>&1 | tee "$log"
  local skipped disallowed
  skipped=$(sed -n '/tests did not run/,$p' "$log" | grep -E '^[[:space:]]*[0-9]+ - ' || true)
  disallowed=$(printf '%s\n' "$skipped" |
    grep -vE "^[[:space:]]*[0-9]+ - (${allowed_release_skip}) \(Skipped\)\$" | grep -c . || true)
  if [ "$preset" = host-release ] && [ "$disallowed" -gt 0 ]; then
    echo "test.sh: host-release skipped a test (see the list above): every test must run here" >&2
    return 1
  fi
}
# The target images (Cortex-M7, QEMU mps2-an500; docs/target-build.md) first: the ctest label
# `target` of both host presets runs them (bsp self-test, small vector set, evidence).
phase "cortex-m7 configure" cmake --preset cortex-m7
phase "cortex-m7 build" cmake --build --preset cortex-m7 -j"$jobs"
# The float-only proof of the firmware image on the Cortex-M4F (no double unit): the evidence
# step fails the build if a double operation is linked; ctest target_fw_replay_m4f replays it.
phase "cortex-m4f configure" cmake --preset cortex-m4f
phase "cortex-m4f build" cmake --build --preset cortex-m4f -j"$jobs"
for preset in host-release host-asan; do
  phase "$preset configure" cmake --preset "$preset"
  phase "$preset build" cmake --build --preset "$preset" -j"$jobs"
  phase "$preset test" run_ctest "$preset"
done
# Fuzz smoke run (docs/fuzzing.md): builds the `fuzz` preset (8 libFuzzer targets of the protocol
# decoders, clang++ with ASan + UBSan) and runs each for DZ_FUZZ_SECONDS (default 20) from its
# committed seed corpus, two at a time on 2 cores. Adds about 40 s of build and 4 rounds x 20 s = 80 s of run.
phase "fuzz configure" cmake --preset fuzz
phase "fuzz build" cmake --build --preset fuzz -j"$jobs"
phase "fuzz run" bash tests/fuzz/run.sh --no-build "${DZ_FUZZ_SECONDS:-20}"
echo "test.sh: total: $SECONDS s"
