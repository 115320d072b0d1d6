#!/usr/bin/env bash
# Command 2: set up a fresh Debian machine, build (Release, warnings as errors), run all tests.
set -euo pipefail
cd "$(dirname "$0")/.."
bash toolchain/setup.sh
cmake --preset host-release
cmake --build --preset host-release -j"$(nproc)"
ctest --preset host-release -j"$(nproc)"
