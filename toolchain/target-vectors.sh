#!/usr/bin/env bash
# Certification vectors on the emulated Cortex-M7 (docs/vectors.md):
#   toolchain/target-vectors.sh small|full [WORK_DIR]
# generates the scenario sets (toolchain/vectors/make_sets.py), exports them with the host float
# results (dz vectors export, cross-checked against dz check), runs the runner image under
# qemu-system-arm -M mps2-an500 -icount shift=0, and compares every field bit for bit
# (dz vectors compare; report in WORK_DIR/report). Needs the host build (DZ, default
# build/host-release/sim/dz) and the target build (TARGET_BUILD, default build/cortex-m7).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
size=${1:-small}
work=${2:-$root/build/vectors-$size}
DZ=${DZ:-$root/build/host-release/sim/dz}
TARGET_BUILD=${TARGET_BUILD:-$root/build/cortex-m7}
runner="$TARGET_BUILD/hal/target/dz_vector_runner.elf"
mkdir -p "$work/sets" "$work/report"
t0=$SECONDS
python3 "$root/toolchain/vectors/make_sets.py" --dz "$DZ" --out "$work/sets" --size "$size"
args=()
for s in paper property human edge dh; do args+=("$s=$work/sets/$s.jsonl"); done
"$DZ" vectors export --out "$work/vectors.dzv" --derive-bad --numerics "$work/report/numerics.txt" "${args[@]}"
t1=$SECONDS
# QEMU's semihosting paths are relative to its working directory.
(cd "$work" && timeout "${QEMU_TIMEOUT:-3000}" qemu-system-arm -M mps2-an500 -nographic -icount shift=0 \
   -semihosting-config enable=on,target=native -kernel "$runner" -append "vectors.dzv results.dzr") || true
t2=$SECONDS
"$DZ" vectors compare "$work/vectors.dzv" "$work/results.dzr" --report "$work/report"
echo "target-vectors ($size): generate + export $((t1 - t0)) s, qemu $((t2 - t1)) s"
