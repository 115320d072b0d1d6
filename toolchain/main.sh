#!/usr/bin/env bash
# Command 1: set up a fresh Debian machine, build, and run the main job:
# `dz zone` on the default Comau state, writing the danger-zone meshes to out/zone/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash toolchain/setup.sh
cmake --preset host-release
cmake --build --preset host-release -j"$(nproc)" --target dz
./build/host-release/sim/dz zone examples/comau_default.json --repr analytic --format ply --out out/zone
echo "main: meshes written to out/zone/ (open out/zone/zones.ply in MeshLab or ParaView)"
