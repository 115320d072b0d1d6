#!/usr/bin/env bash
# tests/target: CASE TARGET_BUILD_DIR DZ WORK_DIR
#   bsp       bsp_probe: hello exits 0 (FPU, SysTick, stack paint); usagefault, divzero, busfault,
#             hardfault exit 70 printing CFSR/HFSR; malloc, free, new, delete, exception exit 71
#   vectors   the small vector set (toolchain/target-vectors.sh small): every field bit-identical
#             on the emulated M7, 15-capsule human within 480 000 instructions per delta; a file
#             with one flipped bit is refused by the host (exit 2) and by the runner (exit 2)
#   evidence  the runner image passes toolchain/target-evidence.sh (no heap, float-only, size,
#             stack bound); the detector bites: bsp_probe (which calls malloc) fails the heap check;
#             trig_probe (which calls sin(double)) fails the double-libm check; stack-bound.py
#             refuses recursion, alloca and an indirect call (three generated programs); the static stack
#             bound covers the painted high-water mark of every vector
#   fwreplay  (DZ is dzfw-replay here) toolchain/target-fw-replay.sh ci and full: the firmware's
#             step() on the emulated M7 over the deterministic replays, every output bit-identical
#             to the host float build, every cycle (SELFTEST included) within the 1 ms cycle
#             budget of 480 000 instructions; the static stack
#             bound of step() covers the measured mark; one flipped bit is refused (exit 2) by the
#             host and by the image
#   fwreplay-m4f  (TARGET_BUILD is build/cortex-m4f) the float-only M4F image: no soft-double
#             helper linked, and the ci replay bit-identical to the host float build
set -euo pipefail
case_=$1 tb=$2 dz=$3 work=$4
root=$(cd "$(dirname "$0")/../.." && pwd)
img="$tb/hal/target"
[ -f "$img/dz_vector_runner.elf" ] && [ -f "$img/dz_bsp_probe.elf" ] && [ -f "$img/dz_trig_probe.elf" ] || {
  echo "target images missing in $img: build them first (cmake --preset cortex-m7 && cmake --build --preset cortex-m7)" >&2
  exit 1
}
mkdir -p "$work"
qemu() { timeout 60 qemu-system-arm -M mps2-an500 -nographic -icount shift=0 -semihosting-config enable=on,target=native "$@"; }
fail=0
case "$case_" in
  bsp)
    out=$(qemu -kernel "$img/dz_bsp_probe.elf" -append hello 2>&1) || { echo "hello: exit $?"; fail=1; }
    echo "$out"
    grep -q 'bits 0x40600000' <<<"$out" || { echo "hello: FPU result wrong"; fail=1; }
    for c in usagefault divzero busfault hardfault malloc free new delete exception; do
      set +e
      out=$(qemu -kernel "$img/dz_bsp_probe.elf" -append "$c" 2>&1)
      rc=$?
      set -e
      case $c in malloc|free|new|delete|exception) want=71 pat='PANIC' ;; *) want=70 pat='CFSR 0x' ;; esac
      if [ "$rc" != "$want" ] || ! grep -q "$pat" <<<"$out"; then
        echo "$c: exit $rc (want $want), output:"; echo "$out"; fail=1
      else
        echo "$c: exit $rc, $(grep -m1 -E 'FAULT|PANIC' <<<"$out")"
      fi
    done
    ;;
  vectors)
    DZ="$dz" TARGET_BUILD="$tb" bash "$root/toolchain/target-vectors.sh" small "$work" || fail=1
    # A corrupted record must be refused by the host and by the target (CRC-32C per record).
    python3 -c 'import sys; b = bytearray(open(sys.argv[1], "rb").read()); b[100] ^= 0x01; open(sys.argv[2], "wb").write(b)' \
      "$work/vectors.dzv" "$work/corrupt.dzv"
    set +e
    hout=$("$dz" vectors run "$work/corrupt.dzv" --out "$work/corrupt.dzr" 2>&1); hrc=$?
    tout=$(cd "$work" && qemu -kernel "$img/dz_vector_runner.elf" -append "corrupt.dzv corrupt-target.dzr" 2>&1); trc=$?
    set -e
    if [ "$hrc" = 2 ] && grep -q 'CRC mismatch' <<<"$hout" && [ "$trc" = 2 ] && grep -q 'CRC mismatch' <<<"$tout"; then
      echo "corrupted vector file refused: host exit $hrc, target exit $trc"
    else
      echo "corrupted vector file not refused: host exit $hrc ($hout), target exit $trc ($tout)"; fail=1
    fi
    ;;
  evidence)
    bash "$root/toolchain/target-evidence.sh" image "$img/dz_vector_runner.elf" cortex-m7 "$work" || fail=1
    if bash "$root/toolchain/target-evidence.sh" image "$img/dz_bsp_probe.elf" cortex-m7 "$work/probe" >/dev/null 2>&1; then
      echo "heap detector did not flag bsp_probe (which links malloc)"; fail=1
    else
      echo "heap detector flags bsp_probe: $(cat "$work/probe/dz_bsp_probe-cortex-m7-heap.txt")"
    fi
    if bash "$root/toolchain/target-evidence.sh" image "$img/dz_trig_probe.elf" cortex-m7 "$work/trig" >/dev/null 2>&1; then
      echo "double-libm detector did not flag trig_probe (which calls sin(double))"; fail=1
    else
      echo "double-libm detector flags trig_probe: $(head -1 "$work/trig/dz_trig_probe-cortex-m7-double.txt")"
    fi
    # stack-bound.py must refuse recursion, a dynamic frame (alloca) and an indirect call.
    mkdir -p "$work/stack-selftest"
    printf '%s\n' 'extern "C" int rec(int n) { return n <= 0 ? 0 : 1 + rec(n - 1); }' \
      'extern "C" int root() { return rec(5); }' >"$work/stack-selftest/recursion.cpp"
    printf '%s\n' 'extern "C" void use(char* p) { p[0] = 1; }' \
      'extern "C" int root(int n) { char* p = static_cast<char*>(__builtin_alloca(n)); use(p); return p[0]; }' \
      >"$work/stack-selftest/dynamic.cpp"
    printf '%s\n' 'extern "C" int a() { return 1; }' 'int (*volatile g)() = a;' \
      'extern "C" int root() { return g(); }' >"$work/stack-selftest/indirect.cpp"
    for t in recursion:recursion dynamic:'dynamic frame' indirect:'indirect call'; do
      n=${t%%:*} want=${t#*:}
      (cd "$work/stack-selftest" && rm -f ./*.ci &&
        arm-none-eabi-g++ -mcpu=cortex-m7 -mthumb -O1 -fno-inline -fno-exceptions -fcallgraph-info=su -c "$n.cpp" -o "$n.o" &&
        arm-none-eabi-g++ -mcpu=cortex-m7 -mthumb -nostartfiles -nostdlib -Wl,-e,root "$n.o" -o "$n.elf")
      set +e
      out=$(cd "$work/stack-selftest" && python3 "$root/toolchain/stack-bound.py" --elf "$n.elf" --ci-root . --root '^root$')
      rc=$?
      set -e
      if [ "$rc" = 1 ] && grep -q "ERROR: .*$want" <<<"$out"; then echo "stack-bound refuses $n: $(grep ERROR <<<"$out")"
      else echo "stack-bound did not refuse $n (exit $rc): $out"; fail=1; fi
    done
    DZ="$dz" TARGET_BUILD="$tb" bash "$root/toolchain/target-vectors.sh" small "$work/vectors" >/dev/null || fail=1
    bound=$(awk '/^stack bound .* from void dz_reset_continue/ {print $3}' "$work/dz_vector_runner-cortex-m7-stack.txt")
    hw=$(awk -F, 'NR > 1 && $4 > m {m = $4} END {print m + 0}' "$work/vectors/report/vectors.csv")
    echo "static stack bound $bound B, measured high-water max $hw B"
    [ -n "$bound" ] && [ "$hw" -gt 0 ] && [ "$bound" -ge "$hw" ] || { echo "bound does not cover the measured stack"; fail=1; }
    ;;
  fwreplay)
    [ -f "$img/dz_fw_replay.elf" ] || { echo "dz_fw_replay.elf missing in $img" >&2; exit 1; }
    # Every cycle within the 1 ms cycle budget (480 000 instructions), for both replays: ci and
    # full (its 32-capsule human is the vision capacity).
    BUDGET=480000 DZFW_REPLAY="$dz" TARGET_BUILD="$tb" bash "$root/toolchain/target-fw-replay.sh" ci "$work" || fail=1
    BUDGET=480000 DZFW_REPLAY="$dz" TARGET_BUILD="$tb" bash "$root/toolchain/target-fw-replay.sh" full "$work/full" || fail=1
    stackrep="$tb/report/dz_fw_replay-cortex-m7-stack.txt"
    step=$(awk '/^stack bound .* from .*dz::fw::step\(.*S = float/ {print $3; exit}' "$stackrep")
    whole=$(awk '/^stack bound .* from void dz_reset_continue/ {print $3}' "$stackrep")
    hw=$(awk -F, 'NR > 1 && $7 > m {m = $7} END {print m + 0}' "$work/report/fw-replay.csv")
    echo "static stack bound: step() $step B, whole image $whole B; measured high-water max $hw B (whole image)"
    [ -n "$step" ] && [ -n "$whole" ] && [ "$hw" -gt 0 ] && [ "$whole" -ge "$hw" ] ||
      { echo "the static bound does not cover the measured stack"; fail=1; }
    python3 -c 'import sys; b = bytearray(open(sys.argv[1], "rb").read()); b[200] ^= 0x01; open(sys.argv[2], "wb").write(b)' \
      "$work/replay.dzfr" "$work/corrupt.dzfr"
    set +e
    hout=$("$dz" run "$work/corrupt.dzfr" --out "$work/corrupt.dzfo" 2>&1); hrc=$?
    tout=$(cd "$work" && qemu -kernel "$img/dz_fw_replay.elf" -append "corrupt.dzfr corrupt-target.dzfo" 2>&1); trc=$?
    set -e
    if [ "$hrc" = 2 ] && grep -q 'CRC mismatch' <<<"$hout" && [ "$trc" = 2 ] && grep -q 'CRC mismatch' <<<"$tout"; then
      echo "corrupted replay refused: host exit $hrc, target exit $trc"
    else
      echo "corrupted replay not refused: host exit $hrc ($hout), target exit $trc ($tout)"; fail=1
    fi
    ;;
  fwreplay-m4f)
    [ -f "$img/dz_fw_replay.elf" ] || { echo "dz_fw_replay.elf missing in $img (cmake --build --preset cortex-m4f)" >&2; exit 1; }
    grep -q "soft-double helpers in dz_fw_replay (cortex-m4f): none" "$tb/report/dz_fw_replay-cortex-m4f-double.txt" ||
      { echo "the M4F firmware image is not float-only"; fail=1; }
    QEMU_MACHINE=mps2-an386 BUDGET=0 SELFTEST_BUDGET=0 DZFW_REPLAY="$dz" TARGET_BUILD="$tb" \
      bash "$root/toolchain/target-fw-replay.sh" ci "$work" || fail=1
    ;;
  *) echo "unknown case $case_" >&2; exit 2 ;;
esac
exit $fail
