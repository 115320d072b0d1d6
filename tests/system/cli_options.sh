#!/usr/bin/env bash
# Numeric options of the host processes (dzfw, dz robot-emu, dz vision-emu) are parsed strictly:
# trailing junk, an empty value, a fraction where a whole number is due, or a value outside the
# option's range exits 2 with the option named, before any link is opened. Before, atoi/strtod
# without an end check started the firmware with a default or a wrapped value (`--cell 1x` ran as
# cell 1, `--robot-delay-us -5` as 4294967291).
# Usage: tests/system/cli_options.sh DZFW DZ
set -u
dzfw=$1
dz=$2
fail=0
expect() {  # expect CODE NEEDLE CMD...
  local code=$1 needle=$2
  shift 2
  local err
  err=$("$@" 2>&1)
  local rc=$?
  if [ "$rc" != "$code" ] || ! grep -qF -- "$needle" <<<"$err"; then
    echo "FAIL: $* -> exit $rc (want $code), output: $err" >&2
    fail=1
  fi
}
links=(--robot udp:47001\>47002 --vision udp:47003\>47004)
expect 2 "--cell" "$dzfw" "${links[@]}" --cell 1x
expect 2 "--cell" "$dzfw" "${links[@]}" --cell 1.5
expect 2 "--cell" "$dzfw" "${links[@]}" --cell 0
expect 2 "--robot-delay-us" "$dzfw" "${links[@]}" --robot-delay-us -5
expect 2 "--vision-delay-us" "$dzfw" "${links[@]}" --vision-delay-us 2e4x
expect 2 "--max-seconds" "$dzfw" "${links[@]}" --max-seconds abc
expect 2 "--max-seconds" "$dzfw" "${links[@]}" --max-seconds ""
expect 2 "--epoch-us" "$dzfw" "${links[@]}" --epoch-us 12.5
expect 0 "crc=0x" "$dzfw" --check-config  # the same binary accepts a valid invocation
emu=(--link udp:47005\>47006)
expect 2 "--latency" "$dz" vision-emu "${emu[@]}" --latency 0.05x
expect 2 "--latency" "$dz" vision-emu "${emu[@]}" --latency 0.5
expect 2 "--cell" "$dz" vision-emu "${emu[@]}" --cell 2.5
expect 2 "--reset-at" "$dz" robot-emu "${emu[@]}" --reset-at 1s --reset-crc 0
expect 2 "--requester" "$dz" robot-emu "${emu[@]}" --requester 5x
expect 2 "--requester" "$dz" robot-emu "${emu[@]}" --requester 70000
expect 2 "--epoch-us" "$dz" robot-emu "${emu[@]}" --epoch-us 1e3x
[ "$fail" = 0 ] && echo "cli_options: 16 refusals and 1 acceptance as expected"
exit "$fail"
