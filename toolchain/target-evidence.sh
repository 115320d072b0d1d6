#!/usr/bin/env bash
# Evidence of a linked target image (docs/target-build.md "Evidence"), written into a report
# folder; run POST_BUILD by hal/target/CMakeLists.txt for every product image, so a violation
# fails the build. Checks:
#   heap   no malloc/free/calloc/realloc/_sbrk/_malloc_r/operator new/delete/__cxa_allocate_exception/
#          __cxa_throw symbol in the image (the traps of hal/target/heap_trap.cpp must have been
#          garbage-collected: nothing references them)
#   double no double libm function (sin, cos, sqrt, ...) in the float image; on the cortex-m4f
#          (single-precision FPU) also no soft-double helper (__aeabi_d*, __aeabi_f2d, __*df3, ...)
#   size   text/data/bss; flash = text + data <= 1 MiB, RAM = data + bss (incl. the stack) <= 256 KiB;
#          the 15 largest symbols
#   stack  toolchain/stack-bound.py from -fstack-usage/-fcallgraph-info=su: fails on recursion,
#          dynamic frames, unresolved indirect calls, a bound above the painted stack, or a float
#          delta-search bound above its 16 KiB budget (DZ_STACK_BUDGET_ENFORCE=0 only reports it);
#          for the firmware image dz_fw_replay also the bound of one cycle, step<float>()
# Usage: toolchain/target-evidence.sh image IMAGE.elf CPU REPORT_DIR
set -euo pipefail
[ "${1:-}" = image ] && [ $# -eq 4 ] || { echo "usage: $0 image IMAGE.elf CPU REPORT_DIR" >&2; exit 2; }
elf=$2 cpu=$3 dir=$4
here=$(cd "$(dirname "$0")" && pwd)
name=$(basename "$elf" .elf)
bdir=$(cd "$(dirname "$elf")/../.." && pwd)
mkdir -p "$dir"
rep="$dir/$name-$cpu"
status=0
syms=$(arm-none-eabi-nm "$elf" | awk '{print $NF}')

heap=$(grep -E '^(malloc|free|calloc|realloc|_sbrk|_sbrk_r|_malloc_r|_free_r|_calloc_r|_realloc_r|__cxa_allocate_exception|__cxa_throw|_Zn[wa]j.*|_Zd[la]Pv.*)$' <<<"$syms" || true)
{
  echo "heap symbols in $name ($cpu): ${heap:-none}"
} >"$rep-heap.txt"
[ -z "$heap" ] || { echo "target-evidence: $name: heap symbols linked: $heap" >&2; status=1; }

libm='acos asin atan atan2 cos sin tan exp log pow sqrt hypot fmod floor ceil trunc round nextafter fabs fmin fmax copysign'
dbl=""
for f in $libm; do grep -qx "$f" <<<"$syms" && dbl="$dbl $f"; done
soft=""
if [ "$cpu" = cortex-m4f ]; then
  soft=$(grep -E '^(__aeabi_(d[a-z0-9]+|f2d|[iu]?l?2d|ui2d|i2d|l2d|ul2d)|__(add|sub|mul|div|neg)df3|__extendsfdf2|__truncdfsf2|__float(un)?(si|di)df|__fix(uns)?df(si|di)|__(eq|ne|lt|le|gt|ge|un)df2)$' <<<"$syms" | tr '\n' ' ' || true)
fi
{
  echo "double libm functions in $name ($cpu):${dbl:- none}"
  [ "$cpu" = cortex-m4f ] && echo "soft-double helpers in $name ($cpu): ${soft:-none}"
} >"$rep-double.txt"
[ -z "$dbl" ] || { echo "target-evidence: $name: double libm linked:$dbl" >&2; status=1; }
[ -z "$soft" ] || { echo "target-evidence: $name: soft-double helpers linked on $cpu: $soft" >&2; status=1; }

read -r text data bss _ < <(arm-none-eabi-size "$elf" | awk 'NR == 2')
flash=$((text + data)) ram=$((data + bss))
{
  echo "image $name ($cpu): text $text data $data bss $bss (bss includes the main stack)"
  echo "flash (text + data) $flash B of budget 1048576 B; RAM (data + bss) $ram B of budget 262144 B"
  echo "largest symbols (bytes, type, name):"
  arm-none-eabi-nm -S --size-sort -C -t d "$elf" | tail -15 | sort -k2,2nr | awk '{s=$2+0; $1=$2=""; printf "  %8d %s\n", s, substr($0, 3, 160)}'
} >"$rep-size.txt"
[ "$flash" -le 1048576 ] && [ "$ram" -le 262144 ] || { echo "target-evidence: $name: size budget exceeded" >&2; status=1; }

if [ -d "$bdir/hal/target/CMakeFiles/$name.dir" ]; then
  budget_args=()
  [ "${DZ_STACK_BUDGET_ENFORCE:-1}" = 1 ] && budget_args=(--budget 16384)
  # The firmware image: also the bound of one executive cycle, step<float>() (firmware objects).
  fw_args=()
  [ -d "$bdir/firmware/CMakeFiles/dz_firmware.dir" ] && [ "$name" = dz_fw_replay ] &&
    fw_args=(--ci-root "$bdir/firmware/CMakeFiles/dz_firmware.dir" --root '^_ZN2dz2fw4stepIfEE')
  if ! python3 "$here/stack-bound.py" --elf "$elf" --ci-root "$bdir/safety" \
      --ci-root "$bdir/hal/target/CMakeFiles/dz_bsp.dir" --ci-root "$bdir/hal/target/CMakeFiles/dz_heap_trap.dir" \
      --ci-root "$bdir/hal/target/CMakeFiles/$name.dir" \
      --root '^_ZN2dz12delta_searchIfLj7EE' --root '^dz_reset_continue$' --irq dz_systick_handler \
      --init-array-caller dz_reset_continue "${budget_args[@]}" "${fw_args[@]}" --report "$rep-stack.txt" >/dev/null; then
    echo "target-evidence: $name: stack analysis failed (see $rep-stack.txt)" >&2; status=1
  fi
  whole=$(awk '/^stack bound .* from void dz_reset_continue/ {print $3}' "$rep-stack.txt")
  delta=$(awk '/^stack bound .* from .*delta_search/ {print $3; exit}' "$rep-stack.txt")
  step=$(awk '/^stack bound .* from .*dz::fw::step\(.*S = float/ {print $3; exit}' "$rep-stack.txt")
  sb=$(arm-none-eabi-nm "$elf" | awk '$3 == "__stack_bottom" {print $1}')
  st=$(arm-none-eabi-nm "$elf" | awk '$3 == "__stack_top" {print $1}')
  stack=$((16#$st - 16#$sb))
  {
    echo "float delta-search bound ${delta:-?} B vs budget 16384 B: $([ "${delta:-99999}" -le 16384 ] && echo within || echo EXCEEDED)"
    [ ${#fw_args[@]} -gt 0 ] && echo "firmware cycle step<float>() bound ${step:-?} B vs budget 16384 B: $([ "${step:-99999}" -le 16384 ] && echo within || echo EXCEEDED)"
    echo "whole image (reset -> main -> delta search, + one interrupt) ${whole:-?} B vs painted stack $stack B"
  } >>"$rep-stack.txt"
  [ -n "$whole" ] && [ "$whole" -le "$stack" ] || { echo "target-evidence: $name: stack bound above the stack" >&2; status=1; }
fi
cat "$rep-heap.txt" "$rep-double.txt" "$rep-size.txt" 2>/dev/null | sed 's/^/  /' | head -8
[ "$status" = 0 ] && echo "target-evidence: $name ($cpu): no heap, float-only, within size budget; report in $dir"
exit $status
