#!/usr/bin/env bash
# Regenerates the measured figures of docs/ in place, between the markers
#   <!-- generated:NAME begin --> ... <!-- generated:NAME end -->
# Each block starts with the command that reproduces it, the date, the commit and the load.
#
# Usage: toolchain/regen-docs.sh [--quick] [--no-build] [--build-dir DIR] [BLOCK ...]
#        toolchain/regen-docs.sh --list          the blocks and the files they live in
#   (no BLOCK)   every block: builds the binaries it needs in build/host-release (configured with
#                the host-release preset if missing), runs the cross-checks and the benchmarks
#                (tests/bench, 3 repetitions) and toolchain/target-check.sh (needs
#                gcc-arm-none-eabi + libstdc++-arm-none-eabi-newlib).
#   --quick      skip the target build; benchmarks with 1 repetition.
#   BLOCK ...    only these, e.g. `toolchain/regen-docs.sh manual-stamp cli-zone cli-check`.
# Cost of a full run on 2 shared cores with everything built: about 4.5 min at load 5-6 (target check
# ~1 min incremental, tests ~1.5 min, benchmarks ~2 min); the first build of the binaries comes on top.
set -euo pipefail
cd "$(dirname "$0")/.."
exec python3 toolchain/regen_docs.py "$@"
