#!/usr/bin/env bash
# The firmware's cycle on the emulated Cortex-M7 (docs/firmware-replay.md):
#   toolchain/target-fw-replay.sh ci|full|FILE.dzfr [WORK_DIR]
# generates the deterministic replay of the scene (dzfw-replay generate; or takes a recorded
# FILE.dzfr, e.g. from `dzfw --record`), replays it through the host float build (every cycle
# bit-identical to the recording), runs the image dz_fw_replay under qemu-system-arm -M mps2-an500
# -icount shift=0, and compares every cycle's outputs bit for bit (dzfw-replay compare; per-cycle
# instructions and stack in WORK_DIR/report/fw-replay.csv). BUDGET (instructions per step() of a
# non-SELFTEST cycle, default 480000 = the 1 ms cycle budget at 480 MHz; 0 = report only) and
# SELFTEST_BUDGET (default 480000 = the 1 ms cycle budget) fail the run when exceeded.
# Needs DZFW_REPLAY (default build/host-release/sim/dzfw-replay) and TARGET_BUILD (default
# build/cortex-m7). The float-only Cortex-M4F image: TARGET_BUILD=build/cortex-m4f
# QEMU_MACHINE=mps2-an386 BUDGET=0 (its instruction counts are not the M7's budget).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
scene=${1:-ci}
name=$scene
[ -f "$scene" ] && name=$(basename "$scene" .dzfr)
work=${2:-$root/build/fw-replay-$name}
DZFW_REPLAY=${DZFW_REPLAY:-$root/build/host-release/sim/dzfw-replay}
TARGET_BUILD=$(cd "${TARGET_BUILD:-$root/build/cortex-m7}" && pwd)  # absolute: QEMU runs in $work
image="$TARGET_BUILD/hal/target/dz_fw_replay.elf"
mkdir -p "$work/report"
t0=$SECONDS
if [ -f "$scene" ]; then
  cp "$scene" "$work/replay.dzfr"
else
  "$DZFW_REPLAY" generate --scene "$scene" --out "$work/replay.dzfr"
fi
"$DZFW_REPLAY" run "$work/replay.dzfr" --out "$work/host.dzfo"
t1=$SECONDS
# QEMU's semihosting paths are relative to its working directory.
(cd "$work" && timeout "${QEMU_TIMEOUT:-3000}" qemu-system-arm -M "${QEMU_MACHINE:-mps2-an500}" -nographic -icount shift=0 \
   -semihosting-config enable=on,target=native -kernel "$image" -append "replay.dzfr target.dzfo") || true
t2=$SECONDS
"$DZFW_REPLAY" compare "$work/replay.dzfr" "$work/target.dzfo" --budget "${BUDGET:-480000}" \
  --selftest-budget "${SELFTEST_BUDGET:-480000}" --report "$work/report" | tee "$work/report/fw-replay-summary.txt"
echo "target-fw-replay ($name): generate + host replay $((t1 - t0)) s, qemu $((t2 - t1)) s"
