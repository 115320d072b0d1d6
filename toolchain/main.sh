#!/usr/bin/env bash
# Command 1: set up a fresh Debian machine, build only the `dz` tool, and run the main job:
# `dz demo`, the closed-loop human-robot demo with the safety core, writing ./dz-demo-out/
# (summary, CSV, plots, report.md, summary.json; docs/simulator.md section 6).
set -euo pipefail
cd "$(dirname "$0")/.."
bash toolchain/setup.sh
cmake --preset host-release
cmake --build --preset host-release -j"$(nproc)" --target dz
./build/host-release/sim/dz demo --out dz-demo-out
echo "main: open dz-demo-out/demo_timeline.png and dz-demo-out/report.md"
