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
for preset in host-release host-asan; do
  phase "$preset configure" cmake --preset "$preset"
  phase "$preset build" cmake --build --preset "$preset" -j"$jobs"
  phase "$preset test" ctest --preset "$preset" -j"$jobs"
done
echo "test.sh: total: $SECONDS s"
