#!/usr/bin/env bash
# dz fw-sim (docs/firmware.md "fw-sim"): two runs of the same scenario give byte-identical
# outputs (cycle CSV, robot trace, both logs); the run has zero referee violations, the sent delta
# never exceeds the verified one, the firmware reaches RUN and stops when the human reaches in.
# A run with a robot-link CRC fault (robot:crc) stops with robot_crc_rate, then robot_watchdog.
#   fwsim_determinism.sh DZ CONFIG
set -euo pipefail
DZ=$1 CFG=$2
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
"$DZ" fw-sim --config "$CFG" --seconds 7 --out "$W/a" > "$W/a.out"
"$DZ" fw-sim --config "$CFG" --seconds 7 --out "$W/b" > "$W/b.out"
for f in fw-sim.cycles.csv fw-sim.robot.csv fw-sim.fw.log fw-sim.robot.log; do
  cmp "$W/a/$f" "$W/b/$f" || { echo "FAIL: $f differs between two runs"; exit 1; }
done
cmp "$W/a.out" "$W/a/fw-sim.fw.log" || { echo "FAIL: stdout is not the firmware log"; exit 1; }
grep -q "fw-sim: summary .*violations=0 .*raw_exceeded=0 " "$W/a.out" || { echo "FAIL: summary"; cat "$W/a.out"; exit 1; }
grep -q "state WAIT_INPUTS -> RUN" "$W/a.out" || { echo "FAIL: never RUN"; exit 1; }
grep -q "state RUN -> PROTECTIVE_STOP causes=human_in_zone code=0x0503" "$W/a.out" || { echo "FAIL: no stop for the human"; exit 1; }
[ "$(wc -l < "$W/a/fw-sim.cycles.csv")" -eq 3501 ] || { echo "FAIL: not 3500 cycles"; exit 1; }
"$DZ" fw-sim --config "$CFG" --seconds 3 --fault robot:crc --fault-at 2 --fault-for 0.3 --out "$W/c" > "$W/c.out"
# The CRC reject-rate monitor (docs/protocol.md 8.5) stops at the second reject, then the watchdog.
grep -q "t=2.002 state RUN -> PROTECTIVE_STOP causes=robot_crc_rate code=0x0103" "$W/c.out" || { echo "FAIL: crc fault not detected"; cat "$W/c.out"; exit 1; }
grep -q "causes=robot_watchdog,robot_crc_rate code=0x0502" "$W/c.out" || { echo "FAIL: no watchdog during the crc fault"; exit 1; }
grep -q "rejects: crc_mismatch=" "$W/c.out" || { echo "FAIL: crc rejects not counted"; exit 1; }
if "$DZ" fw-sim --fault crc --fault-at 1 --fault-for 1 --out "$W/d" 2> "$W/d.err"; then echo "FAIL: a fault without its link accepted"; exit 1; fi
grep -q "say which link" "$W/d.err" || { echo "FAIL: no clear line"; cat "$W/d.err"; exit 1; }
echo "fw-sim: deterministic, clean, faults detected"
